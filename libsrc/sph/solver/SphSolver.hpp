/*---------------------------------------------------------------------------*\
Description
    One time step of incompressible SPH by iterative velocity correction,
    on a ParticleCloud, projection-style: explicit forces at x^n, v^n
    (ExplicitForces), fluid v' = v^n + a dt; predictor r* = x^n + v' dt for
    the fluid, inflow and solid particles on their boundary models' paths
    (Inflow, SolidMotion); nCorrectors velocity corrections at r*
    (DensityCorrector); v^{n+1} = v' + sum v_cr (paper eq. 4). The
    corrections come last, so the state that is written and that the next
    step starts from is the corrected, nearly incompressible one.

    Steps that change length: a step shorter than the longest of the last
    three (dt0) scales its corrections by (dt/dt0)^2, so that landing on a
    write time does not release the compression that holds a column up
    under gravity; setPreviousDeltaT gives dt0 on a restart. setTime(t)
    sets the optional gravity ramp; relaxInitialState() corrects a set-up
    state off the rest density before the first step; changeParticles(t),
    after each step, lets the boundary models convert, create and remove
    particles (Inflow, Sink). prepareWrite() rebuilds the neighbour lists before a write, so
    that a restart repeats the uninterrupted run bit for bit at the same
    thread count. statistics() holds the density error the last correction
    acted on; wantedDeltaT() is the smallest of the time-step limits.

    See docs/method.md, "4. The step's order", and for the parts of the
    step "3. The velocity correction", "7. Gravity and the start of a
    run", "11. Walls", "13. Inflow and sinks", "14. Neighbour lists" and
    "15. Time-step limits".

Usage
    system/sphSchemes:
    \verbatim
    kernel          wendlandC2;     // wendlandC2 | cubicSpline
    hRatio          1.3;            // h/l0; support radius 2h
    neighbourSearch { skin 0.1; }   // fraction of the support radius
    \endverbatim
    system/sphSolution: nCorrectors, relaxation, densityTolerance,
    freeSurface (DensityCorrector.hpp), guard (InstabilityGuard.hpp),
    `capillaryTimeStepFactor 0.1;` (TimeStepLimits.hpp).
    constant/transportProperties: `rho0 998.2; nu 1e-6;` (or `mu 1e-3;`),
    `sigma 0.0728;` with its coefficient (SurfaceTension_Kanaya.hpp).
    constant/g: `value (0 0 -9.81);`, optional `rampTime 0.1;` [s].
    constant/sphProperties: `particleSpacing 1e-3;`, `periodic { ... }`
    (PeriodicTransform.hpp), `solidMotion { ... }` (SolidMotion.hpp),
    `inflow { ... }` (Inflow.hpp), `sinks { ... }` (Sink.hpp): the
    boundary models (BoundaryModel.hpp), which the solver holds as a list.

    \verbatim
    sph::SphSolver solver(cloud, sphSchemes, sphSolution, transport, g, sphProperties);
    runTime.setDeltaT(solver.wantedDeltaT(runTime.maxCo()));
    solver.step(runTime.deltaT());
    runTime.advance();
    solver.changeParticles(runTime.value());
    if (runTime.writeTime()) { solver.prepareWrite(); write(cloud); }
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/dictionary/Dictionary.hpp"
#include "core/fields/ParticleCloud.hpp"
#include "core/time/Profiler.hpp"
#include "sph/boundaries/BoundaryModel.hpp"
#include "sph/boundaries/PeriodicHalo.hpp"
#include "sph/case/CaseConstants.hpp"
#include "sph/forces/ExplicitForces.hpp"
#include "sph/forces/SurfaceTensionSettings.hpp"
#include "sph/kernels/Kernel.hpp"
#include "sph/neighbours/NeighbourList.hpp"
#include "sph/pressure/DensityCorrector.hpp"
#include "sph/solver/TimeStepLimits.hpp"
#include "sph/solver/listScans.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace sph
{

class SphSolver
{
public:
    struct Statistics
    {
        //- Density error the last correction of the step acted on.
        scalar maxDensityError = 0;
        scalar meanDensityError = 0;
        //- Density error after the last correction, when measured (see
        //  measureFinalDensity), else NaN.
        scalar finalMaxDensityError = std::numeric_limits<scalar>::quiet_NaN();
        scalar finalMeanDensityError = std::numeric_limits<scalar>::quiet_NaN();
        //- Corrections done in the last step (< nCorrectors after an early stop).
        int corrections = 0;
    };

    using ParticleChanges = sph::ParticleChanges;

    //- The cloud is the state; it must outlive the solver. profiler, if
    //  given, is charged with the phases of each step.
    SphSolver(ParticleCloud& cloud,
              const Dictionary& sphSchemes,
              const Dictionary& sphSolution,
              const Dictionary& transportProperties,
              const Dictionary& g,
              const Dictionary& sphProperties,
              Profiler* profiler = nullptr);

    //- Advance the cloud by dt.
    void step(scalar dt);

    struct Relaxation
    {
        scalar errorBefore = 0;     // max density error of the set-up state
        scalar errorAfter = 0;
        int corrections = 0;
    };

    //- Correct the positions of a set-up state, velocities untouched, by
    //  up to sphSolution's initialCorrectors corrections (docs/method.md, section 7).
    //  For a run that starts from particleSetup's state, not a restart.
    Relaxation relaxInitialState();

    //- After a step that ended at time t: inflow to fluid, sinks, new
    //  inflow rings (see above).
    ParticleChanges changeParticles(scalar t);

    //- The time at the start of the next step: sets the gravity ramp.
    void setTime(scalar t);

    //- The gravity ramp factor s(t) for ramp time T (1 when T = 0).
    static scalar gravityRamp(scalar t, scalar T);
    scalar gravityRampTime() const { return constants_.gravityRampTime; }

    //- The capillary limit's factor (sphSolution capillaryTimeStepFactor).
    scalar capillaryTimeStepFactor() const { return limits_.capillaryFactor(); }

    //- The step the solver's limits allow (docs/method.md, section 15).
    scalar wantedDeltaT(scalar maxCo) const;

    //- Bring the cloud to the state a restart starts from (see above).
    void prepareWrite();

    //- The step taken before the first step() (on a restart: RunTime's
    //  deltaT0); 0, the default, means none.
    void setPreviousDeltaT(scalar dt0) { lastDt_ = {dt0, 0, 0}; }

    const Statistics& statistics() const { return stats_; }

    //- Whether the next steps measure the density error after their last
    //  correction too (Statistics::finalMaxDensityError).
    void measureFinalDensity(bool measure) { measureFinal_ = measure; }

    const Kernel& kernel() const { return kernel_; }
    scalar l0() const { return constants_.l0; }
    scalar rho0() const { return constants_.rho0; }
    scalar nu() const { return constants_.nu; }
    //- Surface tension gamma (0: off).
    scalar sigma() const { return tension_.sigma; }
    const SurfaceTensionSettings& surfaceTension() const { return tension_; }
    //- The capillary limit of the step (infinity without surface tension).
    scalar capillaryDeltaT() const { return limits_.capillary(); }
    const ExplicitForces& forces() const { return forces_; }
    const Vector3& g() const { return forces_.g(); }
    const DensityCorrector& corrector() const { return corrector_; }
    //- The boundary models of sphProperties (BoundaryModel.hpp).
    const BoundaryList& boundaries() const { return boundaries_; }
    //- Whether some boundary creates or removes particles (inflow, sinks).
    bool changesParticles() const { return boundaries_.changesParticles(); }
    //- Periodic copies at the last neighbour-list build.
    std::size_t nGhosts() const { return halo_ ? halo_->nGhosts() : 0; }
    //- Neighbour lists of the fluid and inflow particles.
    const NeighbourList& fluidLists() const { return fluidLists_; }
    std::size_t nRebuilds() const { return fluidLists_.nBuilds(); }
    //- Solid particles whose density is computed (seen by fluid).
    std::size_t nVisibleSolids() const { return visibleSolids_.size(); }

private:
    ParticleCloud& cloud_;
    Profiler* profiler_;

    CaseConstants constants_;
    Kernel kernel_;
    scalar support_;
    SurfaceTensionSettings tension_;
    TimeStepLimits limits_;
    DensityCorrector corrector_;
    ExplicitForces forces_;
    NeighbourList fluidLists_;
    NeighbourList solidLists_;
    BoundaryList boundaries_;
    PeriodicHalo* halo_;        // the periodic copies, if any
    bool built_ = false;
    bool particlesChanged_ = false;
    std::array<scalar, 3> lastDt_ {0, 0, 0};     // the last steps, newest first

    // Particle indices by role, set at each rebuild.
    std::vector<std::uint32_t> fluidTargets_;   // fluid first, then inflow
    std::size_t nFluid_ = 0;
    std::vector<std::uint32_t> solids_;
    std::vector<std::uint32_t> visibleSolids_;
    std::vector<unsigned char> seen_;
    std::vector<unsigned char> coincident_;     // per fluid target
    std::vector<std::size_t> order_;

    // Working arrays: real particles, then the periodic ghosts. Members
    // that only grow, so the time loop does not allocate.
    std::vector<Vector3> x_;
    std::vector<Vector3> u_;
    std::vector<scalar> rho_;
    std::vector<scalar> P_;
    std::vector<scalar> rhoFinal_;      // rho after the last correction, when measured
    std::vector<Vector3> dr_;
    std::vector<Vector3> acc_;
    std::vector<scalar> attraction_;    // attraction weights: partial wetting, surfaceAttraction

    Statistics stats_;
    bool measureFinal_ = false;

    void rebuild();
    //- The fluid lists as listScans.hpp sees them.
    ListedParticles listed() const;
    void copyIn();
    void copyOut();
    void updateGhosts(std::vector<Vector3>& f, bool asPoints);
    template<class T> void updateGhostScalars(T* s) const;
    //- Move particles idx[0..n) of kind k by dt: on their boundary's path,
    //  or with their own velocity.
    void movePrescribed(ParticleKind k, const std::uint32_t* idx, std::size_t n, scalar dt);
    //- The ghosts' sources, or nullptr without periodic sides.
    const std::uint32_t* ghostSources() const;
    void densityAndPressure();
};

} // namespace sph
