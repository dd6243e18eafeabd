#!/usr/bin/env bash
# The main job: install what is missing, build, and precompute the shipped default body
# (the letter T of scenes/letter_t_jump.json), printing its summary.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash tools/install_deps.sh
bash tools/build.sh
export GLOG_logtostderr=1
mkdir -p out
build/tools/deformplan_precompute --mesh=scenes/meshes/letter_t.obj --height=0.5 \
  --modes=12 --out=out/letter_t.body --summary_json=out/letter_t_summary.json
