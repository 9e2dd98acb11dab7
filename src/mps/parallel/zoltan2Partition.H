/*---------------------------------------------------------------------------*\
Function
    mps::parallel::zoltan2Partition

Description
    The boxes of a domainDecomposition from Zoltan2's geometric partitioning
    of the particles' positions (each rank gives its own; collective): the
    multi-jagged algorithm, as recursive coordinate bisection (method rcb:
    cuts in halves, across the longer side) or with several cuts a level
    (multiJagged). Zoltan2 keeps the parts' boxes; those are the ranks'
    sub-domains. All Zoltan2 headers stay in zoltan2Partition.C.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/types.H"
#include "parallel/communicator.H"
#include "parallel/domainDecomposition.H"

#include <string>
#include <vector>

namespace mps::parallel
{

//- One box a rank, from the positions of every rank (each rank passes its own); method rcb or
//  multiJagged. With one rank: one box that holds everything.
domainDecomposition zoltan2Partition(const communicator& comm, const std::vector<vector>& positions, std::size_t count,
                                     const std::string& method);

} // namespace mps::parallel
