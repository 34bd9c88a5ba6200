#!/usr/bin/env bash
# Builds gelmech and runs its whole test suite (installs missing Debian 12 dependencies first).
#   ./test.sh [ctest args...]      e.g. ./test.sh -R theory
set -euo pipefail
cd "$(dirname "$0")"
source scripts/deps.sh
gelmech_install_deps
gelmech_configure build
echo "gelmech: building the tests and programs (about 8 minutes the first time on 2 cores)" >&2
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
