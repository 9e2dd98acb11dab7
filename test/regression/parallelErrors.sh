#!/usr/bin/env bash
# What goes wrong in a run over several MPI ranks stops every rank with one clear message, not a
# hang (each run has 120 s):
#     parallelErrors.sh DAMBREAK_DIR WORK_DIR
set -uo pipefail
damBreak=$1; work=$2
. "${MPS_PROJECT_DIR:?}/etc/bashrc"
. "$(dirname "$0")/mpiEnvironment.sh"
export OMP_NUM_THREADS=1
fail() { echo "FAIL: $*"; exit 1; }
# expect NAME STATUS PATTERN ARGS...: mpirun ARGS in the case, exit status STATUS, the pattern in the
# output once
expect()
{
    local name=$1 status=$2 pattern=$3; shift 3
    # shellcheck disable=SC2086
    timeout 120 mpirun $MPS_MPIRUN_OPTIONS "$@" > "log.$name" 2>&1
    local got=$?
    [ $got -ne 124 ] || fail "$name: still running after 120 s (a hang)"
    [ $got -eq "$status" ] || [ "$status" = nonzero -a $got -ne 0 ] || fail "$name: exit status $got, expected $status"
    [ "$(grep -cE "$pattern" "log.$name")" -eq 1 ] || { cat "log.$name"; fail "$name: '$pattern' not said once"; }
    echo "ok: $name: $(grep -E "$pattern" "log.$name")"
}
rm -rf "$work"; mkdir -p "$work"
cp -r "$damBreak" "$work/damBreak"
cd "$work/damBreak" && ./Allclean && mpsParticleGen -case . > log.mpsParticleGen 2>&1 || fail "mpsParticleGen"
expect withoutParallel 1 "started on 2 MPI ranks without -parallel" -np 2 mpsOvertoppingFoam -case .
expect wrongSubdomains 1 "system/decomposeParDict:[0-9]+:[0-9]+: keyword 'numberOfSubdomains': 2 sub-domains, but the run has 3" \
    -np 3 mpsOvertoppingFoam -parallel -case .
sed -i 's/^method: rcb.*/method: metis/' system/decomposeParDict
expect unknownMethod 1 "system/decomposeParDict:[0-9]+:[0-9]+: .*method" -np 2 mpsOvertoppingFoam -parallel -case .
rm system/decomposeParDict
expect noDecomposeParDict 1 "system/decomposeParDict: not found" -np 2 mpsOvertoppingFoam -parallel -case .
printf 'numberOfSubdomains: 2\nmethod: rcb\n' > system/decomposeParDict
sed -i 's/^  relaxation:.*/  source: higherOrder/' system/mpsSchemes
expect notDistributedYet 1 "mpsSchemes: the PPE source .* is not available in a run over several ranks \(-parallel\) yet" \
    -np 2 mpsOvertoppingFoam -parallel -case .
