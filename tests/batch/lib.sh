# shared helpers of the batch tests
set -euo pipefail
bin=$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# the run folder without manifest.json's timing block
fingerprint() {
  (cd "$1" && find . -type f ! -name manifest.json ! -name '.*' | LC_ALL=C sort | xargs sha256sum
   sed '/"timing"/,$d' manifest.json)
}
