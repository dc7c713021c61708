#!/usr/bin/env bash
# Every test: sets up what it needs (toolchain with Chromium, npm ci, builds), then lint, the
# native C++ tests of the core, the Vitest suites (TypeScript units and the .wasm under Node)
# and the browser end-to-end tests (the built editor in headless Chromium).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --browser
echo "== lint"
npm run --silent lint
echo "== native core tests"
bash scripts/build-native.sh
./build/native/core_tests
echo "== vitest: units, wasm core, CLI"
npx vitest run
echo "== browser end-to-end (headless Chromium)"
npx vitest run -c vitest.browser.config.ts
