/*---------------------------------------------------------------------------*\
Description
    Settling of a set-up cloud under full gravity before the run: the
    solver's own steps (SphSolver, with the case's dictionaries and the
    run's time step) with the fluid velocities multiplied by `damping`
    after every step, until the largest fluid speed of a step falls below
    tolerance*sqrt(|g| H) (H: the fluid's extent along g plus l0). The
    velocities are then set to zero. The run must use the time step given
    here.

    See docs/method.md, "19. Packing and settling", "Settling" (why, and
    what it does not achieve), and docs/userGuide.md, "particleSetup".

Usage
    system/particleSetupDict (optional; reads system/sphSchemes,
    system/sphSolution, constant/g and constant/transportProperties):
    \verbatim
    settling
    {
        deltaT      2.5e-4;     // the run's time step [s]
        steps       4000;       // at most
        damping     0.9;        // fluid velocity factor per step, in [0, 1)
        tolerance   1e-4;       // largest speed of a step / sqrt(|g| H)
        logInterval 200;        // steps between logged speeds
    }
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/fields/ParticleCloud.hpp"
#include "core/primitives/types.hpp"

#include <iosfwd>
#include <utility>
#include <vector>

namespace sph
{

class Dictionary;

struct SettlingControls
{
    scalar deltaT = 0;
    int steps = 4000;
    scalar damping = 0.9;
    scalar tolerance = 1e-4;
    int logInterval = 200;

    //- Read and check the entries; errors at the entry.
    static SettlingControls read(const Dictionary& settlingDict);
};

struct SettlingResult
{
    int steps = 0;
    bool converged = false;
    scalar velocityScale = 0;       // sqrt(|g| H) [m/s]
    //- (step, largest fluid speed / sqrt(|g| H)) every logInterval steps, the first and the last.
    std::vector<std::pair<int, scalar>> history;
    scalar speedRatio = 0;          // of the last step
    scalar maxDensityError = 0;     // of the last step (the solver's measure)

    void print(std::ostream& os) const;
};

//- Settle the cloud (see above); the cloud comes back sorted by cell, at rest.
SettlingResult settle(ParticleCloud& cloud, const SettlingControls& controls,
                      const Dictionary& sphSchemes, const Dictionary& sphSolution,
                      const Dictionary& transportProperties, const Dictionary& g,
                      const Dictionary& sphProperties);

} // namespace sph
