#include "sph/forces/SurfaceTensionSettings.hpp"

#include <sstream>

namespace sph
{

scalar SurfaceTensionSettings::continuumCoefficient()
{
    return 120/(31*pi);
}


SurfaceTensionSettings::Model SurfaceTensionSettings::readModel(const Dictionary& transportProperties)
{
    return transportProperties.getWord("surfaceTensionModel", {"attraction", "surfaceAttraction"},
                                       "attraction") == "attraction"
         ? Model::attraction : Model::surfaceAttraction;
}


SurfaceTensionSettings SurfaceTensionSettings::read
(
    const Dictionary& transportProperties,
    const Dictionary& sphSchemes,
    const Kernel& kernel,
    scalar l0
)
{
    SurfaceTensionSettings s;
    s.sigma = transportProperties.getOrDefault<double>("sigma", 0);
    if (!(s.sigma >= 0))
    {
        transportProperties.fail("sigma", "the surface tension gamma must be >= 0 (0 switches it off)");
    }
    if (!s.enabled())
    {
        // Entries that belong to the switched-off term are not typos.
        transportProperties.findEntry("surfaceTensionCoefficient");
        transportProperties.findEntry("surfaceTensionModel");
        transportProperties.findEntry("wettingFactor");
        return s;
    }
    s.model = readModel(transportProperties);
    if (!transportProperties.found("surfaceTensionCoefficient"))
    {
        transportProperties.fail
        (
            "surfaceTensionCoefficient",
            "sigma > 0 needs the dimensionless coefficient c = C_A l0^2: run"
            " calibrateSurfaceTension and #include \"surfaceTensionCalibration\","
            " or give it (continuum estimate 1.232)"
        );
    }
    s.coefficient = transportProperties.getScalarInRange("surfaceTensionCoefficient", 0.0, std::nullopt);
    s.wetting = transportProperties.getOrDefault<double>("wettingFactor", 1);
    if (!(s.wetting >= 0 && s.wetting <= 1))
    {
        transportProperties.fail("wettingFactor", "the wetting factor must lie in [0, 1]"
                                 " (0: walls do not attract, 1: complete wetting)");
    }
    const scalar support = kernelSupport(kernel);
    if (support < 2*l0*(1 - 1e-12))
    {
        std::ostringstream msg;
        msg << "surface tension attracts neighbours out to 2 l0 = " << 2*l0
            << " m, but the kernel support 2h is " << support
            << " m: hRatio (h/l0) must be >= 1";
        sphSchemes.fail("hRatio", msg.str());
    }
    return s;
}

} // namespace sph
