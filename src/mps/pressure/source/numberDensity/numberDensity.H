/*---------------------------------------------------------------------------*\
Class
    mps::ppeSources::numberDensity

Description
    The source of Koshizuka & Oka (1996), relaxed:

        b_i = gamma (rho / dt^2) (n*_i - n0) / n0

    gamma the relaxation [-]. Water enclosed with no free surface gains
    kinetic energy without bound under it (doc/stability.md).

    Usage (system/mpsSchemes)
        pressurePoisson:
          source: numberDensity
          relaxation: 0.2      # gamma, in (0, 1]
\*---------------------------------------------------------------------------*/
#pragma once

#include "pressure/source/ppeSource/ppeSource.H"

namespace mps::ppeSources
{

class numberDensity : public ppeSource
{
public:
    numberDensity(const dictionary& dict, const kernel::discretisation& disc);

    scalar value(const particles& p, std::size_t i, scalar rho, scalar dt) const override
    {
        return relaxation_ * rho / (dt * dt) * densityError(p, i);
    }
    bool keepsEnclosedWaterAtRest() const override { return false; }
    bool distributed() const override { return true; }

private:
    //- gamma [-]
    scalar relaxation_;
};

} // namespace mps::ppeSources
