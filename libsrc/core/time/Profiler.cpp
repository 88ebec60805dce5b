#include "core/time/Profiler.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace sph
{

namespace
{

double secondsBetween(Profiler::Clock::time_point a, Profiler::Clock::time_point b)
{
    return std::chrono::duration<double>(b - a).count();
}

std::string format(const char* fmt, double x)
{
    char buf[64];
    const int n = std::snprintf(buf, sizeof(buf), fmt, x);
    return std::string(buf, n);
}

} // namespace


const char* phaseName(Phase p)
{
    switch (p)
    {
        case Phase::neighbourSearch: return "neighbour search";
        case Phase::density:         return "density";
        case Phase::corrections:     return "corrections";
        case Phase::forces:          return "forces";
        case Phase::io:              return "I/O";
        case Phase::functionObjects: return "function objects";
        case Phase::other:           return "other";
        case Phase::nPhases:         break;
    }
    return "?";
}


std::string formatDuration(double seconds)
{
    if (!std::isfinite(seconds) || seconds < 0) return "-";
    const long long total = std::llround(seconds);
    const long long days = total/86400;
    const long long h = (total/3600)%24;
    const long long m = (total/60)%60;
    const long long s = total%60;
    char buf[64];
    const int n = days > 0
        ? std::snprintf(buf, sizeof(buf), "%lldd %lld:%02lld:%02lld", days, h, m, s)
        : std::snprintf(buf, sizeof(buf), "%lld:%02lld:%02lld", h, m, s);
    return std::string(buf, n);
}


// * * * * * * * * * * * * * * * * Profiler  * * * * * * * * * * * * * * * //

Profiler::Profiler()
{
    restart();
}


Profiler::Scope::Scope(Profiler* profiler, Phase phase)
:
    profiler_(profiler),
    outer_(profiler ? profiler->current_ : Phase::other)
{
    if (profiler_) profiler_->switchTo(phase);
}


Profiler::Scope::~Scope()
{
    if (profiler_) profiler_->switchTo(outer_);
}


void Profiler::restart()
{
    seconds_.fill(0);
    steps_ = 0;
    current_ = Phase::other;
    start_ = Clock::now();
    lastSwitch_ = start_;
}


void Profiler::switchTo(Phase p)
{
    const Clock::time_point now = Clock::now();
    seconds_[std::size_t(current_)] += secondsBetween(lastSwitch_, now);
    lastSwitch_ = now;
    current_ = p;
}


double Profiler::seconds(Phase p) const
{
    double s = seconds_[std::size_t(p)];
    if (p == current_)
    {
        s += secondsBetween(lastSwitch_, Clock::now());
    }
    return s;
}


double Profiler::elapsed() const
{
    return secondsBetween(start_, Clock::now());
}


std::string Profiler::table() const
{
    // One clock read for the whole table, so the rows add up to the total.
    const Clock::time_point now = Clock::now();
    std::array<double, std::size_t(Phase::nPhases)> s = seconds_;
    s[std::size_t(current_)] += secondsBetween(lastSwitch_, now);
    double total = 0;
    for (double x : s) total += x;

    std::string t;
    char buf[160];
    std::snprintf(buf, sizeof(buf), "%-18s %12s %8s %14s\n",
                  "phase", "seconds", "%", "ms per step");
    t += buf;
    const auto row = [&](const char* name, double seconds)
    {
        const double percent = total > 0 ? 100*seconds/total : 0;
        const std::string perStep = steps_ > 0 ? format("%.4g", 1e3*seconds/double(steps_)) : "-";
        std::snprintf(buf, sizeof(buf), "%-18s %12.4f %8.1f %14s\n",
                      name, seconds, percent, perStep.c_str());
        t += buf;
    };
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        row(phaseName(Phase(i)), s[i]);
    }
    row("total", total);
    std::snprintf(buf, sizeof(buf), "%ld steps\n", steps_);
    t += buf;
    return t;
}


// * * * * * * * * * * * * * * * ProgressMeter  * * * * * * * * * * * * * * //

ProgressMeter::ProgressMeter(double startTime, double endTime, long startStep)
:
    endTime_(endTime),
    start_(std::chrono::steady_clock::now())
{
    samples_[0] = {0, startTime, startStep};
    nSamples_ = 1;
    next_ = 1;
    eta_ = std::numeric_limits<double>::infinity();
}


std::string ProgressMeter::line
(
    long step, double time, double deltaT, std::size_t particles,
    double maxDensityError, double meanDensityError
)
{
    const double wall = std::chrono::duration<double>(
        std::chrono::steady_clock::now() - start_).count();
    return line(step, time, deltaT, particles, maxDensityError, meanDensityError, wall);
}


std::string ProgressMeter::line
(
    long step, double time, double deltaT, std::size_t particles,
    double maxDensityError, double meanDensityError, double wallSeconds
)
{
    // The oldest sample in the window is where the rates are taken from.
    const Sample& oldest = samples_[nSamples_ < window_ ? 0 : next_];
    const double dWall = wallSeconds - oldest.wall;
    if (dWall > 0)
    {
        stepRate_ = double(step - oldest.step)/dWall;
        timeRate_ = (time - oldest.time)/dWall;
    }
    eta_ = timeRate_ > 0
        ? std::max(endTime_ - time, 0.0)/timeRate_
        : std::numeric_limits<double>::infinity();

    samples_[next_] = {wallSeconds, time, step};
    next_ = (next_ + 1)%window_;
    nSamples_ = std::min(nSamples_ + 1, window_);

    char buf[512];
    const int n = std::snprintf(buf, sizeof(buf),
        "Time = %.*g\n\n"
        "    deltaT = %g, particles = %zu\n"
        "    density error: max = %.3g, mean = %.3g\n"
        "    steps/s = %.4g, elapsed = %s, ETA = %s\n\n",
        12, time, deltaT, particles, maxDensityError, meanDensityError,
        stepRate_, formatDuration(wallSeconds).c_str(), formatDuration(eta_).c_str());
    return std::string(buf, std::size_t(n) < sizeof(buf) ? n : sizeof(buf) - 1);
}

} // namespace sph
