/*---------------------------------------------------------------------------*\
Class
    mps::laplacianModels::standard

Description
    The Laplacian of Koshizuka & Oka (1996, doi:10.13182/NSE96-A24205; paper
    eq. 3):

        <lap phi>_i = (2D / (lambda n0)) sum_{j != i} (phi_j - phi_i) w(r_ij),

    w the standard weight of the Laplacian radius, n0 and lambda those of the
    lattice at that radius (kernel/discretisation). Exact for a quadratic
    field on the lattice.

    Usage (system/mpsSchemes)
        laplacian:
          type: standard
\*---------------------------------------------------------------------------*/
#pragma once

#include "operators/laplacian/laplacianModel/laplacianModel.H"

namespace mps::laplacianModels
{

class standard : public pairwiseLaplacian<standard>
{
public:
    standard(const dictionary& dict, const kernel::discretisation& disc);

    scalar weight(scalar r) const { return kernel::weight(r, radius_); }
    //- 2D / (lambda n0) [1/m^2]
    scalar coefficient() const { return coefficient_; }
    scalar radius() const override { return radius_; }
    std::string description() const override { return "standard"; }
    bool distributed() const override { return true; }

private:
    scalar radius_;
    scalar coefficient_;
};

} // namespace mps::laplacianModels
