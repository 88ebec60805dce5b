/*---------------------------------------------------------------------------*\
Description
    Particle packing (relaxation) of a box region before the run, in the
    style of SPHinXsys' particle relaxation: the region's particles move,
    every other particle (walls, other regions) stays fixed, first towards
    a minimum of the kernel energy E = sum_a sum_b W(r_ab), confined to the
    box and through the periodic sides (free faces get their missing
    support as an integral), then towards a uniform summation density with
    the solver's mass (the corrector's own displacement, positions only).
    The result reports the residuals and the state reached. The particle
    count never changes.

    See docs/method.md, "19. Packing and settling" (the energy and why,
    the step, the confinement, the density iterations), and
    docs/userGuide.md, "particleSetup", for the entries.

Usage
    In a box region of system/particleSetupDict (the kernel and hRatio of
    system/sphSchemes are used):
    \verbatim
    water
    {
        type            box;
        kind            fluid;
        perturbation    0.2;            // start off the lattice's saddle
        min (0 0 0); max (0.1 0.015 0.1);
        packing
        {
            iterations      2000;       // at most (default 1000)
            tolerance       1e-4;       // largest displacement per iteration, in l0 (default 1e-4)
            relaxation      0.5;        // gamma lambda_max, in (0, 1] (default 0.5)
            maxStep         0.05;       // per iteration, in l0 (default 0.05)
            freeSurface     (zMax);     // faces with nothing beyond (xMin ... zMax; default none)
            logInterval     100;        // iterations between logged residuals (default 100)
            densityIterations 6000;     // at most (default 1000; 0: none)
            densityTolerance 1e-6;      // largest |rho/rho0 - 1| (default 1e-4)
        }
    }
    \endverbatim

    \verbatim
    sph::ParticlePacking packing(kernel, l0, rho0, periodicPairs);
    sph::PackingResult r = packing.pack(positions, moving, lo, hi, controls);
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/primitives/types.hpp"
#include "sph/boundaries/PeriodicHalo.hpp"
#include "sph/kernels/Kernel.hpp"
#include "sph/neighbours/NeighbourList.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace sph
{

class Dictionary;

//- The entries of a region's `packing` sub-dictionary.
struct PackingControls
{
    int iterations = 1000;
    scalar tolerance = 1e-4;
    scalar relaxation = 0.5;
    scalar maxStep = 0.05;
    //- Free faces of the box, indexed 2*axis + (0: min, 1: max).
    std::array<bool, 6> freeSurface {};
    int logInterval = 100;
    int densityIterations = 1000;
    scalar densityTolerance = 1e-4;

    //- Read and check the entries; errors at the entry.
    static PackingControls read(const Dictionary& packingDict);
};

struct PackingResult
{
    std::size_t particles = 0;
    int iterations = 0;
    bool converged = false;
    //- (iteration, residual) every logInterval iterations, the first and the last.
    std::vector<std::pair<int, scalar>> history;
    scalar residual = 0;            // largest displacement of the last iteration [l0]

    //- The density iterations: (iteration, largest |rho/rho0 - 1|).
    int densityIterations = 0;
    bool densityConverged = false;
    std::vector<std::pair<int, scalar>> densityHistory;
    scalar densityError = 0;

    //- Summation density of the packed particles with a full support.
    std::size_t fullSupport = 0;
    scalar meanDensity = 0;         // mean rho/rho0
    scalar minDensity = 0;
    scalar maxDensity = 0;
    scalar rmsDensityError = 0;     // rms of rho/rho0 - 1

    //- Nearest-neighbour distance of the packed particles [l0].
    scalar minNearest = 0;
    scalar meanNearest = 0;
    scalar maxNearest = 0;

    std::size_t outside = 0;        // packed particles outside the box
};

class ParticlePacking
{
public:
    //- kernel with h = hRatio l0; pairs: the periodic sides (may be empty).
    ParticlePacking(const Kernel& kernel, scalar l0, scalar rho0,
                    std::vector<PeriodicPair> pairs);

    //- gamma l0^2: the displacement per unit f of an iteration at
    //  relaxation 1 [m^2].
    scalar stepFactor() const { return step_; }

    //- Move x[moving[i]] to a packing inside the box [lo, hi]; every other
    //  point of x stays where it is.
    PackingResult pack(std::vector<Vector3>& x, const std::vector<std::uint32_t>& moving,
                       const Vector3& lo, const Vector3& hi,
                       const PackingControls& controls);

private:
    Kernel kernel_;
    scalar l0_;
    scalar rho0_;
    scalar kernelSum_;          // of the cubic lattice: the target kernel sum
    scalar mass_;
    scalar step_;
    scalar densityStep_;        // c = n0/G of the density iterations [m^5]
    PeriodicHalo halo_;
    NeighbourList lists_;

    //- Beyond a free face at depth d, per unit number density: the push
    //  Phi(d) = 2 pi int_d^R s W(s) ds and the kernel sum Psi(d) =
    //  int_d^R Phi(s) ds, tabulated on [0, support].
    std::vector<scalar> surfaceTable_;
    std::vector<scalar> volumeTable_;
    scalar surfaceDelta_;

    // Working arrays (members that only grow).
    std::vector<Vector3> points_;
    std::vector<std::uint32_t> targets_;     // packed first, then the fixed ones
    std::size_t nMoving_ = 0;
    std::vector<Vector3> dr_;
    std::vector<scalar> error_;

    scalar interpolate(const std::vector<scalar>& table, scalar depth) const;
    void rebuild(std::size_t nReal);
    //- Apply dr_ (each limited to maxStep) to the packed particles, wrap
    //  them through the periodic sides and clamp them into the box;
    //  returns the largest displacement made [m].
    scalar move(std::size_t nReal, const Vector3& lo, const Vector3& hi, scalar maxStep);
    //- One density iteration; returns the largest |rho/rho0 - 1| before it.
    template<class K>
    scalar equaliseDensity(const K& kernel, std::size_t nReal, const Vector3& lo,
                           const Vector3& hi, const PackingControls& controls);
    //- One iteration: displacements of the packed particles, applied;
    //  returns the largest, in l0.
    template<class K>
    scalar iterate(const K& kernel, std::size_t nReal, const Vector3& lo, const Vector3& hi,
                   const PackingControls& controls);
    template<class K>
    void measure(const K& kernel, const Vector3& lo, const Vector3& hi,
                 const PackingControls& controls, PackingResult& result) const;
};

} // namespace sph
