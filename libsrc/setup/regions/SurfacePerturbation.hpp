/*---------------------------------------------------------------------------*\
Description
    A perturbation of a cylinder's radius along its axis, the seed of a
    capillary (Rayleigh-Plateau) instability:

        r(s) = R0 (1 + sum_n eps_n cos(2 pi n s/L + phi_n)),

    periodic on the cylinder's length L, at the volume of the unperturbed
    cylinder: one mode (`mode`) or every mode up to `modes` with random,
    reproducible phases (`random`).

    See docs/method.md, "18. Setting up the particles", "A perturbed
    cylinder" (R0, the amplitudes of `random`, the seed).

Usage
    In a cylinder region of system/particleSetupDict:
    \verbatim
    surfacePerturbation
    {
        type        mode;       // mode | random
        amplitude   0.05;       // eps (random: rms of r/R0 - 1)
        waves       4;          // mode: wavelengths along the length
        phase       0;          // mode, optional [deg]
        modes       40;         // random: n = 1..modes
        seed        1;          // random, optional
    }
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/selection/RunTimeSelection.hpp"

#include <memory>
#include <vector>

namespace sph
{

class SurfacePerturbation
{
public:
    struct Mode
    {
        int waves;              // n
        scalar amplitude;       // eps_n
        scalar phase;           // phi_n [rad]
    };

    //- The table of perturbation types (mode, random: one .cpp each);
    //  their constructors take the dictionary, the cylinder's
    //  volume-equivalent radius R and its length L.
    using Selection = RunTimeSelection<SurfacePerturbation, const Dictionary&, scalar, scalar>;

    //- The perturbation of a `surfacePerturbation` sub-dictionary. Throws
    //  IOError on a bad entry.
    static std::unique_ptr<SurfacePerturbation> New(const Dictionary& dict, scalar radius,
                                                    scalar length);

    virtual ~SurfacePerturbation() = default;

    //- r(s); s need not lie in [0, L].
    scalar radius(scalar s) const;

    //- The largest r(s) can reach, R0 (1 + sum |eps_n|).
    scalar maxRadius() const;

    //- R0, the radius the perturbation multiplies.
    scalar baseRadius() const { return baseRadius_; }

    const std::vector<Mode>& modes() const { return modes_; }

protected:
    //- The modes a type chose, checked (the radius stays positive; the
    //  amplitude's entry is blamed), and R0 from them.
    SurfacePerturbation(const Dictionary& dict, scalar radius, scalar length,
                        std::vector<Mode> modes);

private:
    std::vector<Mode> modes_;
    scalar length_;
    scalar baseRadius_;
};

} // namespace sph
