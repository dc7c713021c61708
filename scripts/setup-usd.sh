#!/usr/bin/env bash
# Pixar's USD for Python (usd-core, from PyPI) in a venv of its own, build/usd-venv, for the
# test that opens the scene's .usda and .usdz with it (tests/wasm/cli-usd.test.ts). Idempotent:
# an existing venv that imports pxr is kept. Exit 0 with the venv ready; exit 3 where Python's
# venv or pip (the network) is not to be had, with the reason on stderr (the test then skips,
# saying why).
set -uo pipefail
cd "$(dirname "$0")/.."
venv=build/usd-venv
if [ -x "$venv/bin/python" ] && "$venv/bin/python" -c 'import pxr.Usd' 2>/dev/null; then
  exit 0
fi
if ! command -v python3 >/dev/null; then
  echo "setup-usd: no python3 on this machine" >&2
  exit 3
fi
rm -rf "$venv"
if ! python3 -m venv "$venv" >/dev/null 2>&1; then
  echo "setup-usd: python3 -m venv failed (is python3-venv installed?)" >&2
  exit 3
fi
mkdir -p build
if ! "$venv/bin/pip" install --quiet --disable-pip-version-check usd-core >build/usd-pip.log 2>&1; then
  echo "setup-usd: pip install usd-core failed (PyPI unreachable?); see build/usd-pip.log" >&2
  tail -n 3 build/usd-pip.log >&2
  exit 3
fi
"$venv/bin/python" -c 'import pxr.Usd' || { echo "setup-usd: usd-core installed but pxr does not import" >&2; exit 3; }
