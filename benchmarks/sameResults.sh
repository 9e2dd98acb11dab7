#!/usr/bin/env bash
# Does a change leave the results as they were? Builds an earlier commit in a scratch worktree, runs
# the same short cases with it and with this checkout's build (each with its own tutorials, as a
# user of that version would), and compares every written particle file and function-object log
# byte for byte. For refactors, which must not change a bit (doc/developerGuide.md).
#     benchmarks/sameResults.sh REV [WORK_DIR=run/sameResults]
# About 10 minutes on two cores besides the build of REV; OMP_NUM_THREADS is passed on (the
# results do not depend on it).
set -uo pipefail
project=$(cd "$(dirname "$0")/.." && pwd)
rev=${1:?usage: benchmarks/sameResults.sh REV [WORK_DIR]}
work=$(mkdir -p "${2:-run/sameResults}" && cd "${2:-run/sameResults}" && pwd)
before="$work/worktree"

if [ ! -x "$before/bin/mpsOvertoppingFoam" ] || [ "$(git -C "$before" rev-parse HEAD 2>/dev/null)" != "$(git -C "$project" rev-parse "$rev")" ]; then
    rm -rf "$before"; git -C "$project" worktree prune
    git -C "$project" worktree add --detach "$before" "$rev" > /dev/null || exit 1
    (cd "$before" && ./Allwmake > "$work/build.log" 2>&1) || { echo "sameResults: the build of $rev failed ($work/build.log)"; exit 1; }
fi

# runs PROJECT OUT: the cases, with PROJECT's build and tutorials
runs()
{
    local p=$1 out=$2
    rm -rf "$out"; mkdir -p "$out"
    one()  # NAME TUTORIAL_DIR [key value]...
    {
        local name=$1 tutorial=$2; shift 2
        MPS_PROJECT_DIR=$p "$p/test/regression/runTutorial.sh" "$tutorial" "$out/$name" "$@" > "$out/$name.log" 2>&1 \
            || echo "sameResults: $name failed with $p ($out/$name.log)"
    }
    edited()  # NAME SED_ON_mpsSchemes [key value]...: the dam break with its schemes edited
    {
        local name=$1 expr=$2; shift 2
        rm -rf "$out/$name.case"; cp -r "$p/tutorials/damBreak" "$out/$name.case"
        sed -i "$expr" "$out/$name.case/system/mpsSchemes"
        one "$name" "$out/$name.case" "$@"
    }
    # The flume (paddle, damping zone) on the standard scheme, which its tutorial ran until the wave
    # scheme; the file is this checkout's, so that an older version runs the same case.
    rm -rf "$out/standardFlume.case"; cp -r "$p/tutorials/waveFlume" "$out/standardFlume.case"
    cp "$project/benchmarks/modules/standardScheme/system/mpsSchemes" "$out/standardFlume.case/system/"
    one standardFlume "$out/standardFlume.case" endTime 1.5
    one damBreak "$p/tutorials/damBreak"
    one hydrostatic "$p/tutorials/hydrostatic"
    one squareDroplet "$p/tutorials/squareDroplet"
    one staticDroplet "$p/tutorials/staticDroplet" endTime 2e-3
    one stillTankSurface "$p/tutorials/stillTankSurface"
    one verticalBreakwater "$p/tutorials/verticalBreakwater" endTime 1.0
    one waveFlume "$p/tutorials/waveFlume" endTime 1.5
    one damBreakPlainGradient "$p/tutorials/damBreak" endTime 0.05 mpsSchemes.type plain
    # Without the entries the other models read, so that either version takes the file.
    edited damBreakMixed 's/^  relaxation:.*/  source: mixed/' endTime 0.05
    edited damBreakHigherOrder 's/^  relaxation:.*/  source: higherOrder/' endTime 0.05
    edited damBreakNoCollision 's/type: koshizuka /type: none /; s/type: collision /type: none /' endTime 0.05
}

runs "$before" "$work/before" &
runs "$project" "$work/after"
wait

differ=0; files=0
while IFS= read -r f; do
    files=$((files + 1))
    if ! cmp -s "$work/before/$f" "$work/after/$f"; then echo "differs: $f"; differ=$((differ + 1)); fi
done < <(cd "$work/before" && find . \( -name '*.vtp' -o -path '*postProcessing*.dat' \) -not -path '*/.*' | sort)
echo "sameResults: $files files of $rev compared with this checkout: $differ differ"
[ "$files" -gt 0 ] && [ "$differ" -eq 0 ]
