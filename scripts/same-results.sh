#!/usr/bin/env bash
# Checks that this checkout computes exactly what an earlier commit computed: builds both,
# runs scripts/pipeline-outputs.sh with each jar and compares the outputs' data lines
# (scripts/data-lines.py; provenance lines may differ). Exit 0 when identical, 1 otherwise.
# Usage: scripts/same-results.sh BASE_COMMIT [WORK_DIR]   (default WORK_DIR: a new temporary folder;
# a folder used before with the same BASE_COMMIT keeps that commit's outputs, which are then reused)
set -euo pipefail
cd "$(dirname "$0")/.."
base=$1
work=${2:-$(mktemp -d)}
mkdir -p "$work"
work=$(realpath "$work")
# the base's outputs are kept in WORK_DIR: a second call with the same folder reuses them
if [ ! -s "$work/base.lines" ]; then
    git worktree add -f --detach "$work/base-src" "$base" >/dev/null
    trap 'git worktree remove --force "$work/base-src" >/dev/null 2>&1 || true' EXIT
    echo "building $base" >&2
    (cd "$work/base-src" && mvn -B -ntp -q package -DskipTests)
    cp "$work/base-src/target/wormsim.jar" "$work/base.jar"
    scripts/pipeline-outputs.sh "$work/base.jar" "$work/base-out"
    python3 scripts/data-lines.py "$work/base-out" > "$work/base.lines.part"
    mv "$work/base.lines.part" "$work/base.lines"
fi
echo "building this checkout" >&2
mvn -B -ntp -q package -DskipTests
cp target/wormsim.jar "$work/this.jar"
scripts/pipeline-outputs.sh "$work/this.jar" "$work/this-out"
python3 scripts/data-lines.py "$work/this-out" > "$work/this.lines"
files=$(cut -d' ' -f1 "$work/base.lines" | sort -u | wc -l)
lines=$(wc -l < "$work/base.lines")
if cmp -s "$work/base.lines" "$work/this.lines"; then
    echo "identical: $lines data lines in $files files ($base and this checkout; outputs in $work)"
else
    diff "$work/base.lines" "$work/this.lines" | cut -c1-300 | head -40
    echo "DIFFERENT: see diff $work/base.lines $work/this.lines" >&2
    exit 1
fi
