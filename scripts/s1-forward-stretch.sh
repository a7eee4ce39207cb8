#!/usr/bin/env bash
# The forward stretch of the Broekmans clip S1 as the fits use it: frames 0-180 of the left panel,
# plate coordinates from the stage motion, the head tagged automatically, cut into the body's
# Table 1 proportions. Writes OUT/body and OUT/skeletons/Video_S1_omega_turn.skeleton.csv.
# Usage: scripts/s1-forward-stretch.sh OUT
set -euo pipefail
cd "$(dirname "$0")/.."
out=$1
jar=target/wormsim.jar
[ -f "$jar" ] || mvn -B -ntp -q package -DskipTests
mkdir -p "$out"
java -jar "$jar" analyze data/broekmans-omega-turn/Video_S1_omega_turn.avi --roi 25,61,691,515 --frames 0:180 \
    --stage-motion --out "$out/body" --force
java -jar "$jar" tag "$out/body" --auto
java -jar "$jar" skeletonize "$out/body" --out "$out/skeletons"
