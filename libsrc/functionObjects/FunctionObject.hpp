/*---------------------------------------------------------------------------*\
Description
    A function object: an analysis of the particles at chosen times, as
    OpenFOAM's. sphFoam runs the ones of controlDict's `functions { }`
    during the solve, on the particles in memory, so a long run needs no
    dense time folders for its statistics; `postProcess` (and
    `sphFoam -postProcess`) runs them on written time folders, and each
    post-processing utility is the same object run that way.

    Each object is one .cpp that registers itself under its type word and
    writes its tables to postProcessing/<name>/<startTime>/, name being
    its keyword in `functions` (or its type when run by -func).

Usage
    \verbatim
    // system/controlDict
    functions
    {
        ligamentCount                   // the name: postProcessing/ligamentCount/
        {
            type            ligamentCount;
            writeControl    writeTime;  // timeStep | writeTime | runTime (default writeTime)
            writeInterval   1;          // steps, written times or seconds (default 1)
            windowAngle     36;         // the object's own entries
        }
    }
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/dictionary/Dictionary.hpp"
#include "core/fields/ParticleCloud.hpp"
#include "core/io/WriteOptions.hpp"
#include "core/selection/RunTimeSelection.hpp"
#include "core/time/TimeName.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace sph
{

class ParticleAccounting;

class FunctionObject
{
public:
    //- What every object needs of the run that calls it.
    struct Context
    {
        std::filesystem::path caseDir;
        std::string startTime;              // folder name under postProcessing/<name>/
        std::string cloudName = "particles";
        WriteOptions fieldFormat;           // of fields written into time folders
        //- The solver's particle ledger during a solve that changes
        //  particles; null on written times.
        const ParticleAccounting* ledger = nullptr;
    };

    using Selection = RunTimeSelection<FunctionObject, const std::string&, const Dictionary&,
                                       const Context&>;

    //- The object of dict's `type`, or of type deflt when dict has none
    //  and deflt is not empty.
    static std::unique_ptr<FunctionObject>
    New(const std::string& name, const Dictionary& dict, const Context& context,
        const std::string& deflt = "");

    FunctionObject(std::string name, const Context& context);
    virtual ~FunctionObject() = default;

    FunctionObject(const FunctionObject&) = delete;
    FunctionObject& operator=(const FunctionObject&) = delete;

    const std::string& name() const { return name_; }

    //- The particles at time t. written: t's folder holds these particles
    //  (exactly in binary; ascii rounds them to writePrecision), and an
    //  object may add fields to it.
    virtual void execute(const ParticleCloud& cloud, const TimeInstant& t, bool written) = 0;

    //- After the last time: finish the tables, print a summary.
    virtual void end() {}

    //- Throws sph::Error saying what differs from the object's reference
    //  by more than its limits (postProcess -check); the default: the
    //  object has no reference to check.
    virtual void check() const;

protected:
    const Context& context() const { return context_; }
    const std::filesystem::path& caseDir() const { return context_.caseDir; }

private:
    std::string name_;
    Context context_;
};

} // namespace sph
