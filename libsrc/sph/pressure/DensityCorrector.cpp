#include "sph/pressure/DensityCorrector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace sph
{

namespace
{

//- Sum of f(xab) over the cubic lattice points b != a within the support.
template<class K, class Fn>
void forLatticeNeighbours(const K& kernel, scalar l0, Fn&& fn)
{
    const int n = int(std::ceil(kernel.support()/l0)) + 1;
    for (int i = -n; i <= n; ++i)
    {
        for (int j = -n; j <= n; ++j)
        {
            for (int k = -n; k <= n; ++k)
            {
                if (i == 0 && j == 0 && k == 0) continue;
                fn(Vector3(i*l0, j*l0, k*l0));
            }
        }
    }
}

// The pair loops read coordinates through the flat array of the points
// (Vector3 is three packed scalars) and reduce into scalars, so that
// `omp simd` turns each list into vector gathers; a quarter of each list
// lies in the skin, beyond the support, where the kernel is 0: the
// distance is clamped there instead of skipped, so no branch is left in
// the loop. Targets go to the threads in dynamic chunks: lists differ in
// length (a film and its drops, the fluid beside a wall), and a static
// split left one thread waiting (docs/benchmarks.md, "The vectorised
// loops"). Each target's sum is its own, so the results do not depend on
// the split.
template<class K>
void densityLoop(const K& kernel, const NeighbourList& lists,
                 std::size_t t0, std::size_t t1, scalar m,
                 const Vector3* x, scalar* rho)
{
    const scalar w0 = kernel.W(0);
    const scalar support2 = kernel.support()*kernel.support();
    const scalar* xs = x->data();
    #pragma omp parallel for schedule(dynamic, 128)
    for (std::size_t t = t0; t < t1; ++t)
    {
        const std::uint32_t a = lists.target(t);
        const scalar xa0 = xs[3*a], xa1 = xs[3*a + 1], xa2 = xs[3*a + 2];
        const std::uint32_t* nb = lists.begin(t);
        const std::ptrdiff_t len = lists.end(t) - nb;
        scalar sum = 0;
        #pragma omp simd reduction(+:sum)
        for (std::ptrdiff_t k = 0; k < len; ++k)
        {
            const std::size_t j = 3*std::size_t(nb[k]);
            const scalar d0 = xa0 - xs[j], d1 = xa1 - xs[j + 1], d2 = xa2 - xs[j + 2];
            sum += kernel.W(std::sqrt(std::min(d0*d0 + d1*d1 + d2*d2, support2)));
        }
        rho[a] = m*(w0 + sum);
    }
}

//- With Tensile, each pair also carries the repulsion s(r) = s0 (W(r)/W(dq))^4
//  (see DensityCorrector.hpp); without it that term is not in the loop.
template<bool Tensile, class K>
void displacementLoop(const K& kernel, const NeighbourList& lists,
                      std::size_t t0, std::size_t t1, scalar Km,
                      scalar s0, scalar invWdq,
                      const Vector3* x, const scalar* P, Vector3* dr)
{
    const scalar support2 = kernel.support()*kernel.support();
    const scalar* xs = x->data();
    #pragma omp parallel for schedule(dynamic, 128)
    for (std::size_t t = t0; t < t1; ++t)
    {
        const std::uint32_t a = lists.target(t);
        const scalar xa0 = xs[3*a], xa1 = xs[3*a + 1], xa2 = xs[3*a + 2];
        const scalar Pa = P[a];
        const std::uint32_t* nb = lists.begin(t);
        const std::ptrdiff_t len = lists.end(t) - nb;
        scalar sumX = 0, sumY = 0, sumZ = 0;
        #pragma omp simd reduction(+:sumX, sumY, sumZ)
        for (std::ptrdiff_t k = 0; k < len; ++k)
        {
            const std::uint32_t b = nb[k];
            const std::size_t j = 3*std::size_t(b);
            const scalar d0 = xa0 - xs[j], d1 = xa1 - xs[j + 1], d2 = xa2 - xs[j + 2];
            const scalar r = std::sqrt(std::min(d0*d0 + d1*d1 + d2*d2, support2));
            scalar Pab = Pa + P[b];
            if constexpr (Tensile)
            {
                const scalar w = kernel.W(r)*invWdq;
                Pab += s0*(w*w)*(w*w);
            }
            const scalar f = Pab*kernel.F(r);
            sumX += f*d0;
            sumY += f*d1;
            sumZ += f*d2;
        }
        dr[a] = -Km*Vector3(sumX, sumY, sumZ);
    }
}

} // namespace


scalar latticeGradientSum(const Kernel& kernel, scalar l0)
{
    return std::visit([&](const auto& k)
    {
        scalar S = 0;
        forLatticeNeighbours(k, l0, [&](const Vector3& xab)
        {
            S += k.gradW(xab, xab.norm()).squaredNorm();
        });
        return S;
    }, kernel);
}


scalar latticeStiffestMode(const Kernel& kernel, scalar l0)
{
    return std::visit([&](const auto& k)
    {
        std::vector<std::pair<Vector3, Vector3>> pairs;     // x_ab, gradW_ab
        forLatticeNeighbours(k, l0, [&](const Vector3& xab)
        {
            const Vector3 g = k.gradW(xab, xab.norm());
            if (g.squaredNorm() > 0) pairs.emplace_back(xab, g);
        });
        // The cubic lattice's symmetry: kx >= ky >= kz >= 0 covers every
        // wave vector of the zone [-pi/l0, pi/l0]^3.
        const int n = 24;
        scalar G = 0;
        for (int a = 0; a <= n; ++a)
            for (int b = 0; b <= a; ++b)
                for (int c = 0; c <= b; ++c)
                {
                    const Vector3 wave = (pi/(n*l0))*Vector3(a, b, c);
                    Vector3 g = Vector3::Zero();
                    for (const auto& [xab, gradW] : pairs)
                    {
                        g += std::sin(wave.dot(xab))*gradW;
                    }
                    G = std::max(G, g.squaredNorm());
                }
        return G;
    }, kernel);
}


scalar latticeKernelSum(const Kernel& kernel, scalar l0)
{
    return std::visit([&](const auto& k)
    {
        scalar sum = k.W(0);
        forLatticeNeighbours(k, l0, [&](const Vector3& xab) { sum += k.W(xab.norm()); });
        return sum;
    }, kernel);
}


DensityCorrector::DensityCorrector
(
    const Dictionary& sphSolution,
    const Kernel& kernel,
    scalar l0,
    scalar rho0
)
:
    nCorrectors_(sphSolution.getOrDefault<int>("nCorrectors", 5)),
    initialCorrectors_(sphSolution.getOrDefault<int>("initialCorrectors", 20)),
    kappa_(sphSolution.getOrDefault<double>("relaxation", 0.5)),
    tolerance_(sphSolution.getOrDefault<double>("densityTolerance", 0)),
    freeSurface_(FreeSurfaceTreatment::New(sphSolution)),
    compressionOnly_(freeSurface_->compressionOnly()),
    rho0_(rho0),
    mass_(rho0/latticeKernelSum(kernel, l0)),
    G_(latticeStiffestMode(kernel, l0)),
    K_(0)
{
    if (initialCorrectors_ < 0)
    {
        sphSolution.fail("initialCorrectors", "expected 0 (off) or more corrections");
    }
    if (nCorrectors_ < 1)
    {
        sphSolution.fail("nCorrectors", "expected at least 1 correction per step");
    }
    if (!(kappa_ > 0 && kappa_ <= 1))
    {
        sphSolution.fail("relaxation", "the relaxation factor kappa must lie in (0, 1]");
    }
    if (!(tolerance_ >= 0))
    {
        sphSolution.fail("densityTolerance", "expected a tolerance >= 0 (0 switches it off)");
    }
    K_ = kappa_*rho0_*rho0_/(mass_*mass_*G_);

    if (const Dictionary* tensile = sphSolution.findDict("tensileCorrection"))
    {
        tensileStrength_ = tensile->getOrDefault<double>("strength", 0.1);
        tensileDistance_ = tensile->getOrDefault<double>("distance", 0.2);
        if (!(tensileStrength_ >= 0))
        {
            tensile->fail("strength", "expected a strength >= 0 (0 switches it off)");
        }
        if (!(tensileDistance_ > 0 && tensileDistance_ < 2))
        {
            tensile->fail("distance", "expected a distance in (0, 2) smoothing lengths");
        }
        // As a density error of strength rho0 in P = e/rho^2.
        tensileS0_ = tensileStrength_/rho0_;
    }
}


void DensityCorrector::density
(
    const Kernel& kernel,
    const NeighbourList& lists,
    std::size_t t0,
    std::size_t t1,
    const Vector3* x,
    scalar* rho
) const
{
    std::visit([&](const auto& k) { densityLoop(k, lists, t0, t1, mass_, x, rho); }, kernel);
}


void DensityCorrector::pressureTerm
(
    const NeighbourList& lists,
    std::size_t t0,
    std::size_t t1,
    bool compressionOnly,
    const scalar* rho,
    scalar* P
) const
{
    const scalar rho0 = rho0_;
    #pragma omp parallel for schedule(static)
    for (std::size_t t = t0; t < t1; ++t)
    {
        const std::uint32_t a = lists.target(t);
        const scalar e = compressionOnly ? std::max(rho[a] - rho0, scalar(0)) : rho[a] - rho0;
        P[a] = e/(rho[a]*rho[a]);
    }
}


void DensityCorrector::displacement
(
    const Kernel& kernel,
    const NeighbourList& lists,
    std::size_t t0,
    std::size_t t1,
    const Vector3* x,
    const scalar* P,
    Vector3* dr,
    scalar scale
) const
{
    std::visit([&](const auto& k)
    {
        const scalar Km = scale*K_*mass_;
        if (tensileStrength_ > 0)
        {
            displacementLoop<true>(k, lists, t0, t1, Km, tensileS0_, 1/k.W(tensileDistance_*k.h()),
                                   x, P, dr);
        }
        else
        {
            displacementLoop<false>(k, lists, t0, t1, Km, 0, 0, x, P, dr);
        }
    }, kernel);
}

std::pair<scalar, scalar> DensityCorrector::densityErrors
(
    const scalar* rho,
    const std::uint32_t* targets,
    std::size_t n
) const
{
    const bool compressionOnly = compressionOnly_;
    const scalar rho0 = rho0_;
    scalar maxE = 0;
    scalar sumE = 0;
    #pragma omp parallel for schedule(static) reduction(max:maxE) reduction(+:sumE)
    for (std::size_t t = 0; t < n; ++t)
    {
        const scalar e = rho[targets[t]] - rho0;
        const scalar err = (compressionOnly ? std::max(e, scalar(0)) : std::abs(e))/rho0;
        // A NaN must not hide behind max.
        maxE = std::max(maxE, err == err ? err : std::numeric_limits<scalar>::infinity());
        sumE += err;
    }
    return {maxE, n ? sumE/scalar(n) : 0};
}

} // namespace sph
