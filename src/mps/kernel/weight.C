#include "kernel/weight.H"

#include <cmath>

namespace mps::kernel
{

latticeConstants computeLatticeConstants(scalar re, scalar l0, int dimension)
{
    const int m = static_cast<int>(std::ceil(re / l0)) + 1;
    const int mz = dimension == 3 ? m : 0;
    scalar sumW = 0.0;
    scalar sumR2W = 0.0;
    for (int i = -m; i <= m; ++i)
    {
        for (int j = -m; j <= m; ++j)
        {
            for (int k = -mz; k <= mz; ++k)
            {
                if (i == 0 && j == 0 && k == 0)
                {
                    continue;
                }
                const scalar r2 = l0 * l0 * scalar(i * i + j * j + k * k);
                const scalar w = weight(std::sqrt(r2), re);
                sumW += w;
                sumR2W += r2 * w;
            }
        }
    }
    return {sumW, sumW > 0.0 ? sumR2W / sumW : 0.0};
}

scalar flatSurfaceSum(scalar re, scalar l0, int dimension)
{
    // The lattice below a surface at height 0: the last coordinate negative; the surface row's
    // own neighbours pull sideways and cancel.
    const int m = static_cast<int>(std::ceil(re / l0)) + 1;
    const int mz = dimension == 3 ? m : 0;
    scalar sum = 0.0;
    for (int i = -m; i <= m; ++i)
    {
        for (int k = -mz; k <= mz; ++k)
        {
            for (int j = -m; j < 0; ++j)
            {
                const scalar r = l0 * std::sqrt(scalar(i * i + j * j + k * k));
                sum += weight(r, re) / (r * r) * (-j * l0);
            }
        }
    }
    return sum;
}

} // namespace mps::kernel
