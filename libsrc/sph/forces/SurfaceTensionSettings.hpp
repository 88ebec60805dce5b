/*---------------------------------------------------------------------------*\
Description
    The surface-tension entries of constant/transportProperties, read and
    checked. The model is chosen by the surfaceTensionModel word
    (SurfaceTensionModel.hpp, one .cpp each); two exist, both the
    attraction of SurfaceTension_Kanaya.hpp:

    - attraction (default): the paper's, between every pair of liquid
      particles (docs/method.md, "8. Surface tension: the pairwise
      attraction");
    - surfaceAttraction: the same pair force weighted by how much of a
      surface each particle is, so that the liquid's interior carries no
      cohesive pressure (docs/method.md, "9. The surface-layer variant").

    c (surfaceTensionCoefficient) is calibrated for each model on a free
    droplet (calibrateSurfaceTension); continuumCoefficient is the
    attraction's continuum estimate, the first guess for both. The wetting
    factor scales the liquid-solid pairs (docs/method.md, "10. Wetting").

Usage
    constant/transportProperties:
    \verbatim
    sigma               [1 0 -2 0 0 0 0] 0.0728;   // gamma [N/m]; 0 (default): off
    surfaceTensionModel attraction;     // optional: attraction | surfaceAttraction
    #include            "surfaceTensionCalibration" // surfaceTensionCoefficient c
    wettingFactor       1;              // optional, in [0, 3]
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/dictionary/Dictionary.hpp"
#include "core/primitives/types.hpp"
#include "sph/kernels/Kernel.hpp"

#include <string>

namespace sph
{

struct SurfaceTensionSettings
{
    scalar sigma = 0;           // gamma [N/m]; 0: off
    std::string model = "attraction";   // the SurfaceTensionModel's word
    scalar coefficient = 0;     // c = C_A l0^2
    scalar wetting = 1;         // wettingFactor

    //- The largest wetting factor accepted: the range measured
    //  (docs/surfaceTension.md, "Wetting").
    static constexpr scalar maxWetting = 3;

    bool enabled() const { return sigma > 0; }

    //- c of the continuum estimate of SurfaceTension_Kanaya.hpp, 120/(31 pi).
    static scalar continuumCoefficient();

    //- The work of adhesion of two cubic half-lattices of spacing l0 in
    //  contact, every pair pulling with SurfaceTension_Kanaya's force, over
    //  c gamma: the pair potential summed per l0^2 of the plane (1.33; the
    //  continuum integral gives 2 (31 pi/120) = 1.62).
    static scalar latticeAdhesion();

    //- Young-Dupre's cos(theta) on a wall of this wetting factor from the
    //  lattice sums (SurfaceTension_Kanaya.hpp, "Wetting"): 2 w - 1 under
    //  attraction, latticeAdhesion() c w - 1 under surfaceAttraction (with c
    //  calibrated on gamma). 1 or more: complete wetting.
    scalar youngDupreCosine() const;

    //- From transportProperties; with sigma > 0 surfaceTensionCoefficient
    //  is required and the kernel support must reach 2 l0 (the error is
    //  at sphSchemes' hRatio).
    static SurfaceTensionSettings read(const Dictionary& transportProperties,
                                       const Dictionary& sphSchemes,
                                       const Kernel& kernel, scalar l0);

    //- transportProperties' surfaceTensionModel word (checked against the
    //  models' table; default attraction).
    static std::string readModel(const Dictionary& transportProperties);
};

} // namespace sph
