#include "sph/boundaries/BoundaryModel.hpp"

#include "sph/boundaries/Inflow.hpp"
#include "sph/boundaries/PeriodicSides.hpp"
#include "sph/boundaries/Sink.hpp"
#include "sph/boundaries/SolidMotion.hpp"

#include "core/error/error.hpp"

namespace sph
{

namespace
{

std::vector<std::unique_ptr<BoundaryModel>> readBoundaries(const BoundaryContext& context)
{
    const Dictionary& props = context.sphProperties;
    std::vector<std::unique_ptr<BoundaryModel>> models;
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
        models.push_back(std::make_unique<Sinks>(*sinks));
    }
    return models;
}

} // namespace


BoundaryList::BoundaryList(const BoundaryContext& context)
:
    models_(readBoundaries(context))
{
    for (const std::unique_ptr<BoundaryModel>& b : models_)
    {
        if (PeriodicHalo* ghosts = b->ghosts())
        {
            if (halo_) throw Error("only one boundary model may make periodic copies");
            halo_ = ghosts;
        }
        if (const std::optional<ParticleKind> kind = b->moves())
        {
            const BoundaryModel*& mover = movers_[std::size_t(*kind)];
            if (mover) throw Error("two boundary models move the same kind of particle");
            mover = b.get();
        }
        if (b->changesParticles()) changers_.push_back(b.get());
    }
}


void BoundaryList::start(ParticleCloud& cloud) const
{
    std::vector<std::uint32_t> idx;
    for (const BoundaryModel* mover : movers_)
    {
        if (!mover) continue;
        idx.clear();
        for (std::size_t i = 0; i < cloud.size(); ++i)
        {
            if (cloud.kind[i] == *mover->moves()) idx.push_back(std::uint32_t(i));
        }
        mover->start(cloud.positions.data(), cloud.U.data(), idx.data(), idx.size());
    }
}


bool BoundaryList::move
(
    ParticleKind k,
    Vector3* x,
    Vector3* u,
    const std::uint32_t* idx,
    std::size_t n,
    scalar dt
) const
{
    const BoundaryModel* mover = movers_[std::size_t(k)];
    if (mover) mover->move(x, u, idx, n, dt);
    return mover;
}


ParticleChanges BoundaryList::changeParticles(ParticleCloud& cloud, scalar t)
{
    ParticleChanges changes;
    for (BoundaryModel* b : changers_)
    {
        b->changeParticles(cloud, t, changes);
    }
    return changes;
}

} // namespace sph
