#!/usr/bin/env bash
# Runs one driver and compares its summary.json with the stored reference.
# usage: run_selftest.sh DRIVER REFERENCE_JSON OUTPUT_DIR [driver options...]
# With DPM_REGENERATE_REFERENCE=1 the reference is overwritten with the new output instead.
set -euo pipefail
driver=$1 reference=$2 out=$3
shift 3
rm -rf "$out"
"$driver" --out "$out" --quiet "$@"
if [ "${DPM_REGENERATE_REFERENCE:-0}" = 1 ]; then
  # the output folder is machine-specific and not compared: keep it out of the stored reference
  /usr/bin/python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); d["parameters"]["out"] = "(the test'"'"'s output folder)"; open(sys.argv[2], "w").write(json.dumps(d, indent=2) + "\n")' "$out/summary.json" "$reference"
  echo "regenerated $reference"
  exit 0
fi
[ -f "$reference" ] || { echo "no reference $reference (run with DPM_REGENERATE_REFERENCE=1 to create it)"; exit 1; }
/usr/bin/python3 "$(dirname "$0")/compare_summary.py" "$reference" "$out/summary.json"
