#!/usr/bin/env bash
# Formats the C++ core with its .clang-format, where clang-format is installed.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang-format >/dev/null 2>&1; then
  echo "clang-format is not installed (apt-get install clang-format); C++ left as it is"
  exit 0
fi
find wasm-core -name '*.cpp' -o -name '*.h' | xargs clang-format -i
