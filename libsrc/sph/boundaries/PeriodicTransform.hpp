/*---------------------------------------------------------------------------*\
Description
    A periodic pair of sides and the rigid transform that carries one side
    onto the other.

    RigidTransform is x' = R x + t (a rotation followed by a translation),
    applied to points as R x + t and to vectors (velocities) as R v. The
    same type describes a translational pair (R = I, t = separationVector)
    and a rotational one (R a rotation by rotationAngle about rotationAxis
    through rotationCentre, t = c - R c), so every user of the
    periodic machinery (particle wrapping, ghost copies, an MPI halo) works
    on transforms and never on the kind of pair. For R = I the product R x
    is exact in floating point, so translational images are exact.

    A PeriodicPair has two sides, planes with inward normals:
        side A: dA(x) = nA . (x - pA) >= 0 inside,
        side B: dB(x) = nB . (x - pB) >= 0 inside,
    and `forward` carries a particle that left through side A (dA < 0) back
    in through side B; its inverse carries one that left through side B.
    A translational pair's side A is the `domain` box's face when the box
    matches the separation, and otherwise is centred on the start
    positions, snapped to l0/2 so that a restart wraps at the same planes.
    A rotational pair (the disk's sector, theta < 180 degrees) has side A
    at angle 0 along referenceDirection and side B at theta, and must be
    the only pair.

    See docs/method.md, "12. Periodic sides".

Usage
    constant/sphProperties:
    \verbatim
    periodic
    {
        streamwise                          // any name; several pairs allowed
        {
            transformType   translational;
            separationVector (0.01 0 0);    // side A + separationVector = side B
        }
    }
    \endverbatim
    or, the only pair:
    \verbatim
    periodic
    {
        sides
        {
            transformType       rotational;
            rotationAxis        (0 0 1);
            rotationCentre      (0 0 0);
            rotationAngle       9;          // [deg] in (0, 180), the sector angle
            referenceDirection  (1 0 0);    // optional: angle 0 (side A); default the
                                            // coordinate direction least aligned with the axis
        }
    }
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/dictionary/Dictionary.hpp"
#include "core/error/error.hpp"
#include "core/primitives/types.hpp"
#include "core/selection/RunTimeSelection.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace sph
{

using Matrix3 = Eigen::Matrix<scalar, 3, 3>;

struct RigidTransform
{
    Matrix3 R = Matrix3::Identity();
    Vector3 t = Vector3::Zero();

    Vector3 point(const Vector3& x) const { return R*x + t; }
    Vector3 vector(const Vector3& v) const { return R*v; }

    RigidTransform inverse() const
    {
        RigidTransform inv;
        inv.R = R.transpose();
        inv.t = -(inv.R*t);
        return inv;
    }

    //- This transform applied after `first`.
    RigidTransform after(const RigidTransform& first) const
    {
        RigidTransform c;
        c.R = R*first.R;
        c.t = R*first.t + t;
        return c;
    }

    static RigidTransform translation(const Vector3& separation);
    //- Rotation by angle [rad] about the unit axis through centre.
    static RigidTransform rotation(const Vector3& axis, const Vector3& centre, scalar angle);
};

//- A plane with its inward unit normal.
struct PeriodicSide
{
    Vector3 point = Vector3::Zero();
    Vector3 normal = Vector3::UnitX();

    //- Signed distance, positive inside.
    scalar distance(const Vector3& x) const { return normal.dot(x - point); }
};

struct PeriodicPair
{
    //- The pair types, chosen by transformType, one .cpp each
    //  (TranslationalPair.cpp, RotationalPair.cpp): a type fills the
    //  fields below from the pair's name, its dictionary, sphProperties,
    //  the start positions and l0, and adds no fields of its own (pairs are
    //  kept by value).
    using Selection = RunTimeSelection<PeriodicPair, const std::string&, const Dictionary&,
                                       const Dictionary&, const std::vector<Vector3>&, scalar>;

    virtual ~PeriodicPair() = default;

    std::string name;
    //- Rotational pair: sides are half-planes through the axis.
    bool rotational = false;
    Vector3 axis = Vector3::UnitZ();
    Vector3 centre = Vector3::Zero();
    scalar angle = 0;           // [rad]
    //- Where the pair's dictionary is, for errors found while running.
    SourceLocation where;

    //- Distance from the axis (rotational pairs).
    scalar radius(const Vector3& x) const
    {
        const Vector3 d = x - centre;
        return (d - d.dot(axis)*axis).norm();
    }

    PeriodicSide sideA;
    PeriodicSide sideB;
    //- Carries a particle that left through side A back in through side B.
    RigidTransform forward;
    //- The inverse of forward.
    RigidTransform backward;
};

//- The pairs of sphProperties' `periodic` dictionary (none if absent),
//  their planes placed as described above from the start positions.
//  Throws IOError on a zero separation or rotation axis, an angle outside
//  (0, 180) degrees, a rotational pair with other pairs, or an unknown
//  transformType.
std::vector<PeriodicPair> readPeriodicPairs
(
    const Dictionary& sphProperties,
    const std::vector<Vector3>& positions,
    scalar l0
);

//- The rotational pair of sphProperties' `periodic` dictionary (a sector
//  case's sides), if any: what the post-processors need, without positions
//  (a rotational pair's sides do not depend on them). The dictionary is
//  checked as readPeriodicPairs checks it.
std::optional<PeriodicPair> readRotationalPair(const Dictionary& sphProperties);

} // namespace sph
