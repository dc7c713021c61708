#!/usr/bin/env bash
# Builds the C++ core to WebAssembly: build/wasm/hedgehog-core.{mjs,wasm}, one ES module that
# loads in a module Web Worker (locateFile) and in Node (wasmBinary read with fs).
set -euo pipefail
cd "$(dirname "$0")/.."

out=build/wasm
mkdir -p "$out"
sources=$(find wasm-core/src -name '*.cpp' | sort)
# Every hh_* function declared in the API header is exported.
exports=$(grep -oE '\bhh_[a-z_]+\(' wasm-core/src/bindings/hedgehog_api.h | tr -d '(' | sort -u |
  sed 's/^/"_/; s/$/"/' | paste -sd, -)
export NODE_PATH=${NODE_PATH:-/usr/share/nodejs}

flags=(-O3 -std=c++17 -DNDEBUG -DEIGEN_NO_DEBUG -DEIGEN_DONT_PARALLELIZE
  -I/usr/include/eigen3 -Iwasm-core/src)
link=(-s MODULARIZE=1 -s EXPORT_ES6=1 -s EXPORT_NAME=createHedgehogCore
  -s ENVIRONMENT=web,worker -s ALLOW_MEMORY_GROWTH=1 -s INITIAL_MEMORY=33554432
  -s FILESYSTEM=0 -s "EXPORTED_FUNCTIONS=[\"_malloc\",\"_free\",$exports]"
  -s "EXPORTED_RUNTIME_METHODS=[\"UTF8ToString\"]")

# Up to date? Rebuild only when a source or this script is newer than the module.
if [ -f "$out/hedgehog-core.wasm" ] && [ -z "$(find wasm-core/src scripts/build-wasm.sh -newer "$out/hedgehog-core.wasm" -type f | head -1)" ]; then
  echo "wasm core up to date ($out)"
  exit 0
fi
echo "em++ ${flags[*]} (${#sources} bytes of source list)"
em++ "${flags[@]}" $sources "${link[@]}" -o "$out/hedgehog-core.mjs"
printf '%s\n' "${flags[*]}" > "$out/build-flags.txt"
echo "built $out/hedgehog-core.wasm ($(stat -c %s "$out/hedgehog-core.wasm") bytes)"
