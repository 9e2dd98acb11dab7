# Sourced by the tests that run mpirun: as root (CI) mpirun wants to be told it may; more ranks than
# cores need --oversubscribe, and ranks that wait should give the core to the others.
if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
export MPS_MPIRUN_OPTIONS="--oversubscribe --mca mpi_yield_when_idle 1 -x OMP_NUM_THREADS"
