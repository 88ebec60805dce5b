/*---------------------------------------------------------------------------*\
Description
    The density corrector of the method (paper eq. 1): the summation
    density at the tentative positions and the velocity correction

        v_cr,a = -C sum_b m ( e_a/rho_a^2 + e_b/rho_b^2 ) gradW_ab,
        e = rho* - rho0  (or max(rho* - rho0, 0), see freeSurface),

    returned as the displacement dr = v_cr dt (displacement()); the solver
    adds dr to the position and dr/dt to the velocity.

    C dt = kappa rho0^2/(m^2 G) from the dimensionless relaxation kappa in
    (0, 1] and G, the stiffest Fourier mode of the linearised correction on
    the cubic lattice (latticeStiffestMode): kappa = 1 removes that mode in
    one correction and every other mode decays monotonically. (Why G and
    not the single-particle estimate S = latticeGradientSum: the latter
    amplifies the stiffest mode above kappa = 0.48.)

    freeSurface (FreeSurfaceTreatment.hpp): compressionOnly (the default)
    corrects compression only, so that the deficit of surface particles
    does not pull them inwards; full keeps the signed error, for confined
    flows. Wall particles always
    enter as compression only: walls push and never pull. The optional
    tensileCorrection gives every pair a short-range repulsion against
    pairing, P_a + P_b -> P_a + P_b + (s0/rho0) (W(r_ab)/W(dq h))^4. Mass:
    m = rho0/latticeKernelSum, so that the set-up lattice has the
    summation density rho0 exactly.

    See docs/method.md, "3. The velocity correction" (the derivation of C,
    the free surface, the walls, the reported error), "2. Summation density
    and the particle mass" and "5. The tensile correction".

Usage
    system/sphSolution:
    \verbatim
    nCorrectors         5;                  // corrections per step
    relaxation          0.5;                // kappa, in (0, 1]
    densityTolerance    0;                  // stop early when max error < tol (0: off)
    initialCorrectors   20;                 // position-only corrections of a set-up state
    tensileCorrection                       // optional, off when absent
    {
        strength        0.1;                // s0: a density error of 10 % at r = distance
        distance        0.2;                // dq/h
    }
    freeSurface         compressionOnly;    // compressionOnly | full
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/dictionary/Dictionary.hpp"
#include "core/primitives/types.hpp"
#include "sph/kernels/Kernel.hpp"
#include "sph/neighbours/NeighbourList.hpp"
#include "sph/pressure/FreeSurfaceTreatment.hpp"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <memory>

namespace sph
{

//- S = sum_b |gradW_ab|^2 over a full cubic lattice of spacing l0 around a
//  particle a on the lattice (a itself excluded).
scalar latticeGradientSum(const Kernel& kernel, scalar l0);

//- sum_b W_ab over the same lattice, a included (close to 1/l0^3).
scalar latticeKernelSum(const Kernel& kernel, scalar l0);

//- G = max over wave vectors k of |sum_b gradW_ab sin(k . x_ab)|^2 on the
//  same lattice (searched on a grid of the Brillouin zone).
scalar latticeStiffestMode(const Kernel& kernel, scalar l0);

class DensityCorrector
{
public:
    DensityCorrector(const Dictionary& sphSolution, const Kernel& kernel,
                     scalar l0, scalar rho0);

    int nCorrectors() const { return nCorrectors_; }
    //- Corrections of the set-up state before the first step (SphSolver::relaxInitialState).
    int initialCorrectors() const { return initialCorrectors_; }
    //- The tensileCorrection strength s0 (0: off) and distance dq/h.
    scalar tensileStrength() const { return tensileStrength_; }
    scalar tensileDistance() const { return tensileDistance_; }
    scalar relaxation() const { return kappa_; }
    scalar densityTolerance() const { return tolerance_; }
    //- The free-surface treatment (FreeSurfaceTreatment.hpp).
    const FreeSurfaceTreatment& freeSurface() const { return *freeSurface_; }
    //- Whether the fluid's error is clipped to compression.
    bool compressionOnly() const { return compressionOnly_; }
    scalar mass() const { return mass_; }
    scalar rho0() const { return rho0_; }
    //- G of latticeStiffestMode.
    scalar stiffestMode() const { return G_; }
    //- C dt = kappa rho0^2/(m^2 G) [m^2].
    scalar displacementFactor() const { return K_; }
    //- The constant C of eq. 1 for a step dt [m^2/s].
    scalar C(scalar dt) const { return K_/dt; }

    //- rho[a] = m (W(0) + sum_b W_ab) for the targets [t0, t1) of lists.
    void density(const Kernel& kernel, const NeighbourList& lists,
                 std::size_t t0, std::size_t t1,
                 const Vector3* x, scalar* rho) const;

    //- The corrector's pressure-like term P = e/rho^2 from rho for the
    //  targets [t0, t1); compressionOnly forces e >= 0.
    void pressureTerm(const NeighbourList& lists, std::size_t t0, std::size_t t1,
                      bool compressionOnly, const scalar* rho, scalar* P) const;

    //- Max and mean relative density error |rho - rho0|/rho0 (compression
    //  only, e >= 0, under compressionOnly) of the particles targets[0, n);
    //  a NaN counts as an infinite error.
    std::pair<scalar, scalar> densityErrors(const scalar* rho, const std::uint32_t* targets,
                                            std::size_t n) const;

    //- dr[a] = -s K m sum_b (P_a + P_b) gradW_ab for the targets [t0, t1),
    //  s = scale in (0, 1] (see SphSolver: steps that change length).
    void displacement(const Kernel& kernel, const NeighbourList& lists,
                      std::size_t t0, std::size_t t1,
                      const Vector3* x, const scalar* P, Vector3* dr,
                      scalar scale = 1) const;

private:
    int nCorrectors_;
    int initialCorrectors_;
    scalar tensileStrength_ = 0;
    scalar tensileDistance_ = 0;
    scalar tensileS0_ = 0;
    scalar kappa_;
    scalar tolerance_;
    std::shared_ptr<const FreeSurfaceTreatment> freeSurface_;
    bool compressionOnly_;
    scalar rho0_;
    scalar mass_;
    scalar G_;
    scalar K_;
};

} // namespace sph
