#include "calibration/DropletOscillation.hpp"

#include "core/error/error.hpp"
#include "setup/ParticleSetup.hpp"
#include "sph/solver/SphSolver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace sph
{

namespace
{

std::string num(scalar v)
{
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
}

} // namespace


scalar DropletRun::periodError() const
{
    return oscillation.valid() ? oscillation.period/rayleighPeriod - 1
                               : std::numeric_limits<scalar>::infinity();
}


DropletRun runDroplet(const DropletSettings& d, scalar c, unsigned realisation)
{
    const auto started = std::chrono::steady_clock::now();
    DropletRun run;
    run.coefficient = c;

    Dictionary transport = d.transportProperties;
    transport.add("surfaceTensionCoefficient", num(c));
    const Dictionary sphProperties = Dictionary::fromString
    (
        "particleSpacing " + num(d.l0) + "; solidMotion { type fixed; }", "sphProperties"
    );
    const Dictionary g = Dictionary::fromString("value (0 0 0);", "g");

    const scalar R0 = d.radius*d.l0;
    const bool stretched = d.start == DropletSettings::Start::shape;
    const scalar a = stretched ? R0*(1 + d.elongation) : R0;
    const scalar b = stretched ? R0/std::sqrt(1 + d.elongation) : R0;
    std::string velocity;
    if (!stretched)
    {
        // The strain rate from Rayleigh's omega at the nominal radius, so
        // that the set-up does not depend on the particle count.
        const scalar sigma = transport.getOrDefault<double>("sigma", 0);
        if (!(sigma > 0)) throw Error("the droplet needs sigma > 0 in transportProperties");
        const scalar omega = 2*pi/sph::rayleighPeriod(sigma, transport.get<double>("rho0"), R0);
        velocity = " velocity { type axisymmetricStrain; axis (1 0 0); strainRate "
                 + num(d.elongation*omega) + "; }";
    }
    const std::string jitter = realisation == 0 ? std::string() :
        " perturbation " + num(d.jitter) + "; perturbationSeed " + std::to_string(realisation) + ";";
    const Dictionary setupDict = Dictionary::fromString
    (
        "lattice cubic; latticeOrigin (0 0 0); regions { drop { type ellipsoid;"
        " kind fluid; centre (0 0 0); radii (" + num(a) + " " + num(b) + " " + num(b) + ");"
      + velocity + jitter + " } }",
        "particleSetupDict"
    );
    ParticleCloud cloud = ParticleSetup(setupDict, sphProperties, transport).build().cloud;

    SphSolver solver(cloud, d.sphSchemes, d.sphSolution, transport, g, sphProperties);
    run.particles = cloud.size();
    run.rho0 = solver.rho0();
    run.nu = solver.nu();
    run.sigma = solver.sigma();
    if (!(run.sigma > 0))
    {
        throw Error("the droplet needs sigma > 0 in transportProperties");
    }
    run.R = std::cbrt(3*scalar(run.particles)/(4*pi))*d.l0;
    run.rayleighPeriod = sph::rayleighPeriod(run.sigma, run.rho0, run.R);
    run.lambRate = lambDampingRate(run.nu, run.R);
    {
        std::ostringstream os;
        os << kernelTypeName(solver.kernel()) << " h = " << kernelH(solver.kernel())/d.l0
           << " l0, " << solver.corrector().nCorrectors() << " corrections, freeSurface "
           << solver.corrector().freeSurface().name()
           << ", capillaryTimeStepFactor " << solver.capillaryTimeStepFactor();
        run.solverSettings = os.str();
    }

    const scalar endTime = d.periods*run.rayleighPeriod;
    const scalar sampleInterval = run.rayleighPeriod/d.samplesPerPeriod;
    scalar t = 0;
    scalar nextSample = 0;
    while (true)
    {
        if (t >= nextSample*(1 - 1e-12))
        {
            const DropletShape shape = dropletShape(cloud, d.l0);
            if (run.t.empty()) run.meanSquareRadius = shape.moments.trace();
            run.t.push_back(t);
            run.deformation.push_back(shape.deformation());
            run.extent.push_back(shape.extent);
            nextSample += sampleInterval;
        }
        if (t >= endTime) break;
        // Land on the samples, so that they are evenly spaced.
        const scalar dt = std::min(solver.wantedDeltaT(d.maxCo), nextSample - t);
        solver.step(dt);
        t += dt;
        ++run.steps;
        if (!(solver.statistics().maxDensityError < 0.2))
        {
            std::ostringstream msg;
            msg << "droplet run with c = " << c << " went unstable at t = " << t
                << " (density error " << solver.statistics().maxDensityError << ")";
            throw Error(msg.str());
        }
    }
    const scalar reference = 0.6*run.R*run.R*d.elongation;
    run.oscillation = analyseOscillation(run.t, run.deformation, minimumSwingFraction*reference);
    run.runTime = std::chrono::duration<scalar>(std::chrono::steady_clock::now() - started).count();
    return run;
}


scalar DropletEnsemble::meanPeriod() const
{
    scalar sum = 0;
    for (const DropletRun& r : runs)
    {
        if (!r.oscillation.valid()) return std::numeric_limits<scalar>::infinity();
        sum += r.oscillation.period;
    }
    return sum/scalar(runs.size());
}


scalar DropletEnsemble::periodStdError() const
{
    const std::size_t n = runs.size();
    if (n < 2) return 0;
    const scalar mean = meanPeriod();
    if (!std::isfinite(mean)) return mean;
    scalar sum2 = 0;
    for (const DropletRun& r : runs) sum2 += (r.oscillation.period - mean)*(r.oscillation.period - mean);
    return std::sqrt(sum2/scalar(n - 1)/scalar(n));
}


scalar DropletEnsemble::periodError() const
{
    return meanPeriod()/first().rayleighPeriod - 1;
}


scalar DropletEnsemble::meanDampingRate() const
{
    scalar sum = 0;
    for (const DropletRun& r : runs) sum += r.oscillation.dampingRate;
    return sum/scalar(runs.size());
}


scalar DropletEnsemble::runTime() const
{
    scalar sum = 0;
    for (const DropletRun& r : runs) sum += r.runTime;
    return sum;
}


DropletEnsemble runDroplets(const DropletSettings& d, scalar c)
{
    if (d.realisations < 1) throw Error("the droplet needs at least one realisation");
    if ((d.realisations > 1 || d.displaced) && !(d.jitter > 0 && d.jitter <= 0.5))
    {
        throw Error("displaced set-ups need a jitter in (0, 0.5] spacings, not " + num(d.jitter));
    }
    DropletEnsemble e;
    e.coefficient = c;
    if (d.realisations == 1)
    {
        e.runs.push_back(runDroplet(d, c, d.displaced ? 1 : 0));
        return e;
    }
    for (int k = 1; k <= d.realisations; ++k)
    {
        e.runs.push_back(runDroplet(d, c, unsigned(k)));
    }
    return e;
}


Calibration calibrateCoefficient
(
    const DropletSettings& d,
    scalar c0,
    scalar tolerance,
    int maxIterations,
    const std::function<void(const DropletEnsemble&)>& onTry
)
{
    Calibration cal;
    scalar c = c0;
    for (int k = 0; k < maxIterations; ++k)
    {
        cal.tries.push_back(runDroplets(d, c));
        const DropletEnsemble& run = cal.tries.back();
        if (onTry) onTry(run);
        const scalar e = run.periodError();
        cal.coefficient = c;
        if (!std::isfinite(e))
        {
            throw Error("no oscillation found at c = " + num(c)
                        + ": the droplet's deformation never swung back by a tenth of its"
                        " initial value (it keeps its shape, or the run is too short)");
        }
        if (std::abs(e) <= tolerance)
        {
            cal.converged = true;
            break;
        }
        scalar logC = std::log(c) + 2*std::log1p(e);
        if (cal.tries.size() >= 2)
        {
            const DropletEnsemble& prev = cal.tries[cal.tries.size() - 2];
            const scalar x0 = std::log(prev.coefficient), x1 = std::log(c);
            const scalar f0 = std::log1p(prev.periodError()), f1 = std::log1p(e);
            if (f1 != f0 && x1 != x0)
            {
                logC = x1 - f1*(x1 - x0)/(f1 - f0);
            }
        }
        // A step of at most a factor 4 keeps a noisy secant in range.
        logC = std::clamp(logC, std::log(c) - std::log(4.0), std::log(c) + std::log(4.0));
        c = std::exp(logC);
    }
    return cal;
}

} // namespace sph
