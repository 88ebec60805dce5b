#include "sph/boundaries/ParticleAccounting.hpp"

#include "core/dictionary/Dictionary.hpp"
#include "core/error/error.hpp"
#include "core/io/FieldIO.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace sph
{

ParticleAccounting::ParticleAccounting
(
    const fs::path& caseDir,
    const std::string& startTime,
    const ParticleCloud& cloud,
    scalar mass
)
:
    initial_(long(cloud.size()))
{
    if (!readState(caseDir/startTime, cloud))
    {
        std::istringstream is(startTime);
        is >> t0_;
    }
    // The solver's mass, not the one written: a changed set-up changes it.
    mass_ = mass;
}


ParticleAccounting ParticleAccounting::read(const fs::path& timeDir, const ParticleCloud& cloud)
{
    ParticleAccounting ledger;
    const fs::path state = timeDir/"uniform"/"particleAccounting";
    if (!ledger.readState(timeDir, cloud))
    {
        throw Error("no particle ledger " + state.string() + " (sphFoam writes it with every"
                    " time folder of a case with inflow or sinks)");
    }
    if (!(ledger.mass_ > 0))
    {
        throw Error(state.string() + ": no particle mass (a ledger of an older sphFoam);"
                    " rerun the solve to rebuild the table");
    }
    return ledger;
}


bool ParticleAccounting::readState(const fs::path& timeDir, const ParticleCloud& cloud)
{
    const fs::path state = timeDir/"uniform"/"particleAccounting";
    std::error_code ec;
    if (!fs::is_regular_file(state, ec)) return false;
    const Dictionary dict = Dictionary::fromFile(state);
    initial_ = dict.get<long>("initial");
    created_ = dict.get<long>("created");
    removed_ = dict.get<long>("removed");
    t0_ = dict.get<double>("startTime");
    // Absent in a ledger written before it recorded the mass (the solver
    // has its own; read() requires it).
    mass_ = dict.getOrDefault<double>("mass", 0);
    if (imbalance(cloud) != 0)
    {
        dict.fail("initial", "the ledger does not match the " + std::to_string(cloud.size())
                           + " particles of the folder it was written with");
    }
    return true;
}


void ParticleAccounting::writeState(const fs::path& timeDir, const std::string& timeName) const
{
    const fs::path dir = timeDir/"uniform";
    fs::create_directories(dir);
    const fs::path file = dir/"particleAccounting";
    std::ofstream os(file, std::ios::trunc);
    os << fileBanner()
       << foamHeader("dictionary", timeName + "/uniform", "particleAccounting")
       << "// The particle ledger since the case's start (see sphFoam's log).\n"
       << "startTime       " << std::setprecision(17) << t0_ << ";\n"
       << "initial         " << initial_ << ";\n"
       << "created         " << created_ << ";\n"
       << "removed         " << removed_ << ";\n"
       << "mass            " << mass_ << ";           // [kg] per particle\n";
    os.close();
    if (!os)
    {
        throw Error("cannot write '" + file.string() + "'");
    }
}


std::string ParticleAccounting::line(const ParticleCloud& cloud) const
{
    std::ostringstream os;
    os << "Particle accounting: created " << created_ << ", removed " << removed_
       << ", present " << cloud.size() << " (initial " << initial_ << "; imbalance "
       << imbalance(cloud) << "), mass " << std::setprecision(6)
       << mass_*double(cloud.size()) << " kg = " << mass_*double(initial_) << " + "
       << mass_*double(created_) << " - " << mass_*double(removed_) << "\n";
    return os.str();
}

} // namespace sph
