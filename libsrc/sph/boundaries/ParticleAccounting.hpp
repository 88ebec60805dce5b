/*---------------------------------------------------------------------------*\
Description
    The particle ledger of a run with inflow and sinks: particles at the
    start of the case (initial), created by the inflow, removed by the
    sinks, present now; every particle has the same mass m, so the mass
    balance is the same ledger times m:
        initial + created - removed - present = 0   (exactly, in particles)
        m (initial + created - removed) = m present
    The balance is a count, so it must close exactly; a non-zero imbalance
    means particles were lost or duplicated (a bug), and is reported.

    The ledger counts from the start of the case, not of the run: it is
    written with every time folder as <time>/uniform/particleAccounting
    and read back from the start folder on a restart. A start folder
    without it (the set-up time) starts the ledger with initial = present.

    The table of the ledger at chosen times is the particleAccounting
    function object's (libsrc/functionObjects/ParticleAccounting.cpp),
    which sphFoam runs at every write time of a case that changes
    particles.

    See docs/method.md, "13. Inflow and sinks".

Usage
    \verbatim
    sph::ParticleAccounting ledger(caseDir, startTimeName, cloud, mass);
    ledger.add(solver.changeParticles(runTime.value()));
    if (runTime.writeTime())
    {
        ledger.writeState(timeFolder, timeName);    // next to uniform/time
        std::cout << ledger.line(cloud);
    }
    // a written time's ledger, for post-processing:
    const auto written = sph::ParticleAccounting::read(timeFolder, cloud);
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/fields/ParticleCloud.hpp"

#include <cstddef>
#include <filesystem>
#include <string>

namespace sph
{

class ParticleAccounting
{
public:
    //- startTime: the folder the run starts from (its uniform/particleAccounting
    //  is read if present, else the ledger starts there with initial = present).
    ParticleAccounting(const std::filesystem::path& caseDir, const std::string& startTime,
                       const ParticleCloud& cloud, scalar mass);

    //- The ledger written with timeDir (of cloud); throws sph::Error if the
    //  folder has none.
    static ParticleAccounting read(const std::filesystem::path& timeDir,
                                   const ParticleCloud& cloud);

    void add(std::size_t created, std::size_t removed)
    {
        created_ += long(created);
        removed_ += long(removed);
    }

    long initial() const { return initial_; }
    long created() const { return created_; }
    long removed() const { return removed_; }
    //- initial + created - removed - present.
    long imbalance(const ParticleCloud& cloud) const
    {
        return initial_ + created_ - removed_ - long(cloud.size());
    }

    scalar mass() const { return mass_; }
    //- The time the ledger counts from (the case's start).
    scalar startTime() const { return t0_; }

    //- Write <timeDir>/uniform/particleAccounting.
    void writeState(const std::filesystem::path& timeDir, const std::string& timeName) const;

    //- The log line.
    std::string line(const ParticleCloud& cloud) const;

private:
    ParticleAccounting() = default;

    //- Read <timeDir>/uniform/particleAccounting into this ledger, if there.
    bool readState(const std::filesystem::path& timeDir, const ParticleCloud& cloud);

    scalar mass_ = 0;
    scalar t0_ = 0;         // time of the case's start (the ledger's origin)
    long initial_ = 0;
    long created_ = 0;
    long removed_ = 0;
};

} // namespace sph
