# Sourced by the regression scripts: the water balance of a run from its log.
#     read -r initial final removed < <(waterBalance log.mpsOvertoppingFoam)
# initial: fluid particles at the start; final: at the end; removed: taken out on leaving the domain.
waterBalance()
{
    local initial counts
    initial=$(sed -n 's/^Starting from time 0 ([0-9]* particles: \([0-9]*\) fluid.*/\1/p' "$1")
    counts=$(sed -n 's/^Fluid particles: \([0-9]*\) at the end, \([0-9]*\) removed.*/\1 \2/p' "$1")
    echo "$initial $counts"
}
