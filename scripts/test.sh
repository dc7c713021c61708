#!/usr/bin/env bash
# Every test: sets up what it needs (toolchain with Chromium, npm ci, builds, usd-core in a
# venv), then lint, the native C++ tests of the core, the Vitest suites (TypeScript units and
# the .wasm under Node) and the browser end-to-end tests (the built editor in headless Chromium).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --browser
echo "== usd-core (Pixar's USD for Python, build/usd-venv) for the USD test"
bash scripts/setup-usd.sh || echo "usd-core unavailable: tests/wasm/cli-usd.test.ts skips, saying why"
echo "== lint"
npm run --silent lint
reports=build/test-reports
rm -rf "$reports" && mkdir -p "$reports"
echo "== native core tests"
bash scripts/build-native.sh
./build/native/core_tests | tee "$reports/native.txt"
echo "== vitest: units, wasm core, CLI"
npx vitest run --reporter=default --reporter=json --outputFile.json="$reports/vitest.json"
echo "== browser end-to-end (headless Chromium)"
npx vitest run -c vitest.browser.config.ts --reporter=default --reporter=json \
  --outputFile.json="$reports/browser.json"
node scripts/summarize-tests.mjs "$reports"
