/*---------------------------------------------------------------------------*\
Application
    particleSetup

Description
    Fills the regions of system/particleSetupDict with particles and writes
    the initial time folder (controlDict's startTime, default 0) with the
    cloud's fields, a one-cell constant/polyMesh around the domain and an
    empty <case>.foam, so that ParaView opens the case at once.

    The mesh box is the `domain` of constant/sphProperties if there is one,
    otherwise the particles' bounding box padded by 2 l0 on every side.

Usage
    particleSetup [-case DIR]

    constant/sphProperties:
    \verbatim
    particleSpacing 1e-4;                                  // l0 [m]
    domain { min (-0.04 -0.04 -0.01); max (0.04 0.04 0.01); }   // optional
    \endverbatim
    constant/transportProperties: `rho0 [1 -3 0 0 0 0 0] 998.2;`
    system/particleSetupDict: see libsrc/setup/ParticleSetup.hpp
    system/sphSchemes: the kernel, for regions with `packing`
                       (libsrc/setup/packing/ParticlePacking.hpp)
    system/particleSetupDict `settling { ... }` (optional): damped solver
        steps under full gravity before writing (libsrc/setup/packing/Settling.hpp);
        reads system/sphSolution and constant/g too
\*---------------------------------------------------------------------------*/

#include "core/primitives/vectorText.hpp"
#include "core/app/Application.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/io/BoxMesh.hpp"
#include "core/io/FieldIO.hpp"
#include "core/io/TimeFolder.hpp"
#include "core/io/WriteOptions.hpp"
#include "core/time/TimeName.hpp"
#include "setup/ParticleSetup.hpp"
#include "setup/packing/Settling.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

namespace fs = std::filesystem;

namespace
{

//- The box for constant/polyMesh.
std::pair<sph::Vector3, sph::Vector3> meshBox
(
    const sph::Dictionary& sphProperties,
    const sph::ParticleCloud& cloud,
    sph::scalar l0
)
{
    if (const sph::Dictionary* domain = sphProperties.findDict("domain"))
    {
        const sph::Vector3 lo = domain->get<sph::Vector3>("min");
        const sph::Vector3 hi = domain->get<sph::Vector3>("max");
        if (!(lo.array() < hi.array()).all())
        {
            domain->fail("max", "max must be greater than min in every component");
        }
        return {lo, hi};
    }

    sph::Vector3 lo = cloud.positions.front();
    sph::Vector3 hi = lo;
    for (const sph::Vector3& x : cloud.positions)
    {
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
    }
    const sph::Vector3 pad = sph::Vector3::Constant(2*l0);
    return {lo - pad, hi + pad};
}

void run(sph::Application& app)
{
    const fs::path& caseDir = app.casePath();

    const auto controlDict = sph::Dictionary::fromFile(caseDir/"system"/"controlDict");
    const auto sphProperties = sph::Dictionary::fromFile(caseDir/"constant"/"sphProperties");
    const auto transportProperties =
        sph::Dictionary::fromFile(caseDir/"constant"/"transportProperties");
    const auto setupDict = sph::Dictionary::fromFile(caseDir/"system"/"particleSetupDict");
    // The solver's kernel, for regions that are packed.
    const fs::path schemesFile = caseDir/"system"/"sphSchemes";
    const std::optional<sph::Dictionary> sphSchemes =
        fs::exists(schemesFile) ? std::optional(sph::Dictionary::fromFile(schemesFile))
                                : std::nullopt;

    const sph::ParticleSetup setup(setupDict, sphProperties, transportProperties,
                                   sphSchemes ? &*sphSchemes : nullptr);
    sph::ParticleSetup::Result result = setup.build();
    sph::ParticleCloud& cloud = result.cloud;
    result.report.print(std::cout);
    if (cloud.empty())
    {
        throw sph::Error(setupDict.name() + ": no particles: every region ended up empty");
    }

    if (const sph::Dictionary* settlingDict = setupDict.findDict("settling"))
    {
        const sph::SettlingControls controls = sph::SettlingControls::read(*settlingDict);
        if (!sphSchemes)
        {
            setupDict.fail("settling", "settling runs the solver: system/sphSchemes is missing");
        }
        const auto sphSolution = sph::Dictionary::fromFile(caseDir/"system"/"sphSolution");
        const auto g = sph::Dictionary::fromFile(caseDir/"constant"/"g");
        sph::settle(cloud, controls, *sphSchemes, sphSolution, transportProperties, g,
                    sphProperties).print(std::cout);
    }

    const sph::WriteOptions opts = sph::WriteOptions::fromControlDict(controlDict);
    const std::string time =
        sph::timeName(controlDict.getOrDefault<double>("startTime", 0), opts.timePrecision);
    {
        sph::TimeFolderWriter writer(caseDir, time);
        sph::writeCloudFields(cloud, writer.path()/"lagrangian"/cloud.name(),
                              time + "/lagrangian/" + cloud.name(), opts);
        writer.commit();
    }
    std::cout << "Wrote " << cloud.size() << " particles to "
              << sph::cloudPath(caseDir, time, cloud.name()).lexically_relative(caseDir).string()
              << "\n";

    const auto [lo, hi] = meshBox(sphProperties, cloud, setup.spacing());
    sph::writeBoxMesh(caseDir, lo, hi);
    std::cout << "Wrote constant/polyMesh: box " << sph::vectorText(lo) << " "
              << sph::vectorText(hi) << "\n";

    const fs::path foamFile = caseDir/(app.caseName() + ".foam");
    if (!fs::exists(foamFile))
    {
        std::ofstream touch(foamFile);
        if (!touch) throw sph::Error("cannot create " + foamFile.string());
        std::cout << "Created " << foamFile.filename().string() << "\n";
    }

    // controlDict, sphProperties and transportProperties are shared with
    // the solver, which reads the rest of them: only the parts that belong
    // to this application are checked for unused entries.
    sph::reportUnused(setupDict);
    if (const sph::Dictionary* domain = sphProperties.findDict("domain"))
    {
        sph::reportUnused(*domain);
    }
}

} // namespace

int main(int argc, char* argv[])
{
    sph::Application app
    (
        "particleSetup",
        "Fill the regions of system/particleSetupDict with particles and"
        " write the initial time folder"
    );
    return app.run(argc, argv, run);
}
