#include "functionObjects/FunctionObjectList.hpp"

#include "core/error/error.hpp"
#include "core/time/RunTime.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>

namespace fs = std::filesystem;

namespace sph
{

namespace
{

// Multiples of interval passed at time t; the tolerance keeps a step that
// lands on a multiple up to round-off from being counted late.
long multiplesPassed(double t, double interval)
{
    return long(std::floor(t/interval + 1e-9));
}

// controlDict's functions, or null without one; anything but a dictionary
// is an error (a list would otherwise run nothing without a word).
const Dictionary* findFunctions(const Dictionary& controlDict)
{
    if (controlDict.found("functions") && !controlDict.isDict("functions"))
    {
        controlDict.fail("functions", "expected a dictionary of function objects,"
                         " functions { name { type ...; } }");
    }
    return controlDict.findDict("functions");
}

} // namespace

FunctionObjectList::FunctionObjectList
(
    const Dictionary& controlDict,
    const FunctionObject::Context& context
)
{
    const Dictionary* functions = findFunctions(controlDict);
    if (!functions) return;
    for (const std::string& name : functions->keys())
    {
        if (!functions->isDict(name))
        {
            functions->fail(name, "expected a function object's dictionary { type ...; }");
        }
        add(name, functions->subDict(name), context);
    }
}

FunctionObjectList::FunctionObjectList
(
    const Dictionary& controlDict,
    const std::vector<std::string>& names,
    const FunctionObject::Context& context,
    const std::function<void(Dictionary&)>& amend
)
{
    const Dictionary* functions = findFunctions(controlDict);
    for (std::size_t n = 0; n < names.size(); ++n)
    {
        const std::string& name = names[n];
        if (std::find(names.begin(), names.begin() + n, name) != names.begin() + n)
        {
            throw Error("-func " + name + " is given twice: its tables would be one file");
        }
        if (functions && functions->found(name) && !functions->isDict(name))
        {
            functions->fail(name, "expected a function object's dictionary { type ...; }");
        }
        if (functions && functions->isDict(name))
        {
            Dictionary dict = functions->subDict(name);
            if (amend) amend(dict);
            add(name, dict, context);
            continue;
        }
        const fs::path file = context.caseDir/"system"/(name + "Dict");
        Dictionary dict = fs::exists(file) ? Dictionary::fromFile(file) : Dictionary(name);
        const std::string type = dict.getOrDefault<std::string>("type", name);
        if (!FunctionObject::Selection::find(type))
        {
            // A type entry of the utility's dictionary that is not an
            // object's, e.g. a keyword the object renamed.
            if (dict.found("type"))
            {
                dict.fail("type", "unknown function object type '" + type + "'; types: "
                          + FunctionObject::Selection::wordList());
            }
            throw Error("-func " + name + ": neither an entry of controlDict's functions nor a"
                        " function object type; types: "
                        + FunctionObject::Selection::wordList());
        }
        if (amend) amend(dict);
        Entry e;
        e.type = type;
        try
        {
            e.object = FunctionObject::New(name, dict, context, name);
        }
        catch (const Error& err)
        {
            if (fs::exists(file)) throw;
            throw Error(std::string(err.what()) + " (" + name + " read its defaults: the case has"
                        " neither " + file.lexically_relative(context.caseDir).string()
                        + " nor an entry " + name + " in controlDict's functions)");
        }
        reportUnused(dict);
        entries_.push_back(std::move(e));
    }
}

void FunctionObjectList::add
(
    const std::string& name,
    const Dictionary& dict,
    const FunctionObject::Context& context
)
{
    Entry e;
    const std::string control =
        dict.getWord("writeControl", {"timeStep", "writeTime", "runTime"}, "writeTime");
    e.control = control == "timeStep" ? Control::timeStep
              : control == "runTime" ? Control::runTime : Control::writeTime;
    e.interval = dict.getOrDefault<double>("writeInterval", 1);
    if (!(e.interval > 0)
     || (e.control != Control::runTime && e.interval != std::floor(e.interval)))
    {
        dict.fail("writeInterval", e.control == Control::runTime
                  ? "expected a time > 0 [s]" : "expected a whole number >= 1");
    }
    e.multiples = multiplesPassed(std::stod(context.startTime), e.interval);
    e.object = FunctionObject::New(name, dict, context);
    e.type = dict.get<std::string>("type");
    reportUnused(dict);
    entries_.push_back(std::move(e));
}

bool FunctionObjectList::hasType(const std::string& type) const
{
    for (const Entry& e : entries_)
    {
        if (e.type == type) return true;
    }
    return false;
}

bool FunctionObjectList::due(Entry& e, long timeIndex, double t, bool written) const
{
    switch (e.control)
    {
        case Control::timeStep:
            return timeIndex % long(e.interval) == 0;
        case Control::writeTime:
            return written && ++e.writes % long(e.interval) == 0;
        case Control::runTime:
        {
            const long k = multiplesPassed(t, e.interval);
            if (k <= e.multiples) return false;
            e.multiples = k;
            return true;
        }
    }
    return false;
}

void FunctionObjectList::execute(const ParticleCloud& cloud, const RunTime& runTime)
{
    const bool written = runTime.writeTime();
    // Made for the first object due only: the name is formatted text, and
    // most steps run no object. At a written time the objects get the time
    // as postProcess reads it back, the value of the folder's name, as they
    // get the particles as written: an analysis that the last bit of a time
    // can move (a fit's grid search) then gives the same during the solve
    // and after it.
    std::optional<TimeInstant> at;
    for (Entry& e : entries_)
    {
        if (e.failed || !due(e, runTime.timeIndex(), runTime.value(), written)) continue;
        if (!at)
        {
            const std::string name = runTime.timeName();
            at = TimeInstant{written ? parseTimeName(name).value_or(runTime.value())
                                     : runTime.value(), name};
        }
        try
        {
            e.object->execute(cloud, *at, written);
        }
        catch (const std::exception& err)
        {
            e.failed = true;
            std::cout << "--> function object " << e.object->name() << " failed at time "
                      << at->name << ": " << err.what() << "\n    switched off; the run goes on\n";
        }
    }
}

void FunctionObjectList::executeAll(const ParticleCloud& cloud, const TimeInstant& t)
{
    for (Entry& e : entries_)
    {
        e.object->execute(cloud, t, true);
    }
}

void FunctionObjectList::end()
{
    std::string failures;
    for (Entry& e : entries_)
    {
        if (e.failed) continue;
        try
        {
            e.object->end();
        }
        catch (const std::exception& err)
        {
            failures += std::string(failures.empty() ? "" : "; ") + e.object->name() + ": "
                      + err.what();
        }
    }
    if (!failures.empty()) throw Error(failures);
}

void FunctionObjectList::check() const
{
    std::string failures;
    for (const Entry& e : entries_)
    {
        try
        {
            e.object->check();
            std::cout << e.object->name() << ": check passed\n";
        }
        catch (const std::exception& err)
        {
            failures += std::string(failures.empty() ? "" : "; ") + err.what();
        }
    }
    if (!failures.empty()) throw Error("-check: " + failures);
}

} // namespace sph
