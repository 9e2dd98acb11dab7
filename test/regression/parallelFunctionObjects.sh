#!/usr/bin/env bash
# The function objects over several MPI ranks write what the serial run writes: the hydrostatic tank
# to 0.3 s (before round-off parts the runs, doc/parallel.md) with wave gauges, pressure probes, the
# energy and the tutorial's wall force, serial and on RANKS ranks; every column of every row within TOLERANCE (relative to the
# column's largest value):
#     parallelFunctionObjects.sh TUTORIAL_DIR WORK_DIR RANKS TOLERANCE
set -euo pipefail
tutorial=$1; work=$2; ranks=$3; tolerance=$4
export MPS_PROJECT_DIR=${MPS_PROJECT_DIR:?}
. "$MPS_PROJECT_DIR/etc/bashrc"
. "$(dirname "$0")/mpiEnvironment.sh"
export OMP_NUM_THREADS=1
make()
{
    rm -rf "$1"; mkdir -p "$(dirname "$1")"; cp -r "$tutorial" "$1"; "$1/Allclean"
    sed -i 's/^endTime:.*/endTime: 0.3/; s/^writeInterval:.*/writeInterval: 0.1/' "$1/system/controlDict"
    # Under the tutorial's own `functions` (its wall force)
    cat > "$1/functions.extra" <<'END'
  gauges:
    type: waveGauges
    x: [0.1, 0.25, 0.48]
  probes:
    type: pressureProbes
    points: [[0.1, 0.02], [0.25, 0.1], [0.49, 0.05]]
  energy:
    type: energy
END
    sed -i "/^functions:/r $1/functions.extra" "$1/system/controlDict"; rm "$1/functions.extra"
    sed -i "s/^numberOfSubdomains:.*/numberOfSubdomains: $ranks/" "$1/system/decomposeParDict"
}
make "$work/serial"; make "$work/parallel"
(cd "$work/serial" && ./Allrun)
(cd "$work/parallel" && ./Allrun-parallel)
for f in gauges/0/surfaceHeight.dat probes/0/p.dat energy/0/energy.dat incompressibility/0/incompressibility.dat \
    wallForce/0/forces.dat; do
    /usr/bin/python3 "$(dirname "$0")/compareLogs.py" "$work/serial/postProcessing/$f" "$work/parallel/postProcessing/$f" \
        "$tolerance"
done
echo "PASS (parallelFunctionObjects)"
