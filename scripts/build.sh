#!/usr/bin/env bash
# Configures and builds the project (Release) in build/. On failure it prints the compiler's
# error lines (with their context) and the path of the full log.
set -euo pipefail
cd "$(dirname "$0")/.."
log=build.log
if ! cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > "$log" 2>&1; then
  cat "$log"
  exit 1
fi
if ! cmake --build build -j"$(nproc)" >> "$log" 2>&1; then
  echo "build failed; the compiler said:" >&2
  grep -E -A6 'error|Error [0-9]|undefined reference' "$log" | head -n 120 >&2 || tail -n 60 "$log" >&2
  echo "full log: $PWD/$log" >&2
  exit 1
fi
tail -n 1 "$log"
