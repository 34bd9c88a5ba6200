#!/usr/bin/env bash
# Runs gelmech's main job on its embedded default (installs missing Debian 12 dependencies first).
# For now the main job is the theory calculator on the paper's Table I parameters; extra arguments go to it
# (./run.sh --help lists them).
set -euo pipefail
cd "$(dirname "$0")"
source scripts/deps.sh
gelmech_install_deps
gelmech_configure build
cmake --build build -j"$(nproc)" --target gelmech-theory >/dev/null
exec ./build/examples/theory/gelmech-theory "$@"
