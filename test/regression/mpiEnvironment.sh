# Sourced by the tests that run mpirun: as root (CI) mpirun wants to be told it may; more ranks than
# cores need --oversubscribe, and ranks that wait should give the core to the others.
if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
export MPS_MPIRUN_OPTIONS="--oversubscribe --mca mpi_yield_when_idle 1 -x OMP_NUM_THREADS"

# runOnRanks RANKS [ARGS...]: mpsOvertoppingFoam -parallel on the case in the current directory over
# RANKS ranks (its decomposeParDict set to them), one OpenMP thread each, stopped after 600 s
runOnRanks()
{
    local ranks=$1; shift
    sed -i "s/^numberOfSubdomains:.*/numberOfSubdomains: $ranks/" system/decomposeParDict
    # shellcheck disable=SC2086
    OMP_NUM_THREADS=1 timeout 600 mpirun -np "$ranks" $MPS_MPIRUN_OPTIONS mpsOvertoppingFoam -parallel -case . "$@"
}
