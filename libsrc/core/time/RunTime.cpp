#include "core/time/RunTime.hpp"

#include "core/error/error.hpp"
#include "core/io/FieldIO.hpp"
#include "core/time/TimeName.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

namespace sph
{

namespace fs = std::filesystem;

namespace
{

// A step may be stretched by this fraction to land on a write or end time
// instead of leaving a sliver of a step after it.
constexpr double maxStretch = 0.05;

// A wanted step grows by at most this factor per step (OpenFOAM's solvers
// use the same bound): a sudden jump of the step is how explicit runs
// blow up, and it makes a wanted step of infinity (fluid at rest) safe.
constexpr double maxGrowth = 1.2;

const double infinity = std::numeric_limits<double>::infinity();

// 17 significant digits read back to the same double (IEEE 754 binary64).
std::string exact(double x)
{
    char buf[40];
    const int n = std::snprintf(buf, sizeof(buf), "%.17g", x);
    return std::string(buf, n);
}

// For the log of changed settings.
std::string brief(double x)
{
    char buf[40];
    const int n = std::snprintf(buf, sizeof(buf), "%g", x);
    return std::string(buf, n);
}

const char* writeControlName(RunTime::WriteControl w)
{
    return w == RunTime::WriteControl::timeStep ? "timeStep" : "adjustableRunTime";
}

const char* formatName(WriteOptions::Format f)
{
    return f == WriteOptions::Format::ascii ? "ascii" : "binary";
}

double positive(const Dictionary& dict, const std::string& keyword, double value)
{
    if (!(value > 0) || !std::isfinite(value))
    {
        dict.fail(keyword, "expected a positive number, found " + brief(value));
    }
    return value;
}

} // namespace


RunTime::RunTime(const fs::path& caseDir, std::ostream& log)
:
    caseDir_(caseDir),
    controlDictPath_(caseDir/"system"/"controlDict"),
    log_(log)
{
    const Dictionary dict = Dictionary::fromFile(controlDictPath_);
    controls_ = readControls(dict);
    reportUnused(dict);
    std::error_code ec;
    controlDictTime_ = fs::last_write_time(controlDictPath_, ec);
    timePrecision_ = controls_.writeOptions.timePrecision;

    const std::vector<TimeInstant> times = listTimes(caseDir_);
    if (controls_.latestTime)
    {
        if (times.empty())
        {
            dict.fail("startFrom", "latestTime: the case '" + caseDir_.string()
                      + "' has no time folder");
        }
        startTimeName_ = times.back().name;
        value_ = times.back().value;
    }
    else
    {
        const double s = controls_.startTime;
        const auto match = std::find_if(times.begin(), times.end(),
            [s](const TimeInstant& t)
            {
                return std::abs(t.value - s) <= 1e-12*std::max(std::abs(s), std::abs(t.value));
            });
        if (match == times.end())
        {
            std::string listed;
            for (const TimeInstant& t : times)
            {
                listed += (listed.empty() ? "" : " ") + t.name;
            }
            dict.fail("startTime", "no time folder " + sph::timeName(s, 17) + " in '"
                      + caseDir_.string() + "' (time folders: "
                      + (listed.empty() ? "none" : listed) + ")");
        }
        startTimeName_ = match->name;
        value_ = match->value;
    }
    lastWriteName_ = startTimeName_;
    baseDeltaT_ = std::min(controls_.deltaT, controls_.maxDeltaT);

    restoredState_ = readState(caseDir_/startTimeName_);
    if (!restoredState_)
    {
        resetClock();
    }
}


RunTime::Controls RunTime::readControls(const Dictionary& dict)
{
    Controls c;
    // Read so that it is not reported as unused; any application name is
    // accepted (a case may be shared by several solvers).
    dict.getOrDefault<std::string>("application", "sphFoam");
    dict.readElsewhere("functions");
    c.latestTime =
        dict.getWord("startFrom", {"startTime", "latestTime"}, "startTime") == "latestTime";
    c.startTime = dict.getOrDefault<double>("startTime", 0);
    dict.getWord("stopAt", {"endTime"}, "endTime");
    c.endTime = dict.get<double>("endTime");
    if (!std::isfinite(c.endTime))
    {
        dict.fail("endTime", "expected a finite time");
    }
    c.deltaT = positive(dict, "deltaT", dict.get<double>("deltaT"));
    c.adjustTimeStep = dict.getOrDefault<bool>("adjustTimeStep", false);
    c.maxCo = positive(dict, "maxCo", dict.getOrDefault<double>("maxCo", c.maxCo));
    c.maxDeltaT = dict.found("maxDeltaT")
        ? positive(dict, "maxDeltaT", dict.get<double>("maxDeltaT"))
        : infinity;
    c.writeControl =
        dict.getWord("writeControl", {"timeStep", "adjustableRunTime"}, "timeStep") == "timeStep"
      ? WriteControl::timeStep
      : WriteControl::adjustableRunTime;
    c.writeInterval = positive(dict, "writeInterval", dict.get<double>("writeInterval"));
    if (c.writeControl == WriteControl::timeStep
     && (c.writeInterval != std::floor(c.writeInterval) || c.writeInterval > 1e15))
    {
        dict.fail("writeInterval", "writeControl timeStep: expected a whole number of steps, found "
                  + brief(c.writeInterval));
    }
    c.purgeWrite = dict.getOrDefault<int>("purgeWrite", 0);
    if (c.purgeWrite < 0)
    {
        dict.fail("purgeWrite", "expected 0 (keep all) or a positive number of time folders");
    }
    c.writeOptions = WriteOptions::fromControlDict(dict);
    dict.getWord("timeFormat", {"general"}, "general");
    c.runTimeModifiable = dict.getOrDefault<bool>("runTimeModifiable", true);
    c.logInterval = dict.getOrDefault<long>("logInterval", 10);
    if (c.logInterval < 1)
    {
        dict.fail("logInterval", "expected a positive number of steps");
    }
    return c;
}


void RunTime::resetClock()
{
    anchored_ = false;
    findNextWrite();
    adjustDeltaT();
}


void RunTime::findNextWrite()
{
    if (controls_.writeControl != WriteControl::adjustableRunTime) return;
    // The first write time after now; a time that is a write time up to
    // round-off (a restart from a written folder) counts as passed.
    const double k = (value_ - controls_.startTime)/controls_.writeInterval;
    nextWriteIndex_ = long(std::floor(k + 1e-9)) + 1;
}


void RunTime::adjustDeltaT()
{
    const double base = baseDeltaT_;
    double target = controls_.endTime;
    bool isWrite = false;
    if (controls_.writeControl == WriteControl::adjustableRunTime)
    {
        const double w =
            controls_.startTime + double(nextWriteIndex_)*controls_.writeInterval;
        if (w <= controls_.endTime)
        {
            target = w;
            isWrite = true;
        }
    }
    const double remaining = target - value_;
    snap_ = false;
    if (remaining <= 0)
    {
        deltaT_ = base;
    }
    else if (remaining <= base*(1 + maxStretch))
    {
        deltaT_ = remaining;
        snap_ = true;
        snapTarget_ = target;
        snapIsWrite_ = isWrite;
    }
    else if (remaining < 2*base)
    {
        deltaT_ = 0.5*remaining;
    }
    else
    {
        deltaT_ = base;
    }
}


void RunTime::setDeltaT(double dtWanted)
{
    if (std::isnan(dtWanted) || !(dtWanted > 0))
    {
        throw Error("time step: the wanted step " + brief(dtWanted)
                    + " is not a positive number");
    }
    baseDeltaT_ = std::min({dtWanted, maxGrowth*baseDeltaT_, controls_.maxDeltaT});
    adjustDeltaT();
}


bool RunTime::run() const
{
    return value_ < controls_.endTime - 1e-9*baseDeltaT_;
}


double RunTime::nextValue() const
{
    if (snap_) return snapTarget_;
    if (anchored_ && deltaT_ == anchorDeltaT_)
    {
        return anchorValue_ + double(anchorSteps_ + 1)*anchorDeltaT_;
    }
    return value_ + deltaT_;
}


bool RunTime::lastStep() const
{
    return !(nextValue() < controls_.endTime - 1e-9*baseDeltaT_);
}


void RunTime::advance()
{
    deltaT0_ = deltaT_;
    ++index_;
    const double next = nextValue();
    if (snap_)
    {
        anchored_ = false;
    }
    else if (anchored_ && deltaT_ == anchorDeltaT_)
    {
        ++anchorSteps_;
    }
    else
    {
        anchorValue_ = value_;
        anchorDeltaT_ = deltaT_;
        anchorSteps_ = 1;
        anchored_ = true;
    }
    value_ = next;

    if (controls_.writeControl == WriteControl::adjustableRunTime)
    {
        writeTime_ = snap_ && snapIsWrite_;
        if (writeTime_) ++nextWriteIndex_;
    }
    else
    {
        writeTime_ = index_ % long(controls_.writeInterval) == 0;
    }
    if (!run())
    {
        writeTime_ = true;
    }

    if (writeTime_)
    {
        // Counting restarts from every written time, so that a run
        // restarted from it counts the same way.
        anchored_ = false;
        const int precision = timePrecision_;
        while (timePrecision_ < 17 && sph::timeName(value_, timePrecision_) == lastWriteName_)
        {
            ++timePrecision_;
        }
        if (timePrecision_ != precision)
        {
            warning("timePrecision " + std::to_string(precision)
                    + " cannot tell time " + exact(value_) + " from the previous write '"
                    + lastWriteName_ + "': raised to " + std::to_string(timePrecision_));
        }
        lastWriteName_ = timeName();
    }

    if (controls_.runTimeModifiable)
    {
        readIfModified();
    }
    adjustDeltaT();
}


std::string RunTime::timeName() const
{
    return sph::timeName(value_, timePrecision_);
}


WriteOptions RunTime::writeOptions() const
{
    WriteOptions opts = controls_.writeOptions;
    opts.timePrecision = timePrecision_;
    return opts;
}


bool RunTime::readIfModified()
{
    std::error_code ec;
    const fs::file_time_type t = fs::last_write_time(controlDictPath_, ec);
    if (ec || t == controlDictTime_) return false;
    controlDictTime_ = t;

    Controls c;
    try
    {
        const Dictionary dict = Dictionary::fromFile(controlDictPath_);
        c = readControls(dict);
        reportUnused(dict);
    }
    catch (const Error& e)
    {
        warning(std::string("controlDict changed but cannot be used, the previous settings stay: ")
                + e.what());
        return false;
    }
    logChanges(controls_, c);

    // Where the run started is history.
    c.startTime = controls_.startTime;
    c.latestTime = controls_.latestTime;

    const bool newWriteGrid = c.writeControl != controls_.writeControl
                           || c.writeInterval != controls_.writeInterval;
    if (c.writeOptions.timePrecision != controls_.writeOptions.timePrecision)
    {
        timePrecision_ = c.writeOptions.timePrecision;
    }
    controls_ = c;
    if (!controls_.adjustTimeStep)
    {
        baseDeltaT_ = controls_.deltaT;
    }
    baseDeltaT_ = std::min(baseDeltaT_, controls_.maxDeltaT);
    if (newWriteGrid)
    {
        findNextWrite();
    }
    adjustDeltaT();
    return true;
}


void RunTime::logChanges(const Controls& o, const Controls& c) const
{
    bool any = false;
    const auto changed = [&](const char* keyword, const std::string& from, const std::string& to)
    {
        if (from == to) return;
        if (!any)
        {
            log_ << "controlDict changed (time " << timeName() << "):\n";
            any = true;
        }
        log_ << "    " << keyword << ": " << from << " -> " << to << '\n';
    };
    const auto yesNo = [](bool b) { return std::string(b ? "yes" : "no"); };

    changed("startFrom", o.latestTime ? "latestTime" : "startTime",
            c.latestTime ? "latestTime" : "startTime");
    changed("startTime", brief(o.startTime), brief(c.startTime));
    changed("endTime", brief(o.endTime), brief(c.endTime));
    changed("deltaT", brief(o.deltaT), brief(c.deltaT));
    changed("adjustTimeStep", yesNo(o.adjustTimeStep), yesNo(c.adjustTimeStep));
    changed("maxCo", brief(o.maxCo), brief(c.maxCo));
    changed("maxDeltaT", brief(o.maxDeltaT), brief(c.maxDeltaT));
    changed("writeControl", writeControlName(o.writeControl), writeControlName(c.writeControl));
    changed("writeInterval", brief(o.writeInterval), brief(c.writeInterval));
    changed("purgeWrite", std::to_string(o.purgeWrite), std::to_string(c.purgeWrite));
    changed("writeFormat", formatName(o.writeOptions.format), formatName(c.writeOptions.format));
    changed("writePrecision", std::to_string(o.writeOptions.writePrecision),
            std::to_string(c.writeOptions.writePrecision));
    changed("timePrecision", std::to_string(o.writeOptions.timePrecision),
            std::to_string(c.writeOptions.timePrecision));
    changed("runTimeModifiable", yesNo(o.runTimeModifiable), yesNo(c.runTimeModifiable));
    changed("logInterval", std::to_string(o.logInterval), std::to_string(c.logInterval));
    if (o.latestTime != c.latestTime || o.startTime != c.startTime)
    {
        log_ << "    (startFrom and startTime take effect at the next start)\n";
    }
    log_.flush();
}


void RunTime::writeState(const fs::path& timeDir) const
{
    const fs::path dir = timeDir/"uniform";
    fs::create_directories(dir);
    const fs::path file = dir/"time";
    std::ofstream os(file, std::ios::binary | std::ios::trunc);
    os << fileBanner()
       << foamHeader("dictionary", timeName() + "/uniform", "time")
       << "// The clock at this time; 17 significant digits read back exactly.\n"
       << "value           " << exact(value_) << ";\n"
       << "name            \"" << timeName() << "\";\n"
       << "index           " << index_ << ";\n"
       << "deltaT          " << exact(baseDeltaT_) << ";\n"
       << "deltaT0         " << exact(deltaT0_) << ";\n";
    os.close();
    if (!os)
    {
        throw Error("cannot write '" + file.string() + "'");
    }
}


bool RunTime::readState(const fs::path& timeDir)
{
    const fs::path file = timeDir/"uniform"/"time";
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return false;

    const Dictionary dict = Dictionary::fromFile(file);
    const double value = dict.get<double>("value");
    dict.get<std::string>("name");
    const long index = dict.get<long>("index");
    const double deltaT = positive(dict, "deltaT", dict.get<double>("deltaT"));
    const double deltaT0 = dict.get<double>("deltaT0");
    if (index < 0)
    {
        dict.fail("index", "expected a time index >= 0");
    }

    value_ = value;
    index_ = index;
    deltaT0_ = deltaT0;
    // Without adjustTimeStep the controlDict's step rules (a user may have
    // changed it for the continued run).
    baseDeltaT_ = std::min(controls_.adjustTimeStep ? deltaT : controls_.deltaT,
                           controls_.maxDeltaT);
    resetClock();
    return true;
}


std::vector<std::string> RunTime::purge()
{
    const std::string name = timeName();
    if (written_.empty() || written_.back() != name)
    {
        written_.push_back(name);
    }
    std::vector<std::string> removed;
    if (controls_.purgeWrite <= 0) return removed;
    while (written_.size() > std::size_t(controls_.purgeWrite))
    {
        std::error_code ec;
        fs::remove_all(caseDir_/written_.front(), ec);
        if (ec)
        {
            warning("purgeWrite: cannot remove '" + (caseDir_/written_.front()).string()
                    + "': " + ec.message());
        }
        else
        {
            removed.push_back(written_.front());
        }
        written_.pop_front();
    }
    return removed;
}

} // namespace sph
