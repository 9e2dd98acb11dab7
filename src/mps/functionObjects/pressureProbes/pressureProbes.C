#include "functionObjects/pressureProbes/pressureProbes.H"

#include "io/dictionary.H"
#include "kernel/weight.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace mps::functionObjects
{

namespace
{
const functionObject::table::add<pressureProbes> registration("pressureProbes");
}

pressureProbes::pressureProbes(const std::string& name, const dictionary& d, const functionObjectContext& context)
    : functionObject(name, d), points_(d.get<std::vector<vector>>("points")), radius_(context.radius)
{
    if (points_.empty()) d.fail("points", "keyword 'points': expected at least one point [m]");
    for (std::size_t k = 0; k < points_.size(); ++k)
        if (const std::string outside = context.outsideDomain(points_[k]); !outside.empty())
            throw inputError(d.whereEntry("points", k) + ": keyword 'points', entry " + std::to_string(k + 1) + ": "
                             + outside + "; expected a point inside it");
    std::ostringstream header;
    header << "# Pressure [Pa] at the probes (kernel-weighted mean over fluid and wall particles within " << radius_
           << " m";
    if (d.found("sensor"))
    {
        const dictionary sensor = d.subDict("sensor");
        const scalar diameter = sensor.get<scalar>("diameter");
        vector tangent = sensor.get<vector>("tangent");
        if (!(diameter > 0.0)) sensor.fail("diameter", "keyword 'diameter': expected the sensor's diameter > 0 [m]");
        if (!(tangent.norm() > 0.0)) sensor.fail("tangent", "keyword 'tangent': expected a direction along the wall");
        sensor.checkUnknownKeys();
        tangent.normalize();
        // The midpoints of n equal parts of the face, each l0/4 long or shorter
        const int n = std::max(1, static_cast<int>(std::ceil(diameter / (0.25 * context.l0))));
        for (int k = 0; k < n; ++k) faceOffsets_.push_back((-0.5 + (k + 0.5) / n) * diameter * tangent);
        header << ", averaged over a sensor face " << diameter << " m across";
    }
    else
        faceOffsets_.push_back(vector::Zero());
    header << ")\n"
           << "# Time [s]";
    for (const vector& x : points_) header << "\tp(" << x.x() << " " << x.y() << ") [Pa]";
    header << "\n";
    openFile(context, "p", header.str());
}

scalar pressureProbes::sample(const particles& p, const vector& x, scalar radius, const parallel::communicator& comm)
{
    scalar sumW = 0.0, sumWp = 0.0;
    for (std::size_t i = 0; i < p.owned(); ++i)
    {
        if (p.type[i] == particleType::dummy) continue;
        const scalar w = kernel::weight((p.position[i] - x).norm(), radius);
        sumW += w;
        sumWp += w * p.pressure[i];
    }
    // Over the ranks (nothing to do on one)
    std::vector<double> sums{sumW, sumWp};
    comm.sum(sums);
    sumW = sums[0];
    sumWp = sums[1];
    return sumW > 0.0 ? sumWp / sumW : std::numeric_limits<scalar>::quiet_NaN();
}

scalar pressureProbes::sampleFace(const particles& p, const vector& x) const
{
    // The Shepard sums of every sample point of the face in one pass over the particles (the
    // particles out of reach of the whole face skipped), then one reduction over the ranks
    const std::size_t n = faceOffsets_.size();
    scalar reach = 0.0;
    for (const vector& offset : faceOffsets_) reach = std::max(reach, offset.norm());
    reach += radius_;
    std::vector<double> sums(2 * n, 0.0); // sum w, sum w p of each sample point
    for (std::size_t i = 0; i < p.owned(); ++i)
    {
        if (p.type[i] == particleType::dummy || (p.position[i] - x).norm() >= reach) continue;
        for (std::size_t k = 0; k < n; ++k)
        {
            const scalar w = kernel::weight((p.position[i] - x - faceOffsets_[k]).norm(), radius_);
            sums[2 * k] += w;
            sums[2 * k + 1] += w * p.pressure[i];
        }
    }
    comm().sum(sums);
    // The mean of the sample points that have a particle near; NaN if none has
    scalar sum = 0.0;
    int count = 0;
    for (std::size_t k = 0; k < n; ++k)
    {
        if (!(sums[2 * k] > 0.0)) continue;
        sum += sums[2 * k + 1] / sums[2 * k];
        ++count;
    }
    return count > 0 ? sum / count : std::numeric_limits<scalar>::quiet_NaN();
}

void pressureProbes::writeRow(std::ostream& os, const particles& p, scalar)
{
    for (const vector& x : points_) os << "\t" << sampleFace(p, x);
}

} // namespace mps::functionObjects
