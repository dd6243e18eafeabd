#!/usr/bin/env bash
# The main job: install what is missing, build, and plan the letter T's jump
# (scenes/letter_t_jump.json) with the hybrid optimizer, writing out/t_jump/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash tools/install_deps.sh
bash tools/build.sh
export GLOG_minloglevel=1  # Progress goes to stdout; keep glog to warnings and errors.
build/tools/deformplan_optimize --scene=scenes/letter_t_jump.json --out=out/t_jump
