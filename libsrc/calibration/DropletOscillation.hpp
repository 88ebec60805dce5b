/*---------------------------------------------------------------------------*\
Description
    The l = 2 oscillation of a free droplet in zero gravity, run with the
    solver library, measured and compared with theory; and the secant
    search for the surface-tension coefficient c (SurfaceTension_Kanaya)
    that makes the period Rayleigh's.

    The droplet: the fluid particles of particleSetup's `ellipsoid` region
    on the cubic lattice, centred on a lattice corner, radii
    (R (1 + eps), R/sqrt(1 + eps), R/sqrt(1 + eps)), the volume of the ball
    of radius R, at rest: an axisymmetric l = 2 deformation of relative
    amplitude eps (to first order the ellipsoid is r = R (1 + eps
    P2(cos theta)); D = I_xx - (I_yy + I_zz)/2 = (3/5) R^2 eps, see
    DropletShape.hpp). R is the radius of the
    ball of the same volume as the particles, (3 N l0^3/(4 pi))^(1/3),
    not the nominal radius: the lattice clips the ball.

    Start (DropletSettings::start). `shape`: the stretched ellipsoid at
    rest, as above. `velocity`, the default: the ball (radius R0) at rest
    shape with the l = 2 potential flow of particleSetup's
    axisymmetricStrain velocity about x (InitialVelocity.hpp), strain rate
    eps omega_Rayleigh, so that the linear oscillation reaches the same
    amplitude eps; the particle arrangement then starts unstrained in the
    equilibrium shape, so that D swings about the ball's own D rather than
    about a set-up shape that the particle lattice remembers (stretched,
    the lattice's stair-step surface first relaxes and damps the first
    swing to a quarter, and the period scatters more).
    The minimum swing for an extremum is a tenth of the reference
    amplitude (3/5) R^2 eps in both cases.

    The run lasts `periods` Rayleigh periods; D is sampled
    samplesPerPeriod times per period, and analyseOscillation gives the
    period and the amplitude decay rate (the damped cosine fitted from the
    first extremum on, DropletShape.hpp), compared with
    Rayleigh's 2 pi/omega, omega^2 = 8 gamma/(rho0 R^3), and Lamb's
    5 nu/R^2.

    Realisations. A single run's period carries the particles' chaotic
    motion: runs that differ only in round-off scatter by about 5 %
    (docs/surfaceTension.md). With realisations N > 1 every try is N runs
    whose set-up particles are displaced at random by up to jitter l0 per
    coordinate (particleSetup's region perturbation, seeds 1..N, before
    the solver's initial corrections), and the try's period is their mean,
    given with its standard error; the scatter then shrinks like
    1/sqrt(N). N = 1 runs the exact lattice, or with `displaced` the
    set-up of seed 1. At 10 l0 displaced starts agree to about 0.5 %
    between seeds and to 2 % between two roundings of the pair force,
    where the exact lattice lost its period altogether.

    Calibration: the period error e(c) = T(c)/T_Rayleigh - 1 is driven to
    zero by the secant method on log(1 + e) against log c. T ~ c^(-1/2)
    when surface tension is the only restoring force, so the second try is
    c0 (1 + e0)^2 (exact if that held), then secant steps, until
    |e| <= tolerance or maxIterations tries.

Usage
    \verbatim
    sph::DropletSettings d;             // R, eps, periods, ... and the dictionaries
    d.sphSchemes = ...; d.sphSolution = ...; d.transportProperties = ...;
    const sph::DropletRun run = sph::runDroplet(d, c);
    run.periodError(); run.oscillation.dampingRate; run.lambRate;
    const sph::Calibration cal = sph::calibrateCoefficient(d, c0, 0.005, 8, onTry);
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/dictionary/Dictionary.hpp"
#include "core/primitives/types.hpp"
#include "post/droplet/DropletShape.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace sph
{

struct DropletSettings
{
    //- Nominal radius in particle spacings.
    scalar radius = 10.5;
    scalar l0 = 1e-4;
    scalar elongation = 0.1;        // eps
    enum class Start { shape, velocity };
    Start start = Start::velocity;
    scalar periods = 3;
    int samplesPerPeriod = 40;
    scalar maxCo = 0.2;
    int realisations = 1;
    bool displaced = false;         // a single realisation displaced too (seed 1)
    scalar jitter = 0.05;           // in l0, for realisations > 1 or displaced
    //- system/sphSchemes, system/sphSolution and
    //  constant/transportProperties of the case (rho0, nu or mu, sigma;
    //  surfaceTensionCoefficient is set by the run).
    Dictionary sphSchemes;
    Dictionary sphSolution;
    Dictionary transportProperties;
};

struct DropletRun
{
    scalar coefficient = 0;
    std::size_t particles = 0;
    scalar R = 0;                   // volume-equivalent radius [m]
    scalar meanSquareRadius = 0;    // <|x - centroid|^2> of the set-up particles [m^2]
    scalar rho0 = 0;
    scalar nu = 0;
    scalar sigma = 0;
    scalar rayleighPeriod = 0;
    scalar lambRate = 0;
    //- The solver settings the period depends on (kernel, h, corrections,
    //  free surface, capillary step factor), as text: a coefficient
    //  calibrated with them belongs to them.
    std::string solverSettings;
    Oscillation oscillation;
    long steps = 0;
    scalar runTime = 0;             // wall seconds
    std::vector<scalar> t;
    std::vector<scalar> deformation;
    std::vector<Vector3> extent;

    //- T/T_Rayleigh - 1 (infinite when no period was found).
    scalar periodError() const;
};

//- One droplet run with coefficient c: realisation 0 on the exact
//  lattice, k >= 1 displaced by up to d.jitter l0 with seed k.
DropletRun runDroplet(const DropletSettings& d, scalar c, unsigned realisation = 0);

//- The runs of one coefficient (realisations).
struct DropletEnsemble
{
    scalar coefficient = 0;
    std::vector<DropletRun> runs;

    //- Over the runs; infinite when a run found no period.
    scalar meanPeriod() const;
    scalar periodStdError() const;      // 0 for a single run
    //- meanPeriod()/T_Rayleigh - 1 (the runs share the particle count).
    scalar periodError() const;
    scalar meanDampingRate() const;
    scalar runTime() const;             // wall seconds of all runs
    const DropletRun& first() const { return runs.front(); }
};

//- d.realisations runs with coefficient c (when 1, realisation 0, or 1
//  if d.displaced).
DropletEnsemble runDroplets(const DropletSettings& d, scalar c);

struct Calibration
{
    std::vector<DropletEnsemble> tries;
    //- The last try's coefficient and whether its error met the tolerance.
    scalar coefficient = 0;
    bool converged = false;
};

//- The secant search above; onTry(ensemble) is called after every try.
Calibration calibrateCoefficient(const DropletSettings& d, scalar c0, scalar tolerance,
                                 int maxIterations,
                                 const std::function<void(const DropletEnsemble&)>& onTry);

} // namespace sph
