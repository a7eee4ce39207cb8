#!/usr/bin/env bash
# Fits the n2 preset: one proprioceptive worm, with Hill's force-velocity law, fitted at once to
# Fang-Yen et al. 2010's frequency and wavelength at eight viscosities (data/targets/fang-yen-2010.json)
# and to the forward stretch of the Broekmans clip S1 on agar (frames 0-180, analysed as
# scripts/fit-n2-agar.sh does; its speed in body lengths per second, as S1 has no pixel size).
# The fit starts from the preset this fit replaced (scripts/n2-start.json, fitted on 2026-12-25 with a
# fixed head threshold), adds the head's adaptation (controller.proprioceptive.headAdaptationMs, from
# 20 s) and frees, besides it, the body's stiffness, damping and force, the controller's
# thresholds, fields and lag, the motor weights (five knots), the force-velocity law, the agar
# film's two drags and the muscles' balance bend (muscles.thetaMaxRad, pi/10 in the paper); the
# bends weigh 4, as in scripts/fit-n2-agar.sh (docs/FIT.md "The n2 preset").
# Usage: [EVALUATIONS=N] scripts/fit-n2.sh [OUT] [extra fit options]   (default OUT: out/n2, N 4000)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/n2}
shift || true
jar=target/wormsim.jar
scripts/s1-forward-stretch.sh "$out"
java -jar "$jar" fit --target data/targets/fang-yen-2010.json \
    --target "$out/skeletons/Video_S1_omega_turn.skeleton.csv" \
    --config scripts/n2-start.json --set controller.proprioceptive.headAdaptationMs=20000 \
    --no-default-free --free controller.proprioceptive.headAdaptationMs=2000:1e6:log \
    --free muscles.cuticleStiffnessNmPerRad=1e-11:1e-9:log --free muscles.dampingNmsPerRad=2e-13:2e-11:log \
    --free muscles.fMaxNm=1e-12:1e-9:log \
    --free controller.proprioceptive.headThresholdRad=0.5:4:log \
    --free controller.proprioceptive.bodyThresholdRad=0.003:0.5:log \
    --free controller.proprioceptive.receptiveJoints=4:16:int --free controller.proprioceptive.headSensedJoints=3:12:int \
    --free controller.proprioceptive.muscleTimeConstantMs=5:3000:log \
    --free muscles.forceVelocity.maxShorteningRadPerS=3:300:log --free muscles.forceVelocity.curvature=0.02:1:log \
    --free environment.film.lateralDragNsPerM2=0.1:1000:log --free environment.film.axialDragNsPerM2=0.01:100:log \
    --free cpg.weights@j1=0:1 --free cpg.weights@j4=0:1 --free cpg.weights@j10=0:1 --free cpg.weights@j17=0:1 \
    --free cpg.weights@j24=0:1 --free muscles.thetaMaxRad=0.3:0.7 --weight bend=4 \
    --evaluations "${EVALUATIONS:-4000}" --sigma 0.05 --seconds 20 --warmup 6 --out "$out/fit" --force "$@"
echo "fitted parameters: $out/fit/fitted.json (the preset resources/presets/n2.json is a copy of it)"
