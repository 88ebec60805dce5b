/*---------------------------------------------------------------------------*\
Description
    The solver's clock, as OpenFOAM's Time: reads system/controlDict, picks
    the time folder to start from, steps the time, says when to write, lands
    on the write times and the end time exactly (never with a step shorter
    than half the wanted one), re-reads controlDict while the run goes on
    (runTimeModifiable), removes old time folders (purgeWrite), and writes
    and restores <time>/uniform/time, what a restart needs to take the
    uninterrupted run's steps.

    See docs/method.md, "15. Time-step limits", "Landing on the write
    times" (the write grid, exact time names, no tiny steps, the restart
    state), and docs/userGuide.md, "sphFoam" and "The solver's entries".

Usage
    In system/controlDict:
    \verbatim
    application     sphFoam;
    startFrom       startTime;          // startTime | latestTime
    startTime       0;                  // folder to start from; origin of the write grid
    stopAt          endTime;            // endTime (the only choice)
    endTime         0.02;
    deltaT          2e-06;              // the step, or the first one with adjustTimeStep
    adjustTimeStep  yes;                // the solver sets the step from maxCo (default no)
    maxCo           0.2;                // max displacement per step / l0 (default 0.2)
    maxDeltaT       1e-4;               // upper bound of the step (default: none)
                                        // (a wanted step grows by at most 20 % per step,
                                        // as OpenFOAM's solvers limit it)
    writeControl    adjustableRunTime;  // timeStep | adjustableRunTime (default timeStep)
    writeInterval   0.001;              // time (adjustableRunTime) or steps (timeStep)
    purgeWrite      0;                  // keep only the last N written folders (0: all)
    writeFormat     binary;             // ascii | binary
    writePrecision  8;
    timeFormat      general;            // general (the only choice)
    timePrecision   6;                  // raised automatically if names would repeat
    runTimeModifiable yes;              // re-read this file during the run (default yes)
    logInterval     10;                 // steps between progress lines (default 10)
    \endverbatim

    In the solver:
    \verbatim
    sph::RunTime runTime(casePath);
    while (runTime.run())
    {
        if (runTime.adjustTimeStep()) runTime.setDeltaT(wantedStep);
        step(cloud, runTime.deltaT());
        runTime.advance();
        if (runTime.writeTime())
        {
            sph::TimeFolderWriter w(casePath, runTime.timeName());
            // ... the fields into w.path(), with runTime.writeOptions()
            runTime.writeState(w.path());
            w.commit();
            runTime.purge();
        }
    }
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/dictionary/Dictionary.hpp"
#include "core/io/WriteOptions.hpp"

#include <deque>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace sph
{

class RunTime
{
public:
    enum class WriteControl { timeStep, adjustableRunTime };

    //- Read <caseDir>/system/controlDict, select the start folder and, if
    //  it holds uniform/time, restore the state. Throws IOError
    //  (file:line:keyword) on bad entries, sph::Error when the start
    //  folder does not exist. Progress of re-reads goes to log.
    explicit RunTime(const std::filesystem::path& caseDir,
                     std::ostream& log = std::cout);

    // The start

    //- The folder to read the particles from.
    const std::string& startTimeName() const { return startTimeName_; }
    //- Whether the start folder had uniform/time (a restart).
    bool restoredState() const { return restoredState_; }

    // The clock

    //- Current time (the end of the last step taken).
    double value() const { return value_; }
    //- The step to take next (already shortened to hit a write or end time).
    double deltaT() const { return deltaT_; }
    //- The last step taken.
    double deltaT0() const { return deltaT0_; }
    //- Steps taken since the case's start (continued across restarts).
    long timeIndex() const { return index_; }
    double endTime() const { return controls_.endTime; }

    //- The step the solver wants (e.g. from maxCo; infinity is allowed,
    //  for a fluid at rest). It is limited to 1.2 times the previous wanted
    //  step and to maxDeltaT, then adjusted to hit the next write or end
    //  time; deltaT() returns the result. Throws sph::Error on NaN or a
    //  step that is not positive.
    void setDeltaT(double dtWanted);

    //- value() < endTime (with a tolerance of 1e-9 of a step).
    bool run() const;

    //- The time the next advance() reaches: value() + deltaT() as advance()
    //  adds it (a run of equal steps counted from its start, so that the
    //  steps do not accumulate round-off).
    double nextValue() const;

    //- The next advance() ends the run (unless controlDict's endTime is
    //  changed before it).
    bool lastStep() const;

    //- Take the step: ++index, value += deltaT, set writeTime(), re-read
    //  controlDict if runTimeModifiable and it changed, and prepare the
    //  next deltaT().
    void advance();

    //- The step just taken ended on a write time (or the end time).
    bool writeTime() const { return writeTime_; }

    //- Name of the current time (timePrecision significant digits, raised
    //  when it would repeat the previous write's name).
    std::string timeName() const;

    // Settings from controlDict

    bool adjustTimeStep() const { return controls_.adjustTimeStep; }
    double maxCo() const { return controls_.maxCo; }
    //- Infinity when there is no limit.
    double maxDeltaT() const { return controls_.maxDeltaT; }
    WriteControl writeControl() const { return controls_.writeControl; }
    double writeInterval() const { return controls_.writeInterval; }
    int purgeWrite() const { return controls_.purgeWrite; }
    bool runTimeModifiable() const { return controls_.runTimeModifiable; }
    long logInterval() const { return controls_.logInterval; }
    WriteOptions writeOptions() const;
    const std::filesystem::path& casePath() const { return caseDir_; }
    const std::filesystem::path& controlDictPath() const { return controlDictPath_; }

    // Restart state and purging

    //- Write <timeDir>/uniform/time (timeDir: the folder being written,
    //  e.g. TimeFolderWriter::path()).
    void writeState(const std::filesystem::path& timeDir) const;

    //- Read <timeDir>/uniform/time into the clock; false if there is none.
    //  Throws IOError on a corrupt file.
    bool readState(const std::filesystem::path& timeDir);

    //- After the folder timeName() was written: queue it and remove the
    //  oldest folders of this run beyond purgeWrite. Returns their names.
    std::vector<std::string> purge();

    //- Re-read controlDict now if it changed (advance() calls it). Returns
    //  true when new settings were taken.
    bool readIfModified();

private:
    // The settings that controlDict gives and that may change in a run.
    struct Controls
    {
        double startTime = 0;
        bool latestTime = false;
        double endTime = 0;
        double deltaT = 0;
        bool adjustTimeStep = false;
        double maxCo = 0.2;
        double maxDeltaT = 0;       // infinity: no limit
        WriteControl writeControl = WriteControl::timeStep;
        double writeInterval = 1;
        int purgeWrite = 0;
        bool runTimeModifiable = true;
        long logInterval = 10;
        WriteOptions writeOptions;
    };

    static Controls readControls(const Dictionary& dict);
    void apply(const Controls& c);
    void logChanges(const Controls& old, const Controls& c) const;
    void findNextWrite();
    void adjustDeltaT();
    void resetClock();

    std::filesystem::path caseDir_;
    std::filesystem::path controlDictPath_;
    std::ostream& log_;
    std::filesystem::file_time_type controlDictTime_;
    Controls controls_;

    std::string startTimeName_;
    bool restoredState_ = false;

    int timePrecision_ = 6;     // raised when names would repeat

    // The clock.
    double value_ = 0;
    long index_ = 0;
    double baseDeltaT_ = 0;     // wanted step, before the write/end adjustment
    double deltaT_ = 0;         // step to take next
    double deltaT0_ = 0;        // last step taken
    bool writeTime_ = false;

    // Target of the next step when it was shortened or stretched to land
    // on a write or end time; the step then ends exactly there.
    bool snap_ = false;
    double snapTarget_ = 0;
    bool snapIsWrite_ = false;
    long nextWriteIndex_ = 1;   // adjustableRunTime: next write at origin + k*interval

    // Counting a constant step: value = anchorValue + n*anchorDeltaT.
    double anchorValue_ = 0;
    double anchorDeltaT_ = 0;
    long anchorSteps_ = 0;
    bool anchored_ = false;

    std::string lastWriteName_;
    std::deque<std::string> written_;
};

} // namespace sph
