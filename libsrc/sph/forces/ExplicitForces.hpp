/*---------------------------------------------------------------------------*\
Description
    The explicit forces of a step, per unit mass: the pair terms
    (viscosity, surface tension) summed over the neighbours, and the
    particle term (gravity). Forces act on the fluid particles only; inflow
    and solid particles move by their prescribed velocities.

    The scene pays only for the terms it enables. The optional terms are a
    tuple of std::optional (Terms); accelerations() walks it once per call
    and instantiates the particle loop for exactly the present ones (a
    template on the kernel type and on the list of enabled terms, see
    ForceTerm.hpp). A disabled term is thus absent from the inner loop, not
    tested there, and with no pair term at all the neighbour loop is not
    run. The viscosity and surface-tension models (ViscosityModel.hpp,
    SurfaceTensionModel.hpp), chosen by their words, enable their terms
    with enable(); a new term is a new ForceTerm type added to Terms.
    enabledTerms() names the terms of that instantiation (the same
    dispatch), so a test can see that a disabled term is not in the loop.

    See docs/method.md, "4. The step's order" (where the forces enter the
    step, and why per rho0), and sections 6 to 9 for the terms.

Usage
    \verbatim
    sph::ExplicitForces forces(g, nu, m/rho0, h);    // viscosity on when nu > 0
    // with the options of sphSchemes' viscosity dictionary (may be null):
    sph::ExplicitForces forces(g, nu, m/rho0, kernel, l0, sphSchemes.findDict("viscosity"));
    forces.setSurfaceTension(settings, rho0, l0, kernel);    // SurfaceTensionSettings.hpp
    if (forces.needsAttractionWeights()) forces.setAttractionWeights(w.data());
    if (forces.needsSurfaceWeights()) forces.surfaceWeights(kernel, lists, nTargets, x, w.data());
    forces.accelerations(kernel, lists, nFluidTargets, x, u, acc);
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/dictionary/Dictionary.hpp"
#include "core/fields/ParticleCloud.hpp"
#include "core/primitives/types.hpp"
#include "sph/forces/Gravity.hpp"
#include "sph/forces/SurfaceTension_Kanaya.hpp"
#include "sph/forces/Viscosity_Morris1997.hpp"
#include "sph/kernels/Kernel.hpp"
#include "sph/neighbours/NeighbourList.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace sph
{

class ExplicitForces
{
public:
    ExplicitForces(const Vector3& g, scalar nu, scalar volume, scalar h);

    //- With the viscosity model of viscosityDict (sphSchemes' `viscosity`,
    //  ViscosityModel.hpp; null: the defaults); l0 the lattice spacing.
    ExplicitForces(const Vector3& g, scalar nu, scalar volume, const Kernel& kernel,
                   scalar l0, const Dictionary* viscosityDict);

    //- The laplacianNormalisation factor lambda on the cubic lattice.
    static scalar latticeLaplacianFactor(const Kernel& kernel, scalar l0, scalar volume);

    const Vector3& g() const { return gravity_.g(); }
    //- Gravity applied as scale*g() (Gravity::setScale).
    void setGravityScale(scalar scale) { gravity_.setScale(scale); }
    bool viscous() const
    {
        return term<Viscosity_Morris1997>() || term<Viscosity_Morris1997Walls>();
    }

    //- The optional terms, each enabled by a model.
    using Terms = std::tuple<std::optional<Viscosity_Morris1997>,
                             std::optional<Viscosity_Morris1997Walls>,
                             std::optional<SurfaceTension_Kanaya>,
                             std::optional<SurfaceTension_KanayaWetting>>;

    //- Switch a term on (replacing one of its type).
    template<class Term>
    void enable(Term term) { std::get<std::optional<Term>>(terms_).emplace(std::move(term)); }

    //- The enabled term of type Term, or nullptr.
    template<class Term>
    const Term* term() const
    {
        const auto& t = std::get<std::optional<Term>>(terms_);
        return t ? &*t : nullptr;
    }

    //- The surface weights (surfaceWeights()) are wanted, normalised by the
    //  colour gradient of weight 1 (surfaceGradient()).
    void enableSurfaceWeights(const Kernel& kernel, scalar l0);

    //- Surface tension on when s.enabled(), by its model
    //  (SurfaceTensionModel.hpp); off otherwise.
    void setSurfaceTension(const SurfaceTensionSettings& s, scalar rho0, scalar l0,
                           const Kernel& kernel);
    bool surfaceTension() const
    {
        return term<SurfaceTension_Kanaya>() || term<SurfaceTension_KanayaWetting>();
    }

    //- surfaceAttraction needs the surface weights of the targets (from
    //  surfaceWeights, before each accelerations()) in the attraction
    //  weights' array; the solids keep theirs and the ghosts' must be
    //  refreshed from their sources after every call.
    bool needsSurfaceWeights() const { return surfaceGradient_ > 0; }
    void surfaceWeights(const Kernel& kernel, const NeighbourList& lists,
                        std::size_t nTargets, const Vector3* x, scalar* w) const;
    //- A wetting factor needs a weight per point (1 liquid,
    //  SurfaceTension_KanayaWetting::solidWeight(wettingFactor) solid; real
    //  particles, then the ghosts), set after every neighbour-list build;
    //  the array must stay in place until the next.
    bool needsAttractionWeights() const { return term<SurfaceTension_KanayaWetting>(); }
    scalar wettingFactor() const
    {
        const auto* t = term<SurfaceTension_KanayaWetting>();
        return t ? t->wetting() : scalar(1);
    }
    void setAttractionWeights(const scalar* w);
    //- Those weights of the real particles w[0, n) from their kinds.
    void attractionWeights(const ParticleKind* kind, std::size_t n, scalar* w) const;

    //- |g| = |sum_b V gradW_ab| of a particle on the flat face of a cubic
    //  lattice of spacing l0 (V = l0^3).
    static scalar flatSurfaceGradient(const Kernel& kernel, scalar l0);

    //- typeName of each term the particle loop is instantiated with.
    std::vector<std::string> enabledTerms() const;

    //- acc[a] for the targets [0, nTargets) of lists; x and u include the
    //  periodic ghosts.
    void accelerations(const Kernel& kernel, const NeighbourList& lists,
                       std::size_t nTargets, const Vector3* x, const Vector3* u,
                       Vector3* acc) const;

private:
    Gravity gravity_;
    Terms terms_;
    scalar surfaceGradient_ = 0;    // |sum_b gradW_ab| of weight 1; 0: no surface weights

    //- fn(terms...) with exactly the enabled terms.
    template<class Fn>
    void withTerms(Fn&& fn) const;
};

} // namespace sph
