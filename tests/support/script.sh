# shared start of the shell tests that drive the real binary: strict mode, a scratch folder
# removed on exit, fail MESSAGE. Source it with the test's arguments: bin=$1, arg2=$2.
set -euo pipefail
bin=$1
arg2=${2:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
