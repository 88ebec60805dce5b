#include "sph/forces/ExplicitForces.hpp"

#include "sph/forces/SurfaceTensionModel.hpp"
#include "sph/forces/ViscosityModel.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>
#include <tuple>
#include <type_traits>
#include <variant>

namespace sph
{

namespace
{

// A particle is a full surface particle from half the colour gradient of a
// flat face on (SurfaceTension_Kanaya.hpp, "Surface weights").
constexpr scalar surfaceWeightScale = 0.5;

template<class T, class K>
inline void addPair(Vector3& sum, const T& term, const K& kernel, const PairData& p)
{
    if constexpr (T::pairwise) sum += term.pair(kernel, p);
}

template<class T>
inline void addParticle(Vector3& sum, const T& term, std::size_t a,
                        const Vector3& x, const Vector3& u)
{
    if constexpr (!T::pairwise) sum += term.particle(a, x, u);
}

//- The particle loop for one kernel type and one set of enabled terms.
template<class K, class... Terms>
void forceLoop(const K& kernel, const NeighbourList& lists, std::size_t nTargets,
               const Vector3* x, const Vector3* u, Vector3* acc, const Terms&... terms)
{
    constexpr bool anyPair = (Terms::pairwise || ... || false);
    const scalar support2 = kernel.support()*kernel.support();

    #pragma omp parallel for schedule(dynamic, 128)
    for (std::size_t t = 0; t < nTargets; ++t)
    {
        const std::uint32_t a = lists.target(t);
        Vector3 sum = Vector3::Zero();
        (addParticle(sum, terms, a, x[a], u[a]), ...);
        if constexpr (anyPair)
        {
            PairData p;
            p.a = a;
            p.ua = u[a];
            p.xa = x[a];
            const Vector3 xa = x[a];
            for (const std::uint32_t* b = lists.begin(t); b != lists.end(t); ++b)
            {
                p.xab = xa - x[*b];
                p.r2 = p.xab.squaredNorm();
                if (p.r2 >= support2) continue;
                p.b = *b;
                p.r = std::sqrt(p.r2);
                p.ub = u[*b];
                (addPair(sum, terms, kernel, p), ...);
            }
        }
        acc[a] = sum;
    }
}

//- Call fn(terms...) with the present ones of the optional terms, so that
//  one instantiation exists per combination and none tests at run time.
template<class Fn, class... Chosen>
void withEnabled(Fn&& fn, const std::tuple<const Chosen&...>& chosen)
{
    std::apply(fn, chosen);
}

template<class Fn, class... Chosen, class T, class... Rest>
void withEnabled(Fn&& fn, const std::tuple<const Chosen&...>& chosen,
                 const std::optional<T>& next, const std::optional<Rest>&... rest)
{
    if (next)
    {
        withEnabled(fn, std::tuple_cat(chosen, std::tuple<const T&>(*next)), rest...);
    }
    else
    {
        withEnabled(fn, chosen, rest...);
    }
}

} // namespace


template<class Fn>
void ExplicitForces::withTerms(Fn&& fn) const
{
    std::apply
    (
        [&](const auto&... optionalTerms)
        {
            withEnabled([&](const auto&... terms) { fn(gravity_, terms...); },
                        std::tuple<>(), optionalTerms...);
        },
        terms_
    );
}


ExplicitForces::ExplicitForces(const Vector3& g, scalar nu, scalar volume, scalar h)
:
    gravity_(g)
{
    if (nu > 0)
    {
        enable(Viscosity_Morris1997(nu, volume, h));
    }
}


ExplicitForces::ExplicitForces
(
    const Vector3& g,
    scalar nu,
    scalar volume,
    const Kernel& kernel,
    scalar l0,
    const Dictionary* dict
)
:
    gravity_(g)
{
    if (nu > 0)
    {
        ViscosityModel::New(dict, {nu, volume, kernel, l0})->enable(*this);
    }
    else if (dict)
    {
        // The options of a switched-off term are not typos.
        for (const char* key : {"wallVelocity", "laplacianNormalisation", "betaMax", "wallPlanes"})
        {
            dict->findEntry(key);
        }
    }
}


scalar ExplicitForces::latticeLaplacianFactor(const Kernel& kernel, scalar l0, scalar volume)
{
    return std::visit([&](const auto& k)
    {
        const scalar eta2 = Viscosity_Morris1997::eta2(k.h());
        const int n = int(std::ceil(k.support()/l0)) + 1;
        scalar sum = 0;
        for (int i = -n; i <= n; ++i)
        {
            for (int j = -n; j <= n; ++j)
            {
                for (int m = -n; m <= n; ++m)
                {
                    if (i == 0 && j == 0 && m == 0) continue;
                    const scalar r2 = (i*i + j*j + m*m)*l0*l0;
                    sum += k.F(std::sqrt(r2))*r2*r2/(r2 + eta2);
                }
            }
        }
        // 2 V sum F r^2 x^2/(r^2 + eta^2) should be 2, and sum x^2 = sum r^2/3.
        return -3/(volume*sum);
    }, kernel);
}


void ExplicitForces::accelerations
(
    const Kernel& kernel,
    const NeighbourList& lists,
    std::size_t nTargets,
    const Vector3* x,
    const Vector3* u,
    Vector3* acc
) const
{
    std::visit([&](const auto& k)
    {
        withTerms([&](const auto&... terms)
        {
            forceLoop(k, lists, nTargets, x, u, acc, terms...);
        });
    }, kernel);
}


void ExplicitForces::setSurfaceTension
(
    const SurfaceTensionSettings& s,
    scalar rho0,
    scalar l0,
    const Kernel& kernel
)
{
    std::get<std::optional<SurfaceTension_Kanaya>>(terms_).reset();
    std::get<std::optional<SurfaceTension_KanayaWetting>>(terms_).reset();
    surfaceGradient_ = 0;
    if (s.enabled())
    {
        SurfaceTensionModel::named(s.model)->enable(*this, s, rho0, l0, kernel);
    }
}


void ExplicitForces::enableSurfaceWeights(const Kernel& kernel, scalar l0)
{
    // |sum_b gradW_ab| at weight 1 (the colour gradient over V).
    surfaceGradient_ = surfaceWeightScale*flatSurfaceGradient(kernel, l0)/(l0*l0*l0);
}


scalar ExplicitForces::flatSurfaceGradient(const Kernel& kernel, scalar l0)
{
    return std::visit([&](const auto& k)
    {
        const int n = int(std::ceil(k.support()/l0)) + 1;
        Vector3 g = Vector3::Zero();
        for (int i = -n; i <= n; ++i)
        {
            for (int j = -n; j <= n; ++j)
            {
                for (int m = -n; m <= 0; ++m)
                {
                    const Vector3 xab = -l0*Vector3(i, j, m);
                    g += k.gradW(xab, xab.norm());
                }
            }
        }
        return l0*l0*l0*g.norm();
    }, kernel);
}


void ExplicitForces::surfaceWeights
(
    const Kernel& kernel,
    const NeighbourList& lists,
    std::size_t nTargets,
    const Vector3* x,
    scalar* w
) const
{
    const scalar scale = 1/surfaceGradient_;
    std::visit([&](const auto& k)
    {
        const scalar support2 = k.support()*k.support();
        #pragma omp parallel for schedule(dynamic, 128)
        for (std::size_t t = 0; t < nTargets; ++t)
        {
            const std::uint32_t a = lists.target(t);
            const scalar* xs = x->data();
            const scalar xa0 = xs[3*a], xa1 = xs[3*a + 1], xa2 = xs[3*a + 2];
            const std::uint32_t* nb = lists.begin(t);
            const std::ptrdiff_t len = lists.end(t) - nb;
            scalar gX = 0, gY = 0, gZ = 0;
            #pragma omp simd reduction(+:gX, gY, gZ)
            for (std::ptrdiff_t i = 0; i < len; ++i)
            {
                // Clamped to the support, where the gradient is 0, rather
                // than skipped, and in scalars: the loop vectorises
                // (DensityCorrector.cpp).
                const std::size_t j = 3*std::size_t(nb[i]);
                const scalar d0 = xa0 - xs[j], d1 = xa1 - xs[j + 1], d2 = xa2 - xs[j + 2];
                const scalar F = k.F(std::sqrt(std::min(d0*d0 + d1*d1 + d2*d2, support2)));
                gX += F*d0;
                gY += F*d1;
                gZ += F*d2;
            }
            const Vector3 g(gX, gY, gZ);
            w[a] = std::min(scale*g.norm(), scalar(1));
        }
    }, kernel);
}


void ExplicitForces::setAttractionWeights(const scalar* w)
{
    auto& t = std::get<std::optional<SurfaceTension_KanayaWetting>>(terms_);
    if (t) t->setWeights(w);
}


void ExplicitForces::attractionWeights(const ParticleKind* kind, std::size_t n, scalar* w) const
{
    const scalar solid = SurfaceTension_KanayaWetting::solidWeight(wettingFactor());
    for (std::size_t i = 0; i < n; ++i)
    {
        w[i] = kind[i] == ParticleKind::solid ? solid : scalar(1);
    }
}


std::vector<std::string> ExplicitForces::enabledTerms() const
{
    std::vector<std::string> names;
    withTerms([&](const auto&... terms)
    {
        (names.push_back(std::decay_t<decltype(terms)>::typeName), ...);
    });
    return names;
}

} // namespace sph
