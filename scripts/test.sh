#!/usr/bin/env bash
# Builds and runs the whole test suite (unit tests, self-tests against stored reference output).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)" --timeout 600
