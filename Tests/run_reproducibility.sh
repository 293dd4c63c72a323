#!/usr/bin/env bash
# Same input, same summary: runs a driver twice with the same seed (1 and 2 threads) and requires
# identical results, then once with another seed and requires a different result (so that the
# comparison can fail).
# usage: run_reproducibility.sh DRIVER OUTPUT_DIR [driver options...]
set -euo pipefail
driver=$1 out=$2
shift 2
compare="/usr/bin/python3 $(dirname "$0")/compare_summary.py"
rm -rf "$out"
"$driver" --quiet --seed 7 --threads 1 --out "$out/first" "$@"
"$driver" --quiet --seed 7 --threads 2 --out "$out/second" "$@"
$compare --rtol 0 --atol 0 "$out/first/summary.json" "$out/second/summary.json"
"$driver" --quiet --seed 8 --out "$out/other" "$@"
if $compare --rtol 0 --atol 0 "$out/first/summary.json" "$out/other/summary.json" > "$out/other.txt"; then
  echo "a different seed gave the same summary: the comparison cannot tell runs apart"
  exit 1
fi
echo "another seed differs, as it should: $(tail -n 1 "$out/other.txt")"
