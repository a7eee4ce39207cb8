#!/usr/bin/env bash
# Reproduces the n2-agar preset: analyse the forward stretch of the Broekmans clip S1 (frames
# 0-180, left panel, plate coordinates from the stage motion), tag its head automatically, cut it
# into the body's Table 1 proportions, then fit the model to it and to the published N2 forward
# speed (S1 has no pixel size, so it gives no speed in µm/s; the preset predates speed in body lengths per
# second, which --weight speed_l=0 leaves out). The fit starts from the earlier n2-agar preset
# (scripts/n2-agar-start.json, fitted on 2026-12-18 at the paper's balance bend pi/10), frees the
# balance bend of a fully active pair (muscles.thetaMaxRad) and weights the bends 4 times, so that
# each group of joints comes within the 25 % that N2AgarPresetTest allows (the bend's own scale, the
# standard error of an sd over 5.6 half-waves, is wider). docs/guides/fit-the-model.md explains each step.
# Usage: scripts/fit-n2-agar.sh [OUT] [extra fit options]   (default OUT: out/n2-agar)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/n2-agar}
shift || true
jar=target/wormsim.jar
scripts/s1-forward-stretch.sh "$out"
java -jar "$jar" fit --target "$out/skeletons/Video_S1_omega_turn.skeleton.csv" \
    --target data/targets/n2-forward-speed.json --config scripts/n2-agar-start.json --free muscles.thetaMaxRad=0.3:0.7 \
    --weight bend=4 --weight speed_l=0 --out "$out/fit" --force "$@"
echo "fitted parameters: $out/fit/fitted.json (the preset resources/presets/n2-agar.json is a copy of it)"
