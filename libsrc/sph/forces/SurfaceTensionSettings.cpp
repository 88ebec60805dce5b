#include "sph/forces/SurfaceTensionSettings.hpp"

#include "sph/forces/SurfaceTensionModel.hpp"

#include <cmath>
#include <sstream>

namespace sph
{

scalar SurfaceTensionSettings::continuumCoefficient()
{
    return 120/(31*pi);
}


scalar SurfaceTensionSettings::latticeAdhesion()
{
    // The pair potential over c gamma l0^2: the integral of Omega from q to 2.
    const auto potential = [](scalar q)
    {
        return q < 1 ? 1 - 0.5*q*q : (q < 2 ? 0.5*(2 - q)*(2 - q) : 0);
    };
    // A column of the upper half-lattice (z = 1/2, 3/2, ...) against the
    // whole lower one (z = -1/2, -3/2, ...), in units of l0; pairs end at 2.
    scalar sum = 0;
    for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
            for (int i = -2; i <= 2; ++i)
                for (int j = -2; j <= 2; ++j)
                {
                    const scalar dz = a + b + 1;
                    sum += potential(std::sqrt(scalar(i*i + j*j) + dz*dz));
                }
    return sum;
}


scalar SurfaceTensionSettings::youngDupreCosine() const
{
    return SurfaceTensionModel::named(model)->youngDupreCosine(*this);
}


std::string SurfaceTensionSettings::readModel(const Dictionary& transportProperties)
{
    const SurfaceTensionModel::Selection::Key key
    {
        "surfaceTensionModel", "surface tension", "attraction"
    };
    SurfaceTensionModel::Selection::constructor(transportProperties, key);
    return transportProperties.getOrDefault<std::string>(key.keyword, key.deflt);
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
    if (!(s.wetting >= 0 && s.wetting <= SurfaceTensionSettings::maxWetting))
    {
        std::ostringstream msg;
        msg << "the wetting factor must lie in [0, " << SurfaceTensionSettings::maxWetting
            << "] (0: walls do not attract, 1: as liquid, the paper's complete wetting;"
               " above 1 walls attract more than liquid)";
        transportProperties.fail("wettingFactor", msg.str());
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
