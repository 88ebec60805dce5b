#include "sph/case/CaseConstants.hpp"

#include "core/dictionary/readEntries.hpp"

namespace sph
{

namespace
{

scalar readNu(const Dictionary& transport, scalar rho0, bool required)
{
    const bool hasNu = transport.found("nu");
    if (!required && !hasNu && !transport.found("mu"))
    {
        return 0;
    }
    if (hasNu == transport.found("mu"))
    {
        transport.fail("nu", "give exactly one of 'nu' (kinematic viscosity) and 'mu' (dynamic viscosity)");
    }
    const std::string key = hasNu ? "nu" : "mu";
    const scalar value = transport.get<double>(key);
    if (!(value >= 0))
    {
        transport.fail(key, "the viscosity must be >= 0");
    }
    return hasNu ? value : value/rho0;
}

} // namespace


CaseConstants CaseConstants::read
(
    const Dictionary& sphProperties,
    const Dictionary& transport,
    const Dictionary* g,
    bool viscosityRequired
)
{
    CaseConstants c;
    c.l0 = sphProperties.get<double>("particleSpacing");
    if (!(c.l0 > 0))
    {
        sphProperties.fail("particleSpacing", "the particle spacing l0 must be > 0");
    }
    c.rho0 = transport.get<double>("rho0");
    if (!(c.rho0 > 0))
    {
        transport.fail("rho0", "the density rho0 must be > 0");
    }
    c.nu = readNu(transport, c.rho0, viscosityRequired);
    c.sigma = transport.getOrDefault<double>("sigma", 0);
    if (!(c.sigma >= 0))
    {
        transport.fail("sigma", "the surface tension gamma must be >= 0 (0 switches it off)");
    }
    c.sector = readRotationalPair(sphProperties);
    const Dictionary* motion = sphProperties.findDict("solidMotion");
    if (motion && motion->getOrDefault<std::string>("type", "") == "rigidRotation")
    {
        c.disk = Rotation{motion->getOrDefault<Vector3>("rotationCentre", Vector3::Zero()),
                          readDirection(*motion, "rotationAxis"), readAngularSpeed(*motion)};
    }
    if (g)
    {
        c.g = g->get<Vector3>("value");
        c.gravityRampTime = g->getOrDefault<double>("rampTime", 0);
        if (!(c.gravityRampTime >= 0))
        {
            g->fail("rampTime", "the gravity ramp time must be >= 0 (0 switches it off)");
        }
        // OpenFOAM's constant/g carries its dimensions; the value is SI anyway.
        g->findEntry("dimensions");
    }
    return c;
}


CaseConstants readCaseConstants(const std::filesystem::path& caseDir)
{
    const auto sphProperties = Dictionary::fromFile(caseDir/"constant"/"sphProperties");
    const auto transport = Dictionary::fromFile(caseDir/"constant"/"transportProperties");
    const auto gFile = caseDir/"constant"/"g";
    if (!std::filesystem::exists(gFile))
    {
        return CaseConstants::read(sphProperties, transport, nullptr, false);
    }
    const auto g = Dictionary::fromFile(gFile);
    return CaseConstants::read(sphProperties, transport, &g, false);
}


scalar readSurfaceTension(const std::filesystem::path& caseDir, const std::string& what)
{
    const auto transport = Dictionary::fromFile(caseDir/"constant"/"transportProperties");
    const scalar sigma = transport.getOrDefault<double>("sigma", 0);
    if (!(sigma > 0))
    {
        transport.fail("sigma", what + " needs the surface tension sigma > 0");
    }
    return sigma;
}

} // namespace sph
