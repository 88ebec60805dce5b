/*---------------------------------------------------------------------------*\
Description
    The limits of the time step (docs/method.md, "15. Time-step limits"):
    travel, dt <= maxCo l0/v with v the fastest moving particle but never
    less than sqrt(|g| H) (H the particles' extent along g at the start);
    viscous diffusion, dt <= h^2/(8 nu); and the capillary wave of one
    spacing, dt <= f sqrt(rho0 l0^3/(2 pi gamma)), f the sphSolution
    capillaryTimeStepFactor (default 0.1, in (0, 1]; used only with surface
    tension).
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/dictionary/Dictionary.hpp"
#include "sph/case/CaseConstants.hpp"
#include "sph/kernels/Kernel.hpp"

#include <vector>

namespace sph
{

class TimeStepLimits
{
public:
    //- x: the start positions; sigma > 0 switches the capillary limit on.
    TimeStepLimits(const Dictionary& sphSolution, const CaseConstants& c, const Kernel& kernel,
                   const std::vector<Vector3>& x);

    //- The smallest limit for a fastest particle speed vMax.
    scalar wanted(scalar maxCo, scalar vMax) const;

    //- The capillary limit (infinity without surface tension).
    scalar capillary() const { return capillary_; }
    scalar capillaryFactor() const { return capillaryFactor_; }

private:
    scalar l0_;
    scalar velocityScale_;      // sqrt(|g| H)
    scalar viscous_;            // h^2/(8 nu), infinity when nu = 0
    scalar capillaryFactor_;
    scalar capillary_;
};

} // namespace sph
