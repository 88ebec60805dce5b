/*---------------------------------------------------------------------------*\
Description
    Where the wall time of a run goes (Profiler), and the progress lines of
    the log (ProgressMeter).

    Profiler: named phases timed by scoped (RAII) timers on
    std::chrono::steady_clock. Times are exclusive: an open scope owns the
    time until it closes or a nested scope opens, and time outside every
    scope is "other", so the phases always sum to the elapsed time. A scope
    costs two clock reads: use a few per step, never per particle, opened
    by the thread that owns the Profiler, outside OpenMP parallel regions
    (around them).

    ProgressMeter: the OpenFOAM-like progress lines; the step rate and the
    remaining wall time come from the last 8 progress intervals, so a run
    that slows down or speeds up is estimated from now.

    See docs/userGuide.md, "sphFoam", for the lines and the table.

Usage
    \verbatim
    sph::Profiler profiler;                    // starts the clock
    sph::ProgressMeter progress(runTime.value(), runTime.endTime());
    while (runTime.run())
    {
        {
            auto timer = profiler.scope(sph::Phase::neighbourSearch);
            neighbours.update(cloud);
        }
        ...
        runTime.advance();
        profiler.countStep();
        if (runTime.timeIndex() % runTime.logInterval() == 0)
        {
            progress.setEndTime(runTime.endTime());
            std::cout << progress.line(runTime.timeIndex(), runTime.value(),
                runTime.deltaT0(), cloud.size(), maxErr, meanErr);
        }
    }
    std::cout << profiler.table();     // phase, seconds, % of total, ms per step
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <string>

namespace sph
{

enum class Phase
{
    neighbourSearch,
    density,
    corrections,
    forces,
    io,
    functionObjects,
    other,
    nPhases
};

//- "neighbour search", "density", "corrections", "forces", "I/O",
//  "function objects", "other".
const char* phaseName(Phase p);

//- "h:mm:ss" (and days as "Nd h:mm:ss" beyond 24 h); "-" when not finite.
std::string formatDuration(double seconds);

class Profiler
{
public:
    using Clock = std::chrono::steady_clock;

    //- Starts the clock.
    Profiler();

    //- The time from construction (or restart()) until the scope is opened
    //  is charged to the phase that was open before; the scope's own time to
    //  its phase. A null profiler times nothing.
    class Scope
    {
    public:
        Scope(Profiler& profiler, Phase phase) : Scope(&profiler, phase) {}
        Scope(Profiler* profiler, Phase phase);
        ~Scope();
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

    private:
        Profiler* profiler_;
        Phase outer_;
    };

    //- A timer for phase p until the returned object goes out of scope.
    [[nodiscard]] Scope scope(Phase p) { return Scope(*this, p); }

    //- Zero every phase and the step count, restart the clock.
    void restart();

    //- One more time step (for the per-step column).
    void countStep() { ++steps_; }
    long steps() const { return steps_; }

    //- Seconds charged to p so far (the open phase up to now).
    double seconds(Phase p) const;
    //- Wall seconds since construction or restart(): the sum of all phases.
    double elapsed() const;

    //- The table: phase, seconds, % of total, ms per step, and the total.
    std::string table() const;

private:
    friend class Scope;

    // Charge the time since the last switch to the open phase, open p.
    void switchTo(Phase p);

    std::array<double, std::size_t(Phase::nPhases)> seconds_{};
    Clock::time_point start_;
    Clock::time_point lastSwitch_;
    Phase current_ = Phase::other;
    long steps_ = 0;
};

class ProgressMeter
{
public:
    //- The run goes from startTime to endTime (simulated); the wall clock
    //  starts now.
    ProgressMeter(double startTime, double endTime, long startStep = 0);

    //- After a runTimeModifiable change of endTime.
    void setEndTime(double endTime) { endTime_ = endTime; }

    //- The progress lines for the step that ended at time; records a
    //  sample for the rates. deltaT is the step just taken.
    std::string line(long step, double time, double deltaT,
                     std::size_t particles,
                     double maxDensityError, double meanDensityError);

    //- As above with the wall seconds since the start given (for tests).
    std::string line(long step, double time, double deltaT,
                     std::size_t particles,
                     double maxDensityError, double meanDensityError,
                     double wallSeconds);

    //- Steps per wall second and simulated time per wall second over the
    //  recent samples (0 before there are two).
    double stepRate() const { return stepRate_; }
    double timeRate() const { return timeRate_; }
    //- Wall seconds still to go at the recent rate (infinity if unknown).
    double eta() const { return eta_; }

private:
    struct Sample
    {
        double wall;
        double time;
        long step;
    };

    // Rates are taken over this many past progress lines.
    static constexpr std::size_t window_ = 8;

    double endTime_;
    std::chrono::steady_clock::time_point start_;
    std::array<Sample, window_> samples_{};
    std::size_t nSamples_ = 0;
    std::size_t next_ = 0;
    double stepRate_ = 0;
    double timeRate_ = 0;
    double eta_ = 0;
};

} // namespace sph
