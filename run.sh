#!/usr/bin/env bash
# Runs gelmech's main job on its embedded default: the seed's consolidation experiment (flocculation, stepwise
# compression and decompression at each target phi, the analyses) for both Table I attractions, at reduced N.
# Installs missing Debian 12 dependencies first. Results go to ./results (replaced atomically when complete);
# extra arguments go to gelmech-consolidate (./run.sh --help lists them; ./run.sh --preset paper for full scale).
set -euo pipefail
cd "$(dirname "$0")"
source scripts/deps.sh
gelmech_install_deps
gelmech_configure build
echo "gelmech: building gelmech-consolidate (about 3 minutes the first time on 2 cores)" >&2
cmake --build build -j"$(nproc)" --target gelmech-consolidate >&2
exec ./build/examples/protocol/gelmech-consolidate "$@"
