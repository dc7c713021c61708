#!/usr/bin/env bash
# Every test: sets up what it needs (toolchain, npm ci, builds), then lint, the native C++
# tests of the core, and the Vitest suites (TypeScript units and the .wasm under Node).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
echo "== lint"
npm run --silent lint
echo "== native core tests"
bash scripts/build-native.sh
./build/native/core_tests
echo "== vitest"
npx vitest run
