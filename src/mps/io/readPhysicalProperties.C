#include "io/readPhysicalProperties.H"

#include "io/dictionary.H"

namespace mps
{

physicalProperties readPhysicalProperties(const std::filesystem::path& caseDir)
{
    physicalProperties props;
    const dictionary transport = dictionary::read(caseDir, "constant/transportProperties");
    props.rho = transport.get<double>("rho");
    props.nu = transport.get<double>("nu");
    if (!(props.rho > 0.0)) transport.fail("rho", "keyword 'rho': expected a positive density [kg/m^3]");
    if (props.nu < 0.0) transport.fail("nu", "keyword 'nu': expected a viscosity >= 0 [m^2/s]");
    props.sigma = transport.getOrDefault<double>("sigma", 0.0);
    if (props.sigma < 0.0)
        transport.fail("sigma", "keyword 'sigma': expected a surface-tension coefficient >= 0 [N/m]");
    transport.checkUnknownKeys();

    const dictionary gravity = dictionary::read(caseDir, "constant/g");
    props.g = gravity.get<vector>("value");
    gravity.checkUnknownKeys();
    return props;
}

} // namespace mps
