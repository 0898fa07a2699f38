#!/usr/bin/env bash
# Regenerates the pictures in docs/ (the README shows them).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo run --release --quiet -- --robot urdf/mainshaft.urdf --world urdf/case.urdf \
  --seed 6 --quiet --plot docs/figures --animate docs/extraction.gif --animate-frames 90 \
  --gltf docs/sm465.glb
