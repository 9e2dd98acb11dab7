/*---------------------------------------------------------------------------*\
Description
    The physical properties of a case from its dictionaries:
    constant/transportProperties (rho, nu, sigma) and constant/g (value).
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/physicalProperties.H"

#include <filesystem>

namespace mps
{

//- Read constant/transportProperties and constant/g of caseDir
physicalProperties readPhysicalProperties(const std::filesystem::path& caseDir);

} // namespace mps
