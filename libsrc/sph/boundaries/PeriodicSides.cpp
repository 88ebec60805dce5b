#include "sph/boundaries/PeriodicSides.hpp"

#include "core/primitives/vectorText.hpp"

namespace sph
{

PeriodicSides::PeriodicSides(const BoundaryContext& context)
:
    halo_
    (
        readPeriodicPairs(context.sphProperties, context.positions, context.l0),
        context.searchRadius
    )
{}


void PeriodicSides::report(std::ostream& os) const
{
    for (const PeriodicPair& p : halo_.pairs())
    {
        if (p.rotational)
        {
            os << "Periodic pair " << p.name << ": rotational, " << p.angle*180/pi << " deg about "
               << vectorText(p.axis) << " through " << vectorText(p.centre)
               << "; particles must stay " << halo_.minRadius() << " m from the axis\n";
        }
        else
        {
            os << "Periodic pair " << p.name << ": side A at " << vectorText(p.sideA.point)
               << ", separation " << vectorText(p.forward.t) << "\n";
        }
    }
}

} // namespace sph
