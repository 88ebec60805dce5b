/*---------------------------------------------------------------------------*\
Description
    Scans of the fluid neighbour lists made at a list build:
    findVisibleSolids() finds the wall particles some fluid or inflow
    particle sees (the others are never summed), warnThinWalls() warns once
    when a wall is thinner than the kernel support (the fluid may leak
    through), separateCoincident() parts fluid particles that sit on top of
    each other (no kernel gradient could).

    See docs/method.md, "11. Walls" and "14. Neighbour lists".
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/fields/ParticleCloud.hpp"
#include "sph/neighbours/NeighbourList.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sph
{

//- The fluid targets' lists and the points they index: the real particles,
//  then the periodic ghosts (each a copy of its source).
struct ListedParticles
{
    const NeighbourList& lists;
    const std::uint32_t* targets;       // the fluid targets first
    std::size_t nFluid;
    const Vector3* x;                   // real, then ghosts
    std::size_t nReal;
    const std::uint32_t* ghostSources;  // null without ghosts
    const ParticleKind* kind;           // of the real particles
    const label* origId;

    //- The real particle a listed point stands for.
    std::uint32_t source(std::uint32_t j) const
    {
        return j < nReal ? j : ghostSources[j - nReal];
    }
};

//- visible: the solids that the targets [0, nTargets) list (through a
//  ghost: its source); seen is scratch.
void findVisibleSolids(const ListedParticles& p, std::size_t nTargets,
                       const std::vector<std::uint32_t>& solids,
                       std::vector<unsigned char>& seen, std::vector<std::uint32_t>& visible);

//- Warns (standard error) when fluid particles see a wall thinner than the
//  support radius.
void warnThinWalls(const ListedParticles& p, scalar l0, scalar support);

//- Moves the later of two coincident fluid particles by 1e-3 l0 in x and
//  positions (the cloud's); flags is scratch. Returns how many moved.
std::size_t separateCoincident(const ListedParticles& p, scalar l0, Vector3* x,
                               Vector3* positions, std::vector<unsigned char>& flags);

} // namespace sph
