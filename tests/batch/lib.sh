# shared helpers of the batch tests
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../support/script.sh"
# the run folder without manifest.json's timing block
fingerprint() {
  (cd "$1" && find . -type f ! -name manifest.json ! -name '.*' | LC_ALL=C sort | xargs sha256sum
   sed '/"timing"/,$d' manifest.json)
}
