#include "core/phaseTimers.H"

#include <algorithm>
#include <iomanip>
#include <vector>

namespace mps
{

phaseTimers phaseTimers::largestOver(const parallel::communicator& comm) const
{
    phaseTimers largest = *this;
    std::vector<double> seconds(seconds_.begin(), seconds_.end());
    comm.max(seconds);
    std::copy(seconds.begin(), seconds.end(), largest.seconds_.begin());
    return largest;
}

void phaseTimers::report(std::ostream& os, long steps, std::size_t particles) const
{
    const double particleSteps = double(std::max(1L, steps)) * double(std::max<std::size_t>(1, particles));
    double total = 0.0;
    for (double s : seconds_) total += s;
    os << "Phase                         seconds   us/particle-step   share\n";
    for (int p = 0; p < nPhases; ++p)
    {
        os << std::left << std::setw(28) << names[p] << std::right << std::fixed << std::setprecision(3)
           << std::setw(10) << seconds_[p] << std::setw(19) << 1e6 * seconds_[p] / particleSteps << std::setw(7)
           << std::setprecision(1) << (total > 0 ? 100.0 * seconds_[p] / total : 0.0) << " %\n";
    }
    os << std::left << std::setw(28) << "total (timed phases)" << std::right << std::setprecision(3) << std::setw(10)
       << total << std::setw(19) << 1e6 * total / particleSteps << "\n";
    os << std::defaultfloat;
}

} // namespace mps
