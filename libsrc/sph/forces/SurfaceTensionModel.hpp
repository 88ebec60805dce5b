/*---------------------------------------------------------------------------*\
Description
    Surface-tension models: what transportProperties' surfaceTensionModel
    word switches on in ExplicitForces (one .cpp each):

        attraction          the pairwise attraction between all liquid
                            particles (AttractionModel.cpp; the default)
        surfaceAttraction   the same pair force weighted by each particle's
                            surface weight (SurfaceAttractionModel.cpp)

    The entries (sigma, the coefficient, the wetting factor) are read by
    SurfaceTensionSettings; a model turns them into force terms and says
    which contact angle the lattice sums give.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/selection/RunTimeSelection.hpp"
#include "sph/forces/SurfaceTensionSettings.hpp"
#include "sph/kernels/Kernel.hpp"

#include <memory>
#include <string>

namespace sph
{

class ExplicitForces;

class SurfaceTensionModel
{
public:
    using Selection = RunTimeSelection<SurfaceTensionModel>;

    //- The model of that word; throws Error listing the valid ones.
    static std::unique_ptr<SurfaceTensionModel> named(const std::string& word);

    virtual ~SurfaceTensionModel() = default;

    //- Switch the model's terms on in forces for the settings s.
    virtual void enable(ExplicitForces& forces, const SurfaceTensionSettings& s, scalar rho0,
                        scalar l0, const Kernel& kernel) const = 0;

    //- Young-Dupre's cos(theta) on a wall of s.wetting from the lattice
    //  sums (SurfaceTensionSettings::youngDupreCosine).
    virtual scalar youngDupreCosine(const SurfaceTensionSettings& s) const = 0;
};

} // namespace sph
