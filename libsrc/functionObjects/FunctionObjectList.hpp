/*---------------------------------------------------------------------------*\
Description
    The function objects of a run (FunctionObject.hpp) and when each one
    runs. During a solve an object runs after the steps its writeControl
    picks:
        timeStep    every writeInterval-th step
        writeTime   every writeInterval-th written time (the default, 1)
        runTime     the first step at or after each multiple of
                    writeInterval [s]
    On written times (postProcess) every object runs at every selected
    time. An object that fails during a solve is reported and switched
    off, and the solve goes on: its results are not worth the run.

    Which objects: all of controlDict's `functions { }`, or those named
    (postProcess -func NAME): NAME's entry in `functions`, or else an
    object of type NAME with the entries of system/<NAME>Dict (the
    post-processing utilities' dictionaries), or its defaults without one.
\*---------------------------------------------------------------------------*/
#pragma once

#include "functionObjects/FunctionObject.hpp"

#include <functional>
#include <vector>

namespace sph
{

class RunTime;

class FunctionObjectList
{
public:
    //- controlDict's `functions` (none when absent).
    FunctionObjectList(const Dictionary& controlDict, const FunctionObject::Context& context);

    //- The named ones, looked up as described above; amend, if given,
    //  edits each one's dictionary before the object reads it.
    FunctionObjectList(const Dictionary& controlDict, const std::vector<std::string>& names,
                       const FunctionObject::Context& context,
                       const std::function<void(Dictionary&)>& amend = nullptr);

    //- One more object: name, its dictionary (with `type`).
    void add(const std::string& name, const Dictionary& dict,
             const FunctionObject::Context& context);

    //- Whether an object of this type is in the list.
    bool hasType(const std::string& type) const;

    bool empty() const { return entries_.empty(); }
    std::size_t size() const { return entries_.size(); }

    //- During a solve, after the step runTime has just reached (its
    //  folder, if a write time, written from these particles).
    void execute(const ParticleCloud& cloud, const RunTime& runTime);

    //- On a written time: every object.
    void executeAll(const ParticleCloud& cloud, const TimeInstant& t);

    //- Every object's end; throws sph::Error listing each that failed.
    void end();

    //- Every object's check; throws sph::Error listing each that failed.
    void check() const;

private:
    enum class Control { timeStep, writeTime, runTime };

    struct Entry
    {
        std::unique_ptr<FunctionObject> object;
        std::string type;
        Control control = Control::writeTime;
        double interval = 1;
        long writes = 0;            // written times seen (writeTime)
        long multiples = 0;         // multiples of interval passed (runTime)
        bool failed = false;
    };

    std::vector<Entry> entries_;

    bool due(Entry& e, long timeIndex, double t, bool written) const;
};

} // namespace sph
