/*---------------------------------------------------------------------------*\
Description
    Viscosity models: what sphSchemes' `viscosity` dictionary switches on in
    ExplicitForces, chosen by its `wallVelocity` word (one .cpp each):

        wall            Viscosity_Morris1997, the walls' own velocity
                        (WallVelocityViscosity.cpp; the default)
        extrapolated    Viscosity_Morris1997Walls, the velocity extrapolated
                        through wallPlanes (ExtrapolatedWallViscosity.cpp)

    Both read laplacianNormalisation (none | lattice). Entries and their
    meaning: Viscosity_Morris1997.hpp.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/selection/RunTimeSelection.hpp"
#include "sph/kernels/Kernel.hpp"

#include <memory>

namespace sph
{

class ExplicitForces;

//- What a viscosity model is built from besides its dictionary.
struct ViscosityContext
{
    scalar nu;              // kinematic viscosity, > 0
    scalar volume;          // particle volume m/rho0
    const Kernel& kernel;
    scalar l0;
};

class ViscosityModel
{
public:
    using Selection = RunTimeSelection<ViscosityModel, const Dictionary&, const ViscosityContext&>;

    //- The model of sphSchemes' viscosity dictionary (null: the default).
    static std::unique_ptr<ViscosityModel> New(const Dictionary* dict,
                                               const ViscosityContext& context);

    virtual ~ViscosityModel() = default;

    //- Switch the model's term on in forces.
    virtual void enable(ExplicitForces& forces) const = 0;

protected:
    //- lambda of laplacianNormalisation: 1 (none) or the lattice's.
    static scalar laplacianFactor(const Dictionary& dict, const ViscosityContext& context);
};

} // namespace sph
