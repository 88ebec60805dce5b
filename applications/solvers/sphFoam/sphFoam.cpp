/*---------------------------------------------------------------------------*\
Application
    sphFoam

Description
    Incompressible SPH by iterative velocity correction (the method of
    Kanaya et al.; see libsrc/sph/solver/SphSolver.hpp for the step). Reads
    the case, starts from controlDict's startFrom folder, runs the time
    loop, writes time folders, and stops with a report and a failed.<time>
    folder when the run goes unstable (exit status 1; the last good time
    folder stays).

    The function objects of controlDict's `functions { }` run after the
    steps they ask for (libsrc/functionObjects/FunctionObjectList.hpp);
    with -postProcess sphFoam solves nothing and runs them on the written
    times instead, as the postProcess application does.

    The log: progress lines every logInterval steps (time, deltaT, particle
    count, density error after the last correction, steps per second,
    elapsed and remaining wall time), and at the end the totals and where
    the wall time went.

Usage
    sphFoam [-case DIR]
    sphFoam -postProcess [-func NAME ...] [-time RANGES | -latestTime] [-check]

    Reads system/controlDict (RunTime.hpp), system/sphSchemes,
    system/sphSolution (DensityCorrector.hpp, InstabilityGuard.hpp),
    constant/transportProperties, constant/g, constant/sphProperties
    (SphSolver.hpp) and <start time>/lagrangian/particles.
\*---------------------------------------------------------------------------*/

#include "core/primitives/vectorText.hpp"
#include "core/app/Application.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/io/FieldIO.hpp"
#include "core/io/TimeFolder.hpp"
#include "core/time/Profiler.hpp"
#include "core/time/RunTime.hpp"
#include "functionObjects/FunctionObjectList.hpp"
#include "functionObjects/postProcess.hpp"
#include "sph/boundaries/ParticleAccounting.hpp"
#include "sph/guard/InstabilityGuard.hpp"
#include "sph/solver/SphSolver.hpp"

