/*---------------------------------------------------------------------------*\
Description
    The candidate points a region is filled with, one particle per volume
    l0^3 whatever the lattice:

        cubic   origin + (i+0.5, j+0.5, k+0.5) l0, one lattice for all regions
        hcp     hexagonal close packing, nearest distance 2^(1/6) l0
        polar   rings about an axis, for bodies of revolution: seamless
                under rotation by the sector's angle span

    See docs/method.md, "18. Setting up the particles", "The lattices" (the
    hcp geometry, the polar rings and why they have no seam at a periodic
    side).

Usage
    In system/particleSetupDict (global), or inside a region (override):
    \verbatim
    lattice        cubic;        // cubic | hcp; in a region also polar
                                 // (annularSector, cylinder)
    latticeOrigin  (0 0 0);      // anchor of the cubic and hcp lattices
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/primitives/types.hpp"

#include <functional>
#include <string>
#include <vector>

namespace sph
{

enum class LatticeType
{
    cubic,
    hcp,
    polar
};

//- "cubic", "hcp", "polar".
const char* latticeName(LatticeType type);
//- Inverse of latticeName; throws sph::Error listing the valid names.
LatticeType latticeFromName(const std::string& name);

//- Nearest-neighbour distance of the hcp lattice with volume l0^3 per point.
scalar hcpNearestDistance(scalar l0);

//- Points of the cubic or hcp lattice (anchored at origin, spacing l0)
//  inside the box [lo, hi] for which accept(x) is true, in a fixed order.
std::vector<Vector3> cartesianLatticePoints
(
    LatticeType type,
    const Vector3& origin,
    scalar l0,
    const Vector3& lo,
    const Vector3& hi,
    const std::function<bool(const Vector3&)>& accept
);

//- An annular sector of a body of revolution, in the frame of its axis.
struct PolarExtent
{
    Vector3 centre;          // on the axis; layers are counted from here
    Vector3 axis;            // unit
    Vector3 reference;       // unit, normal to axis: angle 0
    scalar rMin;
    scalar rMax;
    scalar angleStart;       // [rad] about axis from reference
    scalar angleSpan;        // [rad], in (0, 2 pi]
    scalar axialMin;         // along axis from centre [m]
    scalar axialMax;
};

//- Points of the polar lattice of spacing l0 that fill the extent.
std::vector<Vector3> polarLatticePoints(const PolarExtent& extent, scalar l0);

//- A unit vector normal to the (unit) axis: the coordinate direction least
//  aligned with it, projected. The default angle reference.
Vector3 normalTo(const Vector3& axis);

} // namespace sph
