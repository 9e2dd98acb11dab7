/*---------------------------------------------------------------------------*\
Class
    mps::ppeSources::higherOrder

Description
    The higher-order source (Khayyer & Gotoh 2009,
    doi:10.1016/j.coastaleng.2008.10.004) with the error-compensating terms of
    Khayyer & Gotoh (2011, doi:10.1016/j.jcp.2011.01.009), whose weights grow
    with the number-density error e = (n*_i - n0)/n0 and its rate:

        b_i = -(1 + |e|) (rho / dt) <div u*>_i + |dt <div u*>_i| (rho / dt^2) e,

    the divergence from the rate of change of the number density,
    <div u*> = -(1/n0) D(n*)/Dt (operators::numberDensityRateDivergence).
    There to be compared, not to be used yet (doc/waves.md).

    Usage (system/mpsSchemes)
        pressurePoisson:
          source: higherOrder
\*---------------------------------------------------------------------------*/
#pragma once

#include "pressure/source/ppeSource/ppeSource.H"

#include <cmath>
#include <vector>

namespace mps::ppeSources
{

class higherOrder : public ppeSource
{
public:
    higherOrder(const dictionary& dict, const kernel::discretisation& disc);

    bool usesVelocity() const override { return true; }
    void prepare(const particles& p, const neighbourList& list) override;
    void velocityDivergence(const particles& p, const neighbourList& list, const std::vector<vector>& u,
                            std::vector<scalar>& result) const override;
    scalar value(const particles& p, std::size_t i, scalar rho, scalar dt) const override
    {
        const scalar e = densityError(p, i);
        const scalar div = divergence_[i];
        return -(1.0 + std::abs(e)) * rho / dt * div + std::abs(dt * div) * rho / (dt * dt) * e;
    }

private:
    scalar numberDensityRadius_;
    //- -(1/n0) D(n*)/Dt of every particle [1/s]
    std::vector<scalar> divergence_;
};

} // namespace mps::ppeSources