#include <omp.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace
{

void writeTime
(
    const fs::path& caseDir,
    const sph::RunTime& runTime,
    const sph::ParticleCloud& cloud,
    const sph::ParticleAccounting* ledger
)
{
    const std::string name = runTime.timeName();
    sph::TimeFolderWriter writer(caseDir, name);
    sph::writeCloudFields(cloud, writer.path()/"lagrangian"/cloud.name(),
                          name + "/lagrangian/" + cloud.name(), runTime.writeOptions());
    runTime.writeState(writer.path());
    if (ledger)
    {
        ledger->writeState(writer.path(), name);
    }
    writer.commit();
}

void printSetup(const sph::SphSolver& solver, const sph::ParticleCloud& cloud)
{
    const sph::DensityCorrector& c = solver.corrector();
    std::cout
        << "Particles: " << cloud.size() << " (fluid " << cloud.count(sph::ParticleKind::fluid)
        << ", solid " << cloud.count(sph::ParticleKind::solid)
        << ", inflow " << cloud.count(sph::ParticleKind::inflow) << ")\n"
        << "Kernel " << sph::kernelTypeName(solver.kernel())
        << ": h = " << sph::kernelH(solver.kernel())
        << ", support = " << sph::kernelSupport(solver.kernel()) << "\n"
        << "l0 = " << solver.l0() << ", rho0 = " << solver.rho0() << ", nu = " << solver.nu()
        << ", g = " << sph::vectorText(solver.g());
    if (solver.gravityRampTime() > 0)
    {
        std::cout << ", ramped up over " << solver.gravityRampTime() << " s";
    }
    std::cout << "\n"
        << "Corrector: " << c.nCorrectors() << " corrections, kappa = " << c.relaxation()
        << ", C dt = " << c.displacementFactor() << " m^2, freeSurface "
        << c.freeSurface().name()
        << "\n"
        // particleSetup reports rho0 l0^3; the solver's mass makes the
        // lattice's summation density exactly rho0 (DensityCorrector.hpp).
        << "Particle mass = rho0/sum_b W = " << c.mass() << " kg ("
        << c.mass()/(solver.rho0()*std::pow(solver.l0(), 3)) << " rho0 l0^3)\n";
    const sph::SurfaceTensionSettings& st = solver.surfaceTension();
    if (st.enabled())
    {
        std::cout << "Surface tension: sigma = " << st.sigma << ", "
            << st.model
            << ", c = " << st.coefficient << ", wettingFactor " << st.wetting
            << " (Young-Dupre cos theta " << st.youngDupreCosine() << ")"
            << ", capillary step limit " << solver.capillaryDeltaT() << " s (factor "
            << solver.capillaryTimeStepFactor() << ")\n";
    }
    else
    {
        std::cout << "Surface tension: off\n";
    }
    for (const std::unique_ptr<sph::BoundaryModel>& b : solver.boundaries().models())
    {
        b->report(std::cout);
    }
}

//- The start folder's particles, without the fields other applications
//  wrote there.
sph::ParticleCloud readStartCloud
(
    const fs::path& caseDir,
    const sph::RunTime& runTime,
    sph::Profiler& profiler
)
{
    std::cout << "Reading particles from " << runTime.startTimeName()
              << (runTime.restoredState() ? " (restart)" : "") << "\n";
    sph::ParticleCloud cloud;
    {
        auto timer = profiler.scope(sph::Phase::io);
        cloud = sph::readCloudFields(sph::cloudPath(caseDir, runTime.startTimeName()));
    }
    if (cloud.empty())
    {
        throw sph::Error("no particles in " + runTime.startTimeName() + "/lagrangian/particles");
    }
    // Fields other applications wrote into the time folder (ligamentCount's
    // structure labels, say) describe that time only: carried forward they
    // would be stale in every later folder.
    const std::vector<std::string> dropped = cloud.removeExtraFields();
    if (!dropped.empty())
    {
        std::cout << "Not carried forward (fields of other applications):";
        for (const std::string& name : dropped) std::cout << " " << name;
        std::cout << "\n";
    }
    return cloud;
}

//- controlDict's functions, and the ledger's table when the case changes
//  particles and controlDict does not list one.
sph::FunctionObjectList readFunctions(const sph::FunctionObject::Context& context)
{
    sph::FunctionObjectList functions
    (
        sph::Dictionary::fromFile(context.caseDir/"system"/"controlDict"), context
    );
    if (context.ledger && !functions.hasType("particleAccounting"))
    {
        functions.add("particleAccounting",
                      sph::Dictionary::fromString("type particleAccounting;", "sphFoam"), context);
    }
    return functions;
}

//- The objects' final tables; a failure there is reported, and leaves the
//  solve's result standing.
void endFunctions(sph::FunctionObjectList& functions)
{
    try
    {
        functions.end();
    }
    catch (const sph::Error& err)
    {
        sph::warning(std::string("function objects at the end of the run: ") + err.what());
    }
}

void printProgress
(
    sph::ProgressMeter& progress,
    const sph::RunTime& runTime,
    const sph::SphSolver::Statistics& stats,
    std::size_t nParticles
)
{
    progress.setEndTime(runTime.endTime());
    // Not measured only when endTime was changed during the run: then the
    // error the last correction acted on.
    const bool measured = !std::isnan(stats.finalMaxDensityError);
    std::cout << progress.line(runTime.timeIndex(), runTime.value(), runTime.deltaT0(),
                               nParticles,
                               measured ? stats.finalMaxDensityError : stats.maxDensityError,
                               measured ? stats.finalMeanDensityError : stats.meanDensityError)
              << std::flush;
}

void solve(const sph::Application& app)
{
    const fs::path& caseDir = app.casePath();
    sph::removeIncompleteTimeFolders(caseDir);

    sph::Profiler profiler;
    sph::RunTime runTime(caseDir);

    const auto sphSchemes = sph::Dictionary::fromFile(caseDir/"system"/"sphSchemes");
    const auto sphSolution = sph::Dictionary::fromFile(caseDir/"system"/"sphSolution");
    const auto transport = sph::Dictionary::fromFile(caseDir/"constant"/"transportProperties");
    const auto g = sph::Dictionary::fromFile(caseDir/"constant"/"g");
    const auto sphProperties = sph::Dictionary::fromFile(caseDir/"constant"/"sphProperties");

    sph::ParticleCloud cloud = readStartCloud(caseDir, runTime, profiler);

    sph::SphSolver solver(cloud, sphSchemes, sphSolution, transport, g, sphProperties, &profiler);
    if (runTime.restoredState())
    {
        solver.setPreviousDeltaT(runTime.deltaT0());
    }
    sph::InstabilityGuard guard(sphSolution, solver.rho0());
    printSetup(solver, cloud);
    if (!runTime.restoredState())
    {
        const sph::SphSolver::Relaxation r = solver.relaxInitialState();
        std::cout << "Initial state: max density error " << r.errorBefore;
        if (r.corrections > 0)
        {
            std::cout << ", " << r.errorAfter << " after " << r.corrections
                      << " position-only corrections (initialCorrectors)";
        }
        std::cout << "\n";
    }
    std::optional<sph::ParticleAccounting> ledger;
    if (solver.changesParticles())
    {
        ledger.emplace(caseDir, runTime.startTimeName(), cloud, solver.corrector().mass());
    }
    sph::reportUnused(sphSchemes);
    sph::reportUnused(sphSolution);
    sph::reportUnused(g);

    sph::FunctionObjectList functions = readFunctions({caseDir, runTime.startTimeName(),
        cloud.name(), runTime.writeOptions(), ledger ? &*ledger : nullptr});

    std::cout << "\nStarting time loop\n\n" << std::flush;
    sph::ProgressMeter progress(runTime.value(), runTime.endTime(), runTime.timeIndex());
    const long firstStep = runTime.timeIndex();
    long nWrites = 0;
    // Summed per step: inflow and sinks change the count during the run.
    double particleSteps = 0;
    while (runTime.run())
    {
        if (runTime.adjustTimeStep())
        {
            runTime.setDeltaT(solver.wantedDeltaT(runTime.maxCo()));
        }
        solver.setTime(runTime.value());
        // A logged step also sums the density after its last correction.
        solver.measureFinalDensity((runTime.timeIndex() + 1) % runTime.logInterval() == 0
                                   || runTime.lastStep());
        particleSteps += double(cloud.size());
        solver.step(runTime.deltaT());
        runTime.advance();
        profiler.countStep();
        if (ledger)
        {
            const sph::SphSolver::ParticleChanges changes = solver.changeParticles(runTime.value());
            ledger->add(changes.created, changes.removed);
        }

        const sph::SphSolver::Statistics& stats = solver.statistics();
        const sph::GuardReport report =
            guard.check(cloud, runTime.timeIndex(), runTime.value(), stats.maxDensityError);
        if (report)
        {
            auto timer = profiler.scope(sph::Phase::io);
            const fs::path failed = sph::writeFailedState
            (
                caseDir, runTime.timeName(), cloud, runTime.writeOptions(), report
            );
            endFunctions(functions);
            throw sph::Error
            (
                report.message() + "; the state at failure is in "
              + failed.filename().string() + "/, the last good time folder is kept"
            );
        }

        if (runTime.writeTime())
        {
            solver.prepareWrite();
            auto timer = profiler.scope(sph::Phase::io);
            writeTime(caseDir, runTime, cloud, ledger ? &*ledger : nullptr);
            runTime.purge();
            ++nWrites;
            if (ledger)
            {
                std::cout << ledger->line(cloud) << std::flush;
            }
        }
        if (!functions.empty())
        {
            auto timer = profiler.scope(sph::Phase::functionObjects);
            functions.execute(cloud, runTime);
        }

        if (runTime.timeIndex() % runTime.logInterval() == 0 || !runTime.run())
        {
            printProgress(progress, runTime, stats, cloud.size());
        }
    }

    endFunctions(functions);

    const long steps = runTime.timeIndex() - firstStep;
    const double elapsed = profiler.elapsed();
    std::cout << "\nEnd at time " << runTime.value() << ": " << steps << " steps, "
              << nWrites << " time folders written, " << solver.nRebuilds()
              << " neighbour-list builds\n"
              << "Particle-steps per second: " << (elapsed > 0 ? particleSteps/elapsed : 0.0)
              << " on " << omp_get_max_threads() << " threads (" << particleSteps
              << " particle-steps)\n\n"
              << profiler.table() << "\n";
}

void run(sph::Application& app)
{
    if (app.found("postProcess"))
    {
        sph::postProcess(app);
        return;
    }
    for (const char* option : {"func", "check", "time", "latestTime", "noZero"})
    {
        if (app.found(option))
        {
            throw sph::Error(std::string("-") + option + " is an option of -postProcess");
        }
    }
    solve(app);
}

} // namespace

int main(int argc, char* argv[])
{
    sph::Application app
    (
        "sphFoam",
        "Incompressible SPH by iterative velocity correction: run the case's time loop"
    );
    app.options().add_options()
        ("postProcess", "run the function objects on written times instead of solving");
    sph::addPostProcessOptions(app);
    return app.run(argc, argv, run);
}
