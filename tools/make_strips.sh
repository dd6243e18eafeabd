#!/usr/bin/env bash
# Regenerates docs/strip_<scene>.png, one small strip of 6 evenly spaced frames per shipped
# scene, from runs' outputs. For scene S it renders out/S/trajectory.csv when that exists (e.g.
# a full run: build/tools/deformplan_optimize --scene=scenes/S.json --out=out/S); otherwise it
# first makes a short run there with OUTER outer iterations (default 3: a minute or two, not
# the half hour of a full run), so the strip then shows the starting trajectory barely
# optimized. Needs a build (tools/build.sh). Usage: bash tools/make_strips.sh [scene ...]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
OUTER="${OUTER:-3}"
BIN=build/tools
export GLOG_minloglevel=1  # Progress goes to stdout; keep glog to warnings and errors.
scenes=("$@")
if ((${#scenes[@]} == 0)); then
  for f in scenes/*.json; do scenes+=("$(basename "$f" .json)"); done
fi
mkdir -p docs
for s in "${scenes[@]}"; do
  run="out/$s"
  if [ ! -f "$run/trajectory.csv" ]; then
    echo "== $s: no $run/trajectory.csv; a short run ($OUTER outer iterations)"
    mkdir -p "$run"
    "$BIN/deformplan_optimize" --scene="scenes/$s.json" --out="$run" --outer_iterations="$OUTER" \
      > "$run/optimize.log"
  fi
  echo "== $s: rendering $run/trajectory.csv"
  "$BIN/deformplan_render" --scene="scenes/$s.json" --trajectory="$run/trajectory.csv" \
    --out="$run/render" --frames=false --strip=6 --strip_height=120
  cp "$run/render/strip.png" "docs/strip_$s.png"
done
ls -l docs/strip_*.png
