#!/usr/bin/env bash
# Sets up a fresh clone and starts Hedgehog. The browser editor is not built yet (issue 3):
# for now this builds the core and the command-line tool and says how to use them.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cat <<MSG

Hedgehog's core and command line are built. The browser editor is not part of this build yet.
Try:
  npx --no-install hedgehog preset --list
  npx --no-install hedgehog preset leaf -o leaf.json
  npx --no-install hedgehog simulate leaf.json -o fall.csv
  npm run bench
MSG
