#!/usr/bin/env bash
# Reproduces the n2-agar preset: analyse the forward stretch of the Broekmans clip S1 (frames
# 0-180, left panel, plate coordinates from the stage motion), tag its head automatically, cut it
# into the body's Table 1 proportions, then fit the model to it and to the published N2 forward
# speed (S1 has no pixel size, so it gives no speed in µm/s; the preset predates speed in body lengths per
# second, which --weight speed_l=0 leaves out). docs/guides/fit-the-model.md explains each step.
# Usage: scripts/fit-n2-agar.sh [OUT] [extra fit options]   (default OUT: out/n2-agar)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/n2-agar}
shift || true
jar=target/wormsim.jar
scripts/s1-forward-stretch.sh "$out"
java -jar "$jar" fit --target "$out/skeletons/Video_S1_omega_turn.skeleton.csv" \
    --target data/targets/n2-forward-speed.json --preset paper --weight speed_l=0 --out "$out/fit" --force "$@"
echo "fitted parameters: $out/fit/fitted.json (the preset resources/presets/n2-agar.json is a copy of it)"
