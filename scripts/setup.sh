#!/usr/bin/env bash
# Everything a fresh clone needs before the app or the tests run: the toolchain (apt-get
# where missing), the npm packages (npm ci), the WebAssembly core, the compiled CLI and the
# presets' precomputed designs (public/presets-fitted/, loaded by the editor at startup).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-toolchain.sh "$@"
if [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  npm ci --no-audit --no-fund
fi
bash scripts/build-wasm.sh
npx tsc -p tsconfig.node.json
node scripts/build-presets.mjs
