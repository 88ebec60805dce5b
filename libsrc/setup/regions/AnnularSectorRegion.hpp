/*---------------------------------------------------------------------------*\
Description
    A sector of an annulus extruded along its axis: the tip of a rotating
    disk, the liquid film on it, the inflow band at the inner radius.
    Points x with, relative to centre, axial coordinate z = (x - c).axis in
    axialRange, distance r from the axis in radialRange and angle about the
    axis (from referenceDirection, right-handed) in angleRange. The polar
    lattice is the default (a disk and its film share their rings, and the
    sector is seamless under rotation by its angle span: docs/method.md,
    "18. Setting up the particles", "The lattices"); `lattice cubic;` or
    `lattice hcp;` use the global lattice instead.

Usage
    \verbatim
    disk
    {
        type                annularSector;
        kind                solid;
        centre              (0 0 0);            // point on the axis
        axis                (0 0 1);            // != 0
        radialRange         (0.031 0.035);      // 0 <= inner < outer [m]
        angleRange          (0 9);              // [deg], span in (0, 360]
        referenceDirection  (1 0 0);            // optional; angle 0, projected
                                                // normal to axis
        axialRange          (-0.0004 0);        // from centre along axis [m]
        velocity { type rigidRotation; axis (0 0 1); rpm 2500; }
    }
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "setup/regions/Region.hpp"

namespace sph
{

class AnnularSectorRegion : public Region
{
public:
    static constexpr const char* typeName = "annularSector";

    AnnularSectorRegion(const std::string& name, const Dictionary& dict);

    const char* type() const override { return typeName; }
    bool contains(const Vector3& x) const override;
    std::pair<Vector3, Vector3> bounds() const override;
    scalar volume() const override;
    std::optional<PolarExtent> polarExtent() const override { return extent_; }

protected:
    bool polarByDefault() const override { return true; }

private:
    PolarExtent extent_;
};

} // namespace sph
