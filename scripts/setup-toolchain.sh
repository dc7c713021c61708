#!/usr/bin/env bash
# Installs what building and testing the core needs, with apt-get when it is missing (Debian/
# Ubuntu, as root or with sudo). Elsewhere it says what to install and stops.
#   usage: scripts/setup-toolchain.sh [--browser]   (--browser adds what `npm test` needs more:
#   Chromium for the browser tests, Python's venv for the USD test's usd-core)
set -euo pipefail

need=()
command -v em++ >/dev/null 2>&1 || need+=(emscripten)
[ -f /usr/include/eigen3/Eigen/Dense ] || need+=(libeigen3-dev)
command -v cmake >/dev/null 2>&1 || need+=(cmake)
command -v ninja >/dev/null 2>&1 || need+=(ninja-build)
command -v g++ >/dev/null 2>&1 || need+=(g++)
[ -f /usr/include/doctest/doctest.h ] || need+=(doctest-dev)
if [ "${1:-}" = "--browser" ]; then
  command -v chromium >/dev/null 2>&1 || need+=(chromium)
  python3 -c 'import ensurepip, venv' >/dev/null 2>&1 || need+=(python3-venv)
fi

[ ${#need[@]} -eq 0 ] && exit 0

if ! command -v apt-get >/dev/null 2>&1; then
  cat >&2 <<MSG
Hedgehog needs: ${need[*]}.
Not a Debian system, so install them yourself: Emscripten (emsdk, 3.1.x or newer), Eigen 3.4
headers, CMake >= 3.16, Ninja, a C++17 compiler, doctest, and Chromium for browser tests
(and Python 3 with venv for the USD test).
MSG
  exit 1
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "Installing with apt-get: ${need[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${need[@]}" >/dev/null
