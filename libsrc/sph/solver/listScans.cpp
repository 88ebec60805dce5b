#include "sph/solver/listScans.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace sph
{

void findVisibleSolids
(
    const ListedParticles& p,
    std::size_t nTargets,
    const std::vector<std::uint32_t>& solids,
    std::vector<unsigned char>& seen,
    std::vector<std::uint32_t>& visible
)
{
    seen.assign(p.nReal, 0);
    #pragma omp parallel for schedule(static)
    for (std::size_t t = 0; t < nTargets; ++t)
    {
        for (const std::uint32_t* b = p.lists.begin(t); b != p.lists.end(t); ++b)
        {
            const std::uint32_t j = p.source(*b);
            if (p.kind[j] == ParticleKind::solid)
            {
                #pragma omp atomic write
                seen[j] = 1;
            }
        }
    }
    visible.clear();
    for (const std::uint32_t s : solids)
    {
        if (seen[s]) visible.push_back(s);
    }
}


void warnThinWalls(const ListedParticles& p, scalar l0, scalar support)
{
    // A fluid particle at a wall needs wall particles as deep into the wall
    // as its support reaches, or the wall's back side leaves a density
    // deficit that lets the fluid in. Along the wall normal seen from a
    // (the mean direction to its solid neighbours within the support), the
    // deepest listed solid neighbour of a full wall lies less than one
    // spacing short of the support radius; deeper than that the next layer
    // is outside anyway. The depth looks into the skin too: at h = l0 the
    // second layer lies exactly on the support radius.
    const scalar support2 = support*support;
    std::size_t thin = 0;
    scalar worstDepth = support;
    std::size_t worst = 0;
    for (std::size_t t = 0; t < p.nFluid; ++t)
    {
        const std::uint32_t a = p.targets[t];
        Vector3 normal = Vector3::Zero();
        int nSolid = 0;
        for (const std::uint32_t* b = p.lists.begin(t); b != p.lists.end(t); ++b)
        {
            const std::uint32_t j = p.source(*b);
            const Vector3 d = p.x[*b] - p.x[a];
            if (p.kind[j] == ParticleKind::solid && d.squaredNorm() < support2)
            {
                normal += d;
                ++nSolid;
            }
        }
        if (nSolid < 3 || !(normal.squaredNorm() > 0)) continue;
        normal.normalize();
        scalar depth = 0;
        for (const std::uint32_t* b = p.lists.begin(t); b != p.lists.end(t); ++b)
        {
            const std::uint32_t j = p.source(*b);
            if (p.kind[j] == ParticleKind::solid)
            {
                depth = std::max(depth, (p.x[*b] - p.x[a]).dot(normal));
            }
        }
        if (depth + 0.95*l0 < support)
        {
            ++thin;
            if (depth < worstDepth) { worstDepth = depth; worst = a; }
        }
    }
    if (thin)
    {
        const Vector3& x = p.x[worst];
        std::cerr << "Warning: " << thin << " fluid particle(s) see a wall thinner than the"
                     " kernel support; e.g. origId " << p.origId[worst] << " at ("
                  << x.x() << " " << x.y() << " " << x.z() << "): wall particles only "
                  << worstDepth/l0 << " l0 deep along the wall normal, support "
                  << support/l0 << " l0. Add wall layers (the support is 2 hRatio l0)"
                     " or the fluid may leak through.\n";
    }
}


std::size_t separateCoincident
(
    const ListedParticles& p,
    scalar l0,
    Vector3* x,
    Vector3* positions,
    std::vector<unsigned char>& flags
)
{
    // Two particles at the same place see no kernel gradient between them
    // (gradW vanishes at r = 0), so no correction can ever part them: they
    // would move as one particle of twice the mass. Of such a pair the one
    // later in the list steps aside by 1e-3 l0, in a direction fixed by its
    // origId (reproducible at any thread count); the corrections then push
    // the pair apart. Only fluid moves; the test per pair is one compare.
    const scalar tiny2 = (1e-6*l0)*(1e-6*l0);
    const std::size_t n = p.nReal;
    flags.assign(p.nFluid, 0);
    std::size_t moved = 0;
    #pragma omp parallel for schedule(static) reduction(+:moved)
    for (std::size_t t = 0; t < p.nFluid; ++t)
    {
        const std::uint32_t a = p.targets[t];
        for (const std::uint32_t* b = p.lists.begin(t); b != p.lists.end(t); ++b)
        {
            if (*b < a && *b < n && (x[a] - x[*b]).squaredNorm() < tiny2)
            {
                flags[t] = 1;
                ++moved;
                break;
            }
        }
    }
    for (std::size_t t = 0; moved && t < p.nFluid; ++t)
    {
        if (!flags[t]) continue;
        const std::uint32_t a = p.targets[t];
        const scalar phi = 2.399963*scalar(p.origId[a]);     // golden angle
        const Vector3 dir = Vector3(std::cos(phi), std::sin(phi), 0.5).normalized();
        x[a] += (1e-3*l0)*dir;
        positions[a] = x[a];
    }
    if (moved)
    {
        std::cerr << "Warning: " << moved << " fluid particle(s) coincided with another;"
                     " moved by 1e-3 l0 so that the corrections can separate them\n";
    }
    return moved;
}

} // namespace sph
