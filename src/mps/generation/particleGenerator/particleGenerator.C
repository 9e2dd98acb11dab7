#include "generation/particleGenerator/particleGenerator.H"

#include "core/memoryUsage.H"
#include "io/dictionary.H"
#include "kernel/discretisation.H"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

namespace mps
{

namespace
{

scalar cross(const vector& a, const vector& b) { return a[0] * b[1] - a[1] * b[0]; }

//- Distance from x to segment ab, and the projection parameter t (unclamped)
scalar segmentDistance(const vector& a, const vector& b, const vector& x, scalar& t)
{
    const vector ab = b - a;
    const scalar len2 = ab.squaredNorm();
    t = len2 > 0.0 ? (x - a).dot(ab) / len2 : 0.0;
    const scalar tc = std::clamp(t, 0.0, 1.0);
    return (x - (a + tc * ab)).norm();
}

bool insidePolygon(const std::vector<vector>& poly, const vector& x)
{
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    {
        const vector& a = poly[i];
        const vector& b = poly[j];
        if ((a[1] > x[1]) != (b[1] > x[1]) && x[0] < (b[0] - a[0]) * (x[1] - a[1]) / (b[1] - a[1]) + a[0])
        {
            in = !in;
        }
    }
    return in;
}

scalar polygonBoundaryDistance(const std::vector<vector>& poly, const vector& x)
{
    scalar d = std::numeric_limits<scalar>::max();
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    {
        scalar t;
        d = std::min(d, segmentDistance(poly[j], poly[i], x, t));
    }
    return d;
}

} // namespace

particleGenerator::region particleGenerator::readRegion(const dictionary& d, bool wall)
{
    region r;
    r.name = d.get<std::string>("name");
    const std::vector<std::string> types = wall ? std::vector<std::string>{"box", "polygon", "circle", "polyline"}
                                                : std::vector<std::string>{"box", "polygon", "circle"};
    r.type = d.getChoice("type", types);
    if (r.type == "box")
    {
        r.min = d.get<vector>("min");
        r.max = d.get<vector>("max");
        if (!((r.max - r.min).array() > 0.0).all())
            d.fail("max", "keyword 'max': every component must exceed the one of 'min'");
    }
    else if (r.type == "circle")
    {
        r.centre = d.get<vector>("centre");
        r.radius = d.get<double>("radius");
        if (!(r.radius > 0.0)) d.fail("radius", "keyword 'radius': expected a positive radius [m]");
    }
    else
    {
        r.points = d.get<std::vector<vector>>("points");
        const std::size_t needed = r.type == "polygon" ? 3 : 2;
        if (r.points.size() < needed)
            d.fail("points", "keyword 'points': a " + r.type + " needs at least " + std::to_string(needed) + " points");
        if (r.type == "polyline")
        {
            r.solidSide = d.getChoice("solid", {"left", "right"}) == "left" ? 1 : -1;
        }
    }
    if (!wall)
    {
        r.velocity = d.getOrDefault<vector>("velocity", vector::Zero());
        r.surfaceByVolume = d.getChoice("surface", {"lattice", "volume"}, "lattice") == "volume";
    }
    d.checkUnknownKeys();
    return r;
}

particleGenerator::particleGenerator(const std::filesystem::path& caseDir)
{
    const dictionary dict = dictionary::read(caseDir, "system/particleDict");
    l0_ = dict.get<double>("particleSpacing");
    if (!(l0_ > 0.0)) dict.fail("particleSpacing", "keyword 'particleSpacing': expected a positive spacing [m]");
    origin_ = dict.getOrDefault<vector>("origin", vector::Zero());

    kernel::discretisation disc(l0_, 2.1, 2.1, 3.1);
    if (std::filesystem::exists(caseDir / "system/mpsSchemes"))
    {
        disc = kernel::discretisation::read(dictionary::read(caseDir, "system/mpsSchemes"), l0_);
    }
    const scalar eps = 1e-9;
    wallLayers_ = dict.getOrDefault<int>(
        "wallLayers", static_cast<int>(std::floor(std::max(disc.reGradient, disc.reLaplacian) / l0_ + eps)));
    dummyLayers_ =
        dict.getOrDefault<int>("dummyLayers", static_cast<int>(std::floor(disc.reNumberDensity / l0_ + eps)));
    if (wallLayers_ < 1) dict.fail("wallLayers", "keyword 'wallLayers': expected at least 1 layer");
    if (dummyLayers_ < 0) dict.fail("dummyLayers", "keyword 'dummyLayers': expected 0 or more layers");

    if (dict.found("domain"))
    {
        const dictionary domain = dict.subDict("domain");
        hasDomain_ = true;
        domainMin_ = domain.get<vector>("min");
        domainMax_ = domain.get<vector>("max");
        domain.checkUnknownKeys();
    }
    for (const dictionary& d : dict.getList("fluid")) fluid_.push_back(readRegion(d, false));
    if (dict.found("walls"))
    {
        for (const dictionary& d : dict.getList("walls")) walls_.push_back(readRegion(d, true));
    }
    else
    {
        dict.getOrDefault<std::string>("walls", "");
    }
    dict.checkUnknownKeys();
    checkMemory(dict);
}

double particleGenerator::estimatedParticles() const
{
    auto perimeter = [](const std::vector<vector>& points, bool closed)
    {
        scalar length = 0.0;
        for (std::size_t k = 1; k < points.size(); ++k) length += (points[k] - points[k - 1]).norm();
        if (closed && points.size() > 2) length += (points.front() - points.back()).norm();
        return length;
    };
    auto polygonArea = [](const std::vector<vector>& points)
    {
        scalar twice = 0.0;
        for (std::size_t k = 0, j = points.size() - 1; k < points.size(); j = k++) twice += cross(points[j], points[k]);
        return 0.5 * std::abs(twice);
    };
    auto area = [&](const region& r)
    {
        if (r.type == "box") return (r.max - r.min).prod();
        if (r.type == "circle") return std::numbers::pi * r.radius * r.radius;
        return polygonArea(r.points);
    };
    const scalar thickness = (wallLayers_ + dummyLayers_) * l0_;
    double total = 0.0;
    for (const region& r : fluid_) total += area(r);
    for (const region& r : walls_)
    {
        if (r.type == "polyline")
            total += perimeter(r.points, false) * thickness;
        else if (r.type == "box")
            total += std::min(area(r), 2.0 * (r.max - r.min).sum() * thickness);
        else if (r.type == "circle")
            total += std::min(area(r), 2.0 * std::numbers::pi * r.radius * thickness);
        else
            total += std::min(area(r), perimeter(r.points, true) * thickness);
    }
    return total / (l0_ * l0_);
}

void particleGenerator::checkMemory(const dictionary& dict) const
{
    const double memory = double(physicalMemoryBytes());
    const double particles = estimatedParticles();
    const double needed = particles * double(solverBytesPerParticle);
    if (memory <= 0.0 || needed <= memory) return;
    // The count goes as l0^-2: the finest spacing whose particles fit.
    const double finest = l0_ * std::sqrt(needed / memory);
    std::ostringstream s;
    s << std::setprecision(3) << "keyword 'particleSpacing': " << l0_ << " m would make about " << particles
      << " particles, which need about " << needed / double(1u << 30) << " GiB in the solver ("
      << solverBytesPerParticle << " bytes a particle), more than the " << memory / double(1u << 30)
      << " GiB of memory of this machine; expected a spacing of at least " << finest << " m";
    dict.fail("particleSpacing", s.str());
}

bool particleGenerator::inside(const region& r, const vector& x)
{
    if (r.type == "box") return (x.array() > r.min.array()).all() && (x.array() < r.max.array()).all();
    if (r.type == "circle") return (x - r.centre).norm() < r.radius;
    return insidePolygon(r.points, x);
}

scalar particleGenerator::depth(const region& r, const vector& x)
{
    if (r.type == "box")
    {
        if (!inside(r, x)) return -1.0;
        return std::min((x - r.min).minCoeff(), (r.max - x).minCoeff());
    }
    if (r.type == "circle")
    {
        return inside(r, x) ? r.radius - (x - r.centre).norm() : -1.0;
    }
    if (r.type == "polygon")
    {
        return insidePolygon(r.points, x) ? polygonBoundaryDistance(r.points, x) : -1.0;
    }
    // Polyline: nearest segment; where two segments are equally near (a corner), the one on which x
    // lies most clearly to one side decides the side.
    const std::size_t nSeg = r.points.size() - 1;
    // A polyline back at its first point (a closed tank) has no free ends: its closing corner is a
    // corner like the others.
    const bool closed = (r.points.front() - r.points.back()).norm() <= 1e-12 * (r.points[1] - r.points[0]).norm();
    scalar best = std::numeric_limits<scalar>::max();
    scalar bestSide = 0.0;
    bool beyondEnd = false;
    for (std::size_t s = 0; s < nSeg; ++s)
    {
        const vector& a = r.points[s];
        const vector& b = r.points[s + 1];
        scalar t;
        const scalar d = segmentDistance(a, b, x, t);
        const scalar side = cross(b - a, x - a) / (b - a).norm();
        const bool closer = d < best - 1e-12;
        const bool tie = std::abs(d - best) <= 1e-12;
        if (closer || (tie && std::abs(side) > std::abs(bestSide)))
        {
            best = d;
            bestSide = side;
            beyondEnd = !closed && ((s == 0 && t < 0.0) || (s == nSeg - 1 && t > 1.0));
        }
    }
    // No rounded caps beyond the free ends of the polyline.
    if (beyondEnd || bestSide * r.solidSide <= 0.0) return -1.0;
    return best;
}

void particleGenerator::laySurfaceByVolume(std::vector<std::pair<vector, int>>& fluid, int regionIndex) const
{
    const region& r = fluid_[std::size_t(regionIndex)];
    // The top particle of the region in each lattice column
    std::map<long, std::size_t> top;
    for (std::size_t k = 0; k < fluid.size(); ++k)
    {
        if (fluid[k].second != regionIndex) continue;
        const long i = std::lround((fluid[k].first.x() - origin_.x()) / l0_ - 0.5);
        const auto [it, added] = top.try_emplace(i, k);
        if (!added && fluid[k].first.y() > fluid[it->second].first.y()) it->second = k;
    }
    auto occupied = [&](const vector& x)
    {
        for (const region& w : walls_)
            if (depth(w, x) >= 0.0) return true;
        for (const auto& [y, f] : fluid)
            if ((y - x).norm() < 1e-6 * l0_) return true;
        return false;
    };
    std::vector<std::size_t> removed;
    scalar carried = 0.0; // rows of water the columns so far hold more than they have particles for
    long previous = std::numeric_limits<long>::min();
    for (const auto& [i, k] : top)
    {
        if (i != previous + 1) carried = 0.0; // a gap: the surface starts again
        previous = i;
        const vector x = fluid[k].first;
        const vector above = x + vector(0.0, l0_);
        if (occupied(above)) continue; // not a free surface here (a lid, another region)
        // The surface on the column's centre line lies between x and the point above (the row rule
        // put x in and that point out): find it by bisection.
        scalar lo = x.y(), hi = above.y();
        for (int it = 0; it < 50; ++it)
        {
            const scalar mid = 0.5 * (lo + hi);
            (inside(r, vector(x.x(), mid)) ? lo : hi) = mid;
        }
        // The water above the top particle's cell, in rows: from -1/2 to +1/2
        carried += (lo - (x.y() + 0.5 * l0_)) / l0_;
        if (carried > 0.5)
        {
            fluid.emplace_back(above, regionIndex);
            carried -= 1.0;
        }
        else if (carried < -0.5)
        {
            removed.push_back(k);
            carried += 1.0;
        }
    }
    std::sort(removed.rbegin(), removed.rend());
    for (std::size_t k : removed) fluid.erase(fluid.begin() + std::ptrdiff_t(k));
}

particles particleGenerator::generate(particleFileInfo& info) const
{
    // Bounding box of all shapes, padded by the wall thickness.
    vector lo = vector::Constant(std::numeric_limits<scalar>::max());
    vector hi = -lo;
    auto extend = [&](const region& r)
    {
        if (r.type == "box")
        {
            lo = lo.cwiseMin(r.min);
            hi = hi.cwiseMax(r.max);
        }
        if (r.type == "circle")
        {
            lo = lo.cwiseMin(vector(r.centre.array() - r.radius));
            hi = hi.cwiseMax(vector(r.centre.array() + r.radius));
        }
        for (const vector& x : r.points)
        {
            lo = lo.cwiseMin(x);
            hi = hi.cwiseMax(x);
        }
    };
    for (const auto& r : fluid_) extend(r);
    for (const auto& r : walls_) extend(r);
    const scalar thickness = (wallLayers_ + dummyLayers_) * l0_;
    lo.array() -= thickness + l0_;
    hi.array() += thickness + l0_;

    Eigen::Matrix<long, nDim, 1> first, last;
    for (int d = 0; d < nDim; ++d)
    {
        first[d] = static_cast<long>(std::floor((lo[d] - origin_[d]) / l0_));
        last[d] = static_cast<long>(std::ceil((hi[d] - origin_[d]) / l0_));
    }

    particles p;
    for (const auto& r : fluid_) p.regionNames.push_back(r.name);
    for (const auto& r : walls_) p.regionNames.push_back(r.name);

    struct solidPoint
    {
        vector x;
        scalar depth;
        int region;
    };
    std::vector<solidPoint> solid;
    std::vector<std::pair<vector, int>> fluid;
    const scalar tol = 1e-9 * l0_;
    for (long j = first[1]; j <= last[1]; ++j)
    {
        for (long i = first[0]; i <= last[0]; ++i)
        {
            const vector x = origin_ + l0_ * vector(scalar(i) + 0.5, scalar(j) + 0.5);
            scalar minDepth = std::numeric_limits<scalar>::max();
            int solidRegion = -1;
            for (std::size_t w = 0; w < walls_.size(); ++w)
            {
                const scalar d = depth(walls_[w], x);
                if (d >= 0.0 && d < minDepth)
                {
                    minDepth = d;
                    solidRegion = static_cast<int>(fluid_.size() + w);
                }
            }
            if (solidRegion >= 0)
            {
                if (minDepth < thickness - tol) solid.push_back({x, minDepth, solidRegion});
                continue;
            }
            for (std::size_t f = 0; f < fluid_.size(); ++f)
            {
                if (inside(fluid_[f], x))
                {
                    fluid.emplace_back(x, static_cast<int>(f));
                    break;
                }
            }
        }
    }
    for (std::size_t f = 0; f < fluid_.size(); ++f)
    {
        if (fluid_[f].surfaceByVolume) laySurfaceByVolume(fluid, static_cast<int>(f));
    }
    // Fluid first, by region, so ids read naturally in ParaView.
    std::stable_sort(fluid.begin(), fluid.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    std::int64_t nextId = 0;
    for (const auto& [x, r] : fluid)
    {
        p.append(x, particleType::fluid, nextId++, r);
        p.velocity.back() = fluid_[std::size_t(r)].velocity;
    }
    for (const auto& s : solid)
    {
        const particleType t = s.depth < wallLayers_ * l0_ - tol ? particleType::wall : particleType::dummy;
        p.append(s.x, t, nextId++, s.region);
    }

    info.particleSpacing = l0_;
    info.time = 0.0;
    if (hasDomain_)
    {
        info.domainMin = domainMin_;
        info.domainMax = domainMax_;
    }
    else
    {
        // Default: the box of all particles with a quarter of its largest extent added on every side.
        vector pmin = p.size() ? p.position[0] : vector::Zero();
        vector pmax = pmin;
        for (const vector& x : p.position)
        {
            pmin = pmin.cwiseMin(x);
            pmax = pmax.cwiseMax(x);
        }
        const scalar pad = 0.25 * (pmax - pmin).maxCoeff();
        info.domainMin = pmin.array() - pad;
        info.domainMax = pmax.array() + pad;
    }
    return p;
}

} // namespace mps
