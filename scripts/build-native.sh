#!/usr/bin/env bash
# Native build of the core (CMake + Ninja) with its doctest tests.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S wasm-core -B build/native -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/native
