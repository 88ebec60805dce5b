#include "sph/neighbours/NeighbourList.hpp"

#include "core/error/error.hpp"

#include <omp.h>

#include <algorithm>
#include <sstream>

namespace sph
{

namespace
{

// Lists come out nearly sorted (cells are visited in row-major order and
// points are sorted by cell), so insertion sort is close to linear here.
void insertionSort(std::uint32_t* first, std::uint32_t* last)
{
    for (std::uint32_t* i = first + (first != last); i < last; ++i)
    {
        const std::uint32_t v = *i;
        std::uint32_t* j = i;
        while (j != first && *(j - 1) > v)
        {
            *j = *(j - 1);
            --j;
        }
        *j = v;
    }
}

// Write to out the points of [first, last) closer than sqrt(r2) to x,
// except `self`; returns the end of what was written. Every candidate is
// stored and the end advances only for a hit: about a quarter of the
// candidates are hits, so a branch on the test would be mispredicted
// often. out must have room for last - first entries.
inline std::uint32_t* scan(const scalar* xs, const std::uint32_t* first,
                           const std::uint32_t* last, const scalar* x,
                           std::uint32_t self, scalar r2, std::uint32_t* out)
{
    for (const std::uint32_t* p = first; p != last; ++p)
    {
        const std::uint32_t j = *p;
        const scalar* y = xs + 3*std::size_t(j);
        const scalar d0 = y[0] - x[0];
        const scalar d1 = y[1] - x[1];
        const scalar d2 = y[2] - x[2];
        *out = j;
        out += (d0*d0 + d1*d1 + d2*d2 < r2) & (j != self);
    }
    return out;
}

// Cells are radius/reach wide and the search covers (2 reach + 1)^3 of
// them: with reach 2 a box of (5/2)^3 = 15.6 radius^3 instead of the 27 of
// radius-wide cells, so 0.58 times the distance tests, in 25 runs instead
// of 9. Measured on a lattice at support 2.6 l0: 1.36 times faster.
constexpr std::int64_t reach = 2;
constexpr std::size_t nSearchCells = (2*reach + 1)*(2*reach + 1)*(2*reach + 1);

} // namespace

scalar NeighbourList::readSkin(const Dictionary& sphSchemes)
{
    const Dictionary* search = sphSchemes.findDict("neighbourSearch");
    const scalar skin = search ? search->getOrDefault<double>("skin", 0.1) : 0.1;
    if (!(skin > 0 && skin < 1))
    {
        search->fail("skin", "the skin, a fraction of the support radius, must lie in (0, 1)");
    }
    return skin;
}


NeighbourList::NeighbourList(scalar skinFraction)
:
    skinFraction_(skinFraction)
{
    if (!(skinFraction >= 0))
    {
        std::ostringstream msg;
        msg << "neighbour search: skin " << skinFraction << " must be >= 0";
        throw Error(msg.str());
    }
}

scalar NeighbourList::cellSize(scalar support) const
{
    return support*(1 + skinFraction_)/reach;
}

void NeighbourList::sortOrder(const std::vector<Vector3>& positions,
                              scalar cellSize, std::vector<std::size_t>& order)
{
    // The grid of the last build is not needed any more: after the caller
    // permutes the particles it builds again.
    grid_.build(positions.data(), positions.size(), cellSize);
    const std::vector<std::uint32_t>& sorted = grid_.sorted();
    order.resize(sorted.size());
    std::copy(sorted.begin(), sorted.end(), order.begin());
}

void NeighbourList::build(const Vector3* points, std::size_t nPoints,
                          const std::uint32_t* targets, std::size_t nTargets,
                          scalar support)
{
    if (!(support > 0))
    {
        std::ostringstream msg;
        msg << "neighbour search: support radius " << support << " must be > 0";
        throw Error(msg.str());
    }
    support_ = support;
    radius_ = support*(1 + skinFraction_);
    built_.assign(points, points + nPoints);
    grid_.build(points, nPoints, cellSize(support));
    search(grid_, points, targets, nTargets);
}

void NeighbourList::buildOnGridOf(const NeighbourList& other, const Vector3* points,
                                  const std::uint32_t* targets, std::size_t nTargets)
{
    support_ = other.support_;
    radius_ = other.radius_;
    // valid() follows the other lists, built from the same points.
    built_.clear();
    search(other.grid_, points, targets, nTargets);
}

void NeighbourList::search(const CellGrid& grid, const Vector3* points,
                           const std::uint32_t* targets, std::size_t nTargets)
{
    nTargets_ = nTargets;
    ++nBuilds_;
    targets_.assign(targets, targets + nTargets);
    offsets_.resize(nTargets + 1);
    offsets_[0] = 0;

    const std::size_t maxThreads = std::size_t(omp_get_max_threads());
    if (threadLists_.size() < maxThreads)
    {
        threadLists_.resize(maxThreads);
    }

    const scalar r2 = radius_*radius_;
    const std::array<std::int64_t, 3>& dims = grid.dims();
    std::size_t nThreads = 1;

    #pragma omp parallel if(nTargets >= CellGrid::minParallelPoints)
    {
        const std::size_t tid = std::size_t(omp_get_thread_num());
        #pragma omp single
        nThreads = std::size_t(omp_get_num_threads());
        // The implicit barrier of `single` publishes nThreads.

        const std::size_t tBegin = nTargets*tid/nThreads;
        const std::size_t tEnd = nTargets*(tid + 1)/nThreads;
        // The buffer only grows; `used` is its filled part.
        std::vector<std::uint32_t>& buffer = threadLists_[tid];
        std::size_t used = 0;
        const auto room = [&](std::size_t candidates)
        {
            if (buffer.size() < used + candidates) buffer.resize(2*(used + candidates));
            return buffer.data() + used;
        };
        const scalar* xs = points->data();

        for (std::size_t t = tBegin; t < tEnd; ++t)
        {
            const std::uint32_t self = targets[t];
            const Vector3& x = points[self];
            const std::array<std::int64_t, 3> c = grid.cellOf(x);
            const std::size_t start = used;

            if (!grid.hashed())
            {
                // Rows along x are contiguous: one run per (y, z) row.
                const std::int64_t x0 = std::max<std::int64_t>(c[0] - reach, 0);
                const std::int64_t x1 = std::min<std::int64_t>(c[0] + reach, dims[0] - 1);
                const std::int64_t z0 = std::max<std::int64_t>(c[2] - reach, 0);
                const std::int64_t z1 = std::min<std::int64_t>(c[2] + reach, dims[2] - 1);
                const std::int64_t y0 = std::max<std::int64_t>(c[1] - reach, 0);
                const std::int64_t y1 = std::min<std::int64_t>(c[1] + reach, dims[1] - 1);
                for (std::int64_t z = z0; z <= z1; ++z)
                {
                    for (std::int64_t y = y0; y <= y1; ++y)
                    {
                        const std::uint32_t* first = grid.bucketBegin(grid.bucket({{x0, y, z}}));
                        const std::uint32_t* last = grid.bucketEnd(grid.bucket({{x1, y, z}}));
                        std::uint32_t* out = room(std::size_t(last - first));
                        used = std::size_t(scan(xs, first, last, x.data(), self, r2, out)
                                           - buffer.data());
                    }
                }
            }
            else
            {
                // Cells may share a bucket: visit each bucket once.
                std::array<std::size_t, nSearchCells> buckets;
                std::size_t nb = 0;
                for (std::int64_t dz = -reach; dz <= reach; ++dz)
                {
                    for (std::int64_t dy = -reach; dy <= reach; ++dy)
                    {
                        for (std::int64_t dx = -reach; dx <= reach; ++dx)
                        {
                            buckets[nb++] =
                                grid.bucket({{c[0] + dx, c[1] + dy, c[2] + dz}});
                        }
                    }
                }
                std::sort(buckets.begin(), buckets.end());
                const auto last = std::unique(buckets.begin(), buckets.end());
                for (auto b = buckets.begin(); b != last; ++b)
                {
                    std::uint32_t* out =
                        room(std::size_t(grid.bucketEnd(*b) - grid.bucketBegin(*b)));
                    used = std::size_t(scan(xs, grid.bucketBegin(*b), grid.bucketEnd(*b),
                                            x.data(), self, r2, out)
                                       - buffer.data());
                }
            }

            insertionSort(buffer.data() + start, buffer.data() + used);
            offsets_[t + 1] = used - start;
        }

        #pragma omp barrier
        #pragma omp single
        {
            for (std::size_t t = 0; t < nTargets; ++t)
            {
                offsets_[t + 1] += offsets_[t];
            }
            // Grows only: resize within capacity does not allocate.
            neighbours_.resize(offsets_[nTargets]);
        }

        std::copy(buffer.begin(), buffer.begin() + std::ptrdiff_t(used),
                  neighbours_.begin() + std::ptrdiff_t(offsets_[tBegin]));
    }
}

bool NeighbourList::valid(const Vector3* points, std::size_t nPoints) const
{
    if (nBuilds_ == 0 || nPoints != built_.size())
    {
        return false;
    }
    const scalar limit = 0.5*support_*skinFraction_;
    const scalar limit2 = limit*limit;
    const std::int64_t n = std::int64_t(nPoints);
    bool moved = false;

    #pragma omp parallel for if(nPoints >= CellGrid::minParallelPoints) reduction(||: moved)
    for (std::int64_t i = 0; i < n; ++i)
    {
        // Written so that a NaN displacement counts as moved.
        if (!((points[i] - built_[i]).squaredNorm() <= limit2))
        {
            moved = true;
        }
    }
    return !moved;
}

} // namespace sph
