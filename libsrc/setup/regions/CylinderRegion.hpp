/*---------------------------------------------------------------------------*\
Description
    A solid circular cylinder from point1 to point2 (a jet, a column).
    Offers the polar lattice (rings about the axis from point1, layers from
    point1 along the axis); the global Cartesian lattice is the default.
    An optional surfacePerturbation (SurfacePerturbation.hpp) makes the
    radius vary along the axis, periodic on the length, at the volume of
    the unperturbed cylinder; it needs the cubic or hcp lattice.

Usage
    \verbatim
    jet
    {
        type    cylinder;
        kind    fluid;
        point1  (0 0 0);         // centre of one end
        point2  (0.01 0 0);      // centre of the other end, != point1
        radius  0.001;           // > 0 [m]
        lattice polar;           // optional: cubic | hcp | polar
        surfacePerturbation      // optional, not with the polar lattice
        {
            type        mode;    // mode | random
            amplitude   0.05;    // eps (random: rms of r/R0 - 1)
            waves       4;       // mode: wavelengths along the length
        }
    }
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "setup/regions/Region.hpp"
#include "setup/regions/SurfacePerturbation.hpp"

#include <optional>

namespace sph
{

class CylinderRegion : public Region
{
public:
    static constexpr const char* typeName = "cylinder";

    CylinderRegion(const std::string& name, const Dictionary& dict);

    const char* type() const override { return typeName; }
    bool contains(const Vector3& x) const override;
    std::pair<Vector3, Vector3> bounds() const override;
    scalar volume() const override;
    std::optional<PolarExtent> polarExtent() const override;

private:
    Vector3 point1_;
    Vector3 point2_;
    scalar radius_;
    Vector3 axis_;      // unit, point1 to point2
    scalar length_;
    std::unique_ptr<SurfacePerturbation> surface_;
};

} // namespace sph
