// particleAccounting: the particle ledger of a case with inflow and sinks
// (sph/boundaries/ParticleAccounting.hpp), one row per time in
//     postProcessing/<name>/<t0>/particleAccounting.dat
//         Time created removed present fluid solid inflow imbalance
//         massPresent massCreated massRemoved creationRate
// creationRate is created per second since the case's start. During a
// solve the ledger is the solver's (sphFoam runs this object at every
// write time unless controlDict lists one); on written times it is each
// folder's uniform/particleAccounting.

#include "core/error/error.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "sph/boundaries/ParticleAccounting.hpp"

#include <sstream>

namespace fs = std::filesystem;

namespace sph
{
namespace functionObjects
{

class ParticleAccounting final : public FunctionObject
{
public:
    static constexpr const char* typeName = "particleAccounting";

    ParticleAccounting(const std::string& name, const Dictionary&, const Context& context)
    :
        FunctionObject(name, context),
        dat_(caseDir(), name, context.startTime, "particleAccounting.dat",
             {"Time", "created", "removed", "present", "fluid", "solid", "inflow",
              "imbalance", "massPresent", "massCreated", "massRemoved", "creationRate"},
             8, PostProcessingFile::Writing::rowByRow)
    {}

    void execute(const ParticleCloud& cloud, const TimeInstant& t, bool) override
    {
        const sph::ParticleAccounting ledger = context().ledger
            ? *context().ledger
            : sph::ParticleAccounting::read(caseDir()/t.name, cloud);
        if (rows_++ == 0)
        {
            std::ostringstream initial;
            initial << "initial " << ledger.initial() << " particles at time "
                    << ledger.startTime() << ", mass per particle " << ledger.mass() << " kg";
            dat_.comment("Particle accounting: initial + created - removed - present"
                         " = imbalance (0)");
            dat_.comment(initial.str());
        }
        const double elapsed = t.value - ledger.startTime();
        const double m = ledger.mass();
        dat_.row({t.value, double(ledger.created()), double(ledger.removed()),
                  double(cloud.size()), double(cloud.count(ParticleKind::fluid)),
                  double(cloud.count(ParticleKind::solid)),
                  double(cloud.count(ParticleKind::inflow)), double(ledger.imbalance(cloud)),
                  m*double(cloud.size()), m*double(ledger.created()),
                  m*double(ledger.removed()),
                  elapsed > 0 ? double(ledger.created())/elapsed : 0.0});
    }

    void end() override
    {
        dat_.close();
    }

private:
    PostProcessingFile dat_;
    long rows_ = 0;
};

const FunctionObject::Selection::Add<ParticleAccounting> addParticleAccounting;

} // namespace functionObjects
} // namespace sph
