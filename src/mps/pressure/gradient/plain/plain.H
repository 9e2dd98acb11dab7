/*---------------------------------------------------------------------------*\
Class
    mps::pressureGradients::plain

Description
    The gradient of Koshizuka & Oka (1996) as written, q_ij = p_j - p_i:
    exact for a linear field on the lattice, but the pair force can pull
    particles together where p_j < p_i, which clusters them unless something
    else (collisions) keeps them apart.

    Usage (system/mpsSchemes)
        gradient:
          type: plain
\*---------------------------------------------------------------------------*/
#pragma once

#include "pressure/gradient/pressureGradient/pressureGradient.H"

namespace mps::pressureGradients
{

class plain : public pressureGradient
{
public:
    plain(const dictionary& dict, const kernel::discretisation& disc);

    void apply(const particles& p, const neighbourList& list, const std::vector<scalar>& phi,
               std::vector<vector>& result) const override;
    bool distributed() const override { return true; }
};

} // namespace mps::pressureGradients
