#include "sph/boundaries/BoundaryModel.hpp"

#include "sph/boundaries/Inflow.hpp"
#include "sph/boundaries/PeriodicSides.hpp"
#include "sph/boundaries/Sink.hpp"
#include "sph/boundaries/SolidMotion.hpp"

namespace sph
{

BoundaryModels readBoundaries(const BoundaryContext& context)
{
    const Dictionary& props = context.sphProperties;
    BoundaryModels models;
    if (props.isDict("periodic"))
    {
        models.push_back(std::make_unique<PeriodicSides>(context));
    }
    models.push_back(SolidMotion::New(props));
    if (const Dictionary* inflow = props.findDict("inflow"))
    {
        models.push_back(Inflow::New(*inflow, context));
    }
    if (const Dictionary* sinks = props.findDict("sinks"))
    {
        for (const std::string& name : sinks->keys())
        {
            if (!sinks->isDict(name))
            {
                sinks->fail(name, "expected a sub-dictionary { type ...; }, types: "
                                  + Sink::Selection::wordList());
            }
            models.push_back(Sink::New(name, sinks->subDict(name)));
        }
    }
    return models;
}

} // namespace sph
