/*---------------------------------------------------------------------------*\
Class
    mps::regularisations::collision

Description
    The MPS collision model (Koshizuka, Tamako & Oka 1995; as in Lee et al.
    2011, doi:10.1016/j.cma.2011.02.017): a fluid particle approaching a
    neighbour closer than `distance` loses its approach velocity, with
    restitution coefficient e. The pair is treated as equal masses for a fluid
    neighbour and as an immovable partner for a wall or dummy particle.
    The pass reads positions and velocities as they were before it and applies
    the changes after it, so the result depends neither on the loop order nor
    on the number of threads.

    It removes most of the approaching kinetic energy of every pair it
    touches at restitution 0.2: a damper as much as a stabiliser
    (doc/waves.md).

    Usage (system/mpsSchemes)
        regularisation:
          type: collision
          distance: 0.5        # [l0], in (0, 1)
          restitution: 0.2     # e [-], in [0, 1]
\*---------------------------------------------------------------------------*/
#pragma once

#include "regularisation/particleRegularisation/particleRegularisation.H"

namespace mps::regularisations
{

class collision : public particleRegularisation
{
public:
    collision(const dictionary& dict, scalar l0);
    collision(scalar distance, scalar restitution) : distance_(distance), restitution_(restitution) {}

    correction apply(particles& p, const neighbourList& list, scalar dt, bool predicted) const override;

    //- The collision distance [m]
    scalar reach() const override { return distance_; }

    std::string description() const override;
    bool distributed() const override { return true; }

private:
    //- Collision distance [m]
    scalar distance_;
    //- Restitution coefficient [-]
    scalar restitution_;
};

} // namespace mps::regularisations
