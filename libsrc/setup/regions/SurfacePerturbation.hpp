/*---------------------------------------------------------------------------*\
Description
    A perturbation of a cylinder's radius along its axis, the seed of a
    capillary (Rayleigh-Plateau) instability:

        r(s) = R0 (1 + sum_n eps_n cos(2 pi n s/L + phi_n)),

    s being the distance along the axis from point1 and L the cylinder's
    length, so that every term is periodic on L (a jet periodic along its
    axis over the cylinder's length has no seam). R0 keeps the volume of
    the unperturbed cylinder exactly: the mean of r^2 over whole periods is
    R0^2 (1 + sum eps_n^2/2), so R0 = R/sqrt(1 + sum eps_n^2/2).

    type mode: one term, n = `waves` (whole wavelengths along L,
        wavelength L/n, wave number k = 2 pi n/L), eps = `amplitude`, phase
        `phase` [deg] (default 0: a bulge at point1).
    type random: every n = 1..`modes`, each with the same eps =
        amplitude sqrt(2/modes), so that the root mean square of r/R0 - 1
        is `amplitude`, and a random phase in [0, 2 pi). The phases come
        from a Mersenne twister (std::mt19937, whose sequence the standard
        fixes) seeded by `seed`, so a setup is reproducible on every
        platform. A white spectrum: the instability picks its wavelength.

    The radius must stay positive: sum_n |eps_n| < 1 (checked). The
    lattice resolves the shape by filling the points inside r(s), so
    amplitudes below about l0/R show only statistically in the particle
    count of each layer.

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
