#!/usr/bin/env bash
# Sets up a fresh clone (toolchain, npm ci, the WebAssembly core, the CLI) and starts the
# Hedgehog editor: a production build served on http://127.0.0.1:${PORT:-4173}/.
#   PORT=8080 bash scripts/start.sh     another port;  HOST=0.0.0.0 to serve beyond this machine
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
npx vite build --logLevel warn
port=${PORT:-4173}
echo
echo "Hedgehog is at http://${HOST:-127.0.0.1}:${port}/   (Ctrl+C stops it)"
echo "The command line: npx --no-install hedgehog --help"
exec npx vite preview --host "${HOST:-127.0.0.1}" --port "$port" --strictPort
