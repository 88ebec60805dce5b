/*---------------------------------------------------------------------------*\
Description
    The l = 2 oscillation of a free droplet in zero gravity, run with the
    solver library from particleSetup's ellipsoid region, measured
    (DropletShape.hpp) and compared with Rayleigh's period and Lamb's
    decay rate; and the secant search for the surface-tension coefficient
    c (SurfaceTension_Kanaya.hpp) that makes the period Rayleigh's. A try
    is one run, or with realisations > 1 the mean of runs from randomly
    displaced set-ups.

    See docs/method.md, "8. Surface tension: the pairwise attraction",
    "The calibration droplet" (the start, the measurement, the
    realisations and the search), and docs/surfaceTension.md for what it
    measures.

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
