/*---------------------------------------------------------------------------*\
Description
    Verlet neighbour lists from a cell-linked list, reused while valid.

    build() finds, for each target particle, every point closer than
    support*(1 + skinFraction) (real particles first, then the periodic
    ghost copies the caller appends). The lists are in CSR form, each
    ordered by neighbour index so that the pair loops read neighbour data
    in memory order.

    The lists stay usable while no point has moved more than
    support*skinFraction/2 since the build; valid() checks this, and the
    solver rebuilds when it fails. Ghost points must be appended in the
    same order at every step (a changed number of points makes valid()
    false).

    sortOrder() gives the order of the particles by the search's own cells
    (cellSize(); row-major, x fastest, as CellGrid), in which the lists of
    the real particles come out sorted and only the periodic ghosts are
    left to sort in.

    build() runs OpenMP threads over the targets, each filling its own
    buffer for a contiguous block of targets, then copies the blocks into
    place; every buffer is a member and only grows, so steady-state builds
    do not allocate. The lists do not depend on the number of threads.

    See docs/method.md, "14. Neighbour lists" (the validity argument, and
    why row-major rather than Morton order).

Usage
    system/sphSchemes (read by the solver, which passes skin here):
    \verbatim
    neighbourSearch
    {
        skin    0.1;    // fraction of the support radius
    }
    \endverbatim

    \verbatim
    sph::NeighbourList lists(skin);
    lists.sortOrder(cloud.positions, lists.cellSize(support), order);
    cloud.permute(order);
    lists.build(points.data(), points.size(), targets.data(), targets.size(), support);
    ...
    if (!lists.valid(points.data(), points.size())) lists.build(...);
    for (std::size_t t = 0; t < lists.nTargets(); ++t)
        for (const std::uint32_t* b = lists.begin(t); b != lists.end(t); ++b) ...
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/dictionary/Dictionary.hpp"
#include "core/primitives/types.hpp"
#include "sph/neighbours/CellGrid.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sph
{

class NeighbourList
{
public:
    //- skinFraction >= 0 (throws sph::Error otherwise).
    explicit NeighbourList(scalar skinFraction = 0.1);

    //- sphSchemes' neighbourSearch skin (default 0.1), checked to lie in (0, 1).
    static scalar readSkin(const Dictionary& sphSchemes);

    scalar skinFraction() const { return skinFraction_; }
    //- Support radius of the last build.
    scalar support() const { return support_; }
    //- Search radius of the last build: support*(1 + skinFraction).
    scalar radius() const { return radius_; }

    //- The width of the search's cells for a support radius: a build on
    //  points sorted by these cells lists the neighbours nearly in order.
    scalar cellSize(scalar support) const;

    //- Order of the particles by cell of size cellSize (row-major, see
    //  above): fills `order` (new i = old order[i]) for cloud.permute(order).
    void sortOrder(const std::vector<Vector3>& positions, scalar cellSize,
                   std::vector<std::size_t>& order);

    //- Build the lists of targets[0..nTargets) against all points
    //  [0, nPoints), search radius support*(1 + skinFraction). Remembers the
    //  points for valid().
    void build(const Vector3* points, std::size_t nPoints,
               const std::uint32_t* targets, std::size_t nTargets,
               scalar support);

    //- Build the lists of targets against the points and on the cell grid
    //  of other's last build (the same points, the same support): a second
    //  set of targets costs no second binning.
    void buildOnGridOf(const NeighbourList& other, const Vector3* points,
                       const std::uint32_t* targets, std::size_t nTargets);

    //- True while no point moved more than support*skinFraction/2 since
    //  build() (and the number of points is unchanged): then every pair
    //  closer than support is in the lists.
    bool valid(const Vector3* points, std::size_t nPoints) const;

    std::size_t nTargets() const { return nTargets_; }
    //- Point index of target t.
    std::uint32_t target(std::size_t t) const { return targets_[t]; }

    //- Neighbours of target t (an index into targets), without the target
    //  itself, increasing.
    const std::uint32_t* begin(std::size_t t) const
    {
        return neighbours_.data() + offsets_[t];
    }
    const std::uint32_t* end(std::size_t t) const
    {
        return neighbours_.data() + offsets_[t + 1];
    }

    //- Total length of the lists (each pair counted once per target).
    std::size_t nPairs() const { return offsets_.back(); }
    //- Number of build() calls so far.
    std::size_t nBuilds() const { return nBuilds_; }

private:
    scalar skinFraction_;
    scalar support_ = 0;
    scalar radius_ = 0;
    std::size_t nTargets_ = 0;
    std::size_t nBuilds_ = 0;

    CellGrid grid_;
    std::vector<std::uint32_t> targets_;
    // Points as of the last build, for valid().
    std::vector<Vector3> built_;
    std::vector<std::size_t> offsets_ {0};
    std::vector<std::uint32_t> neighbours_;
    // One list buffer per thread, kept to avoid reallocation.
    std::vector<std::vector<std::uint32_t>> threadLists_;

    void search(const CellGrid& grid, const Vector3* points,
                const std::uint32_t* targets, std::size_t nTargets);
};

} // namespace sph
