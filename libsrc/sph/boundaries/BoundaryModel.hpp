/*---------------------------------------------------------------------------*\
Description
    The base of everything at a boundary of the fluid that the solver's step
    consults: the walls' motion, the inflow buffer, the sinks, the periodic
    sides. The solver holds a list of them and knows none by name; each
    model overrides only the hooks it needs, and a scene pays for a hook
    only when some model in its list uses it:

        moves()/start()/move()  the particles of one kind this model moves on
                                a prescribed path in the predictor, instead of
                                x += u dt (walls, the inflow buffer)
        changeParticles()       after a step: create, convert or remove
                                particles (inflow, sinks)
        ghosts()                the periodic copies beyond the sides
        report()                a line or two for the solver's setup report

    BoundaryList builds the list from constant/sphProperties: each of its
    boundary dictionaries (periodic, solidMotion, inflow, sinks) is a family
    of models chosen by its type word (RunTimeSelection), so a new kind of
    wall motion, inflow or sink is one new file. It hands each hook to the
    models that use it.

    See docs/method.md, "11. Walls", "12. Periodic sides" and "13. Inflow
    and sinks".
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/dictionary/Dictionary.hpp"
#include "core/fields/ParticleCloud.hpp"
#include "core/selection/RunTimeSelection.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <vector>

namespace sph
{

class PeriodicHalo;
struct PeriodicPair;

//- What the boundary models' constructors may need besides their
//  dictionary.
struct BoundaryContext
{
    const Dictionary& sphProperties;
    //- The start positions (periodic sides are placed from them).
    const std::vector<Vector3>& positions;
    scalar l0;
    scalar rho0;
    //- The neighbour search radius: how far the periodic copies reach.
    scalar searchRadius;
    //- The rotational periodic pair, if any (CaseConstants::sector).
    const PeriodicPair* sector = nullptr;
};

//- What changeParticles() did.
struct ParticleChanges
{
    std::size_t created = 0;        // inflow particles made
    std::size_t removed = 0;        // fluid particles taken out by sinks
    std::size_t converted = 0;      // inflow particles become fluid
};

class BoundaryModel
{
public:
    virtual ~BoundaryModel() = default;

    //- The kind of particle this model moves in the predictor, if any.
    virtual std::optional<ParticleKind> moves() const { return std::nullopt; }

    //- The velocities of the moved particles idx[0..n) at the start.
    virtual void start(const Vector3* /*x*/, Vector3* /*u*/, const std::uint32_t* /*idx*/,
                       std::size_t /*n*/) const
    {}

    //- Move particles idx[0..n) (of the kind moves() names) by dt.
    virtual void move(Vector3* /*x*/, Vector3* /*u*/, const std::uint32_t* /*idx*/,
                      std::size_t /*n*/, scalar /*dt*/) const
    {}

    //- Whether changeParticles() can ever change the cloud.
    virtual bool changesParticles() const { return false; }

    //- After a step that ended at time t; adds what it did to changes.
    virtual void changeParticles(ParticleCloud& /*cloud*/, scalar /*t*/,
                                 ParticleChanges& /*changes*/)
    {}

    //- The periodic copies this model keeps, if any.
    virtual PeriodicHalo* ghosts() { return nullptr; }

    //- For the solver's setup report: what the model does, one line each.
    virtual void report(std::ostream& os) const = 0;
};

class BoundaryList
{
public:
    //- The models of constant/sphProperties, in the order their changes
    //  apply: periodic sides, wall motion (ownVelocity when absent),
    //  inflow, sinks. Throws Error when two make ghosts or move one kind.
    explicit BoundaryList(const BoundaryContext& context);

    const std::vector<std::unique_ptr<BoundaryModel>>& models() const { return models_; }

    //- The periodic copies, or nullptr.
    PeriodicHalo* ghosts() { return halo_; }

    //- Whether some model creates or removes particles.
    bool changesParticles() const { return !changers_.empty(); }

    //- Sets the start velocities of every moved kind (start()).
    void start(ParticleCloud& cloud) const;

    //- Moves idx[0..n) of kind k on their model's path; false when no
    //  model moves that kind.
    bool move(ParticleKind k, Vector3* x, Vector3* u, const std::uint32_t* idx,
              std::size_t n, scalar dt) const;

    ParticleChanges changeParticles(ParticleCloud& cloud, scalar t);

private:
    std::vector<std::unique_ptr<BoundaryModel>> models_;
    PeriodicHalo* halo_ = nullptr;
    std::array<const BoundaryModel*, 3> movers_{};      // by ParticleKind
    std::vector<BoundaryModel*> changers_;
};

} // namespace sph
