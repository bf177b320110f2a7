# Sourced by the report test scripts: arguments BIN HERE M; a fresh copy of tests/report/fixture-M
# in $tmp/run (removed on exit) and fail().
bin=$1
here=$2
m=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cp -r "$here/fixture-$m" "$tmp/run"
