#!/usr/bin/env bash
# Runs the project's main paths with one jar and writes every output into OUT:
# simulate (the default model; the paper's model on the 3D engine; swim-crawl in water), and
# analyze -> tag --auto -> skeletonize -> features on the three shared clips in data/.
# scripts/same-results.sh compares two such folders.
# Usage: scripts/pipeline-outputs.sh JAR OUT
set -euo pipefail
jar=$(realpath "$1")
out=$2
rm -rf "$out"
mkdir -p "$out"
# the clips are named by a path relative to OUT, so outputs do not depend on where the checkout is
ln -s "$(realpath "$(dirname "$0")/../data")" "$out/data"
cd "$out"
data=data
# every command's exit code and standard output are results too: they go into commands.txt
run() {
    echo "+ wormsim $*" >&2
    local code=0
    java -jar "$jar" "$@" > last-stdout.txt || code=$?
    { echo "\$ wormsim $* -> exit $code"; cat last-stdout.txt; } >> commands.txt
    rm last-stdout.txt
}
run simulate --out sim-default --seconds 20 --quiet
run simulate --out sim-seeded --seconds 10 --seed 7 --quiet
run simulate --preset paper --engine ode --seconds 2 --out sim-paper-ode --quiet
run simulate --preset swim-crawl --medium water --seconds 10 --out sim-swim-water --quiet
run simulate --controller proprioceptive --medium fluid:100 --set cpg.intervalMs=120 --seconds 5 --out sim-fluid --quiet
run analyze "$data/broekmans-omega-turn/Video_S1_omega_turn.avi" --roi 25,61,691,515 --out clips
run analyze "$data/tierpsy-lowres/test.avi" "$data/wormpose-sample/frames" --fps 15 --out clips
run analyze "$data/broekmans-omega-turn/Video_S1_omega_turn.avi" --roi 25,61,691,515 --frames 0:180 \
    --stage-motion on --threshold adaptive --out clips-adaptive
run analyze "$data/tierpsy-lowres/test.avi" --invert --dark-sigmas 4 --frames 100:300 --out clips-options
run tag clips clips-adaptive --auto
run tag clips-options/test.body.txt --head 84,23 --frame 120
run skeletonize clips --out skeletons
run skeletonize clips-adaptive clips-options --uniform 12 --out skeletons-uniform
run features skeletons skeletons-uniform sim-default sim-seeded sim-paper-ode sim-swim-water sim-fluid --out features
run features skeletons --motion forward --out features-forward
run fit --target skeletons-uniform/Video_S1_omega_turn.skeleton.csv --target "$data/targets/n2-forward-speed.json" \
    --evaluations 24 --seconds 6 --warmup 2 --threads 2 --out fit
run experiment cpg-timing --seconds 8 --warmup 2 --threads 2 --out experiment
