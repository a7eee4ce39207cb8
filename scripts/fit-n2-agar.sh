#!/usr/bin/env bash
# Reproduces the n2-agar preset: analyse the forward stretch of the Broekmans clip S1 (frames
# 0-180, left panel, plate coordinates from the stage motion), tag its head automatically, cut it
# into the body's Table 1 proportions, then fit the model to it and to the published N2 forward
# speed (S1 has no pixel size, so it gives no speed in µm/s; the preset predates speed in body lengths per
# second, which --weight speed_l=0 leaves out). The fit starts from the earlier n2-agar preset
# (scripts/n2-agar-start.json, fitted on 2026-12-18 at the paper's balance bend pi/10), frees the
# balance bend of a fully active pair (muscles.thetaMaxRad) and weights the bends 4 times, so that
# each group of joints comes within the 25 % that N2AgarPresetTest allows (the bend's own scale, the
# standard error of an sd over 5.6 half-waves, is wider). A second fit, from the first one's model,
# fits the model's own turn (cpg.turn: depth, duration, and how long its reversal runs on into it)
# to S1's omega turn, the whole clip analysed the same way (fit --motion turn, docs/FIT.md "Turn
# targets"); the gait is held. The turn fit starts from the turn fitted on 2026-12-25 to the analysis
# of S1 before the check of ends that jumped (4.144 s, its forward wave 2.462 s in): from the default
# turn the same search ends in a turn whose head meets the body a second late (docs/FIT.md).
# docs/guides/fit-the-model.md explains each step.
# Usage: scripts/fit-n2-agar.sh [OUT] [extra options of the first fit]   (default OUT: out/n2-agar)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/n2-agar}
shift || true
jar=target/wormsim.jar
scripts/s1-forward-stretch.sh "$out"
java -jar "$jar" fit --target "$out/skeletons/Video_S1_omega_turn.skeleton.csv" \
    --target data/targets/n2-forward-speed.json --config scripts/n2-agar-start.json --free muscles.thetaMaxRad=0.3:0.7 \
    --weight bend=4 --weight speed_l=0 --out "$out/fit" --force "$@"
java -jar "$jar" analyze data/broekmans-omega-turn/Video_S1_omega_turn.avi --roi 25,61,691,515 --stage-motion \
    --out "$out/whole/body" --force
java -jar "$jar" tag "$out/whole/body" --auto
java -jar "$jar" skeletonize "$out/whole/body" --out "$out/whole/skeletons"
java -jar "$jar" fit --target "$out/whole/skeletons/Video_S1_omega_turn.skeleton.csv" --motion turn \
    --config "$out/fit/fitted.json" --set cpg.turn.durationS=4.144 --set cpg.turn.forwardAfterS=2.462 \
    --no-default-free --free cpg.turn.depth=0.3:1 --free cpg.turn.durationS=1:6:log \
    --free cpg.turn.forwardAfterS=0:3 --evaluations 600 --out "$out/turn" --force
echo "fitted parameters: $out/turn/fitted.json (the preset resources/presets/n2-agar.json is a copy of it)"
