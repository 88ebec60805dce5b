// The droplet measures: the second moments of an ellipsoid of particles
// and the period and decay of a sampled damped oscillation.

#include "post/droplet/DropletShape.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using sph::scalar;
using sph::Vector3;

namespace
{

//- offset + amplitude exp(-rate t) cos(2 pi t/T + phase) + noise, sampled 40
//  times a period at t = 0 .. samples T/40.
struct Signal
{
    std::vector<scalar> t, s;
};

Signal dampedCosine(scalar T, scalar rate, scalar offset, scalar amplitude, scalar phase,
                    scalar noiseRms, unsigned seed, int samples)
{
    std::mt19937 rng(seed);
    std::normal_distribution<scalar> noise(0, noiseRms);
    Signal g;
    for (int i = 0; i <= samples; ++i)
    {
        const scalar t = i*T/40;
        g.t.push_back(t);
        g.s.push_back(offset + amplitude*std::exp(-rate*t)*std::cos(2*sph::pi*t/T + phase)
                      + noise(rng));
    }
    return g;
}

} // namespace


TEST(DropletShape, deformationOfAStretchedLatticeBallIsThreeFifthsRSquaredEps)
{
    const scalar l0 = 1e-4, R = 12*l0, eps = 0.1;
    const scalar a = R*(1 + eps), b = R/std::sqrt(1 + eps);
    sph::ParticleCloud cloud;
    for (int i = -20; i < 20; ++i)
        for (int j = -20; j < 20; ++j)
            for (int k = -20; k < 20; ++k)
            {
                const Vector3 x = l0*Vector3(i + 0.5, j + 0.5, k + 0.5);
                const scalar r2 = x.x()*x.x()/(a*a) + (x.y()*x.y() + x.z()*x.z())/(b*b);
                if (r2 < 1) cloud.push_back(x, Vector3::Zero(), 1000, sph::ParticleKind::fluid);
            }
    const sph::DropletShape s = sph::dropletShape(cloud, l0);
    // (a^2 - b^2)/5, which is (3/5) R^2 eps to first order.
    // The lattice clips the surface: 4 % at R = 12 l0.
    EXPECT_NEAR(s.deformation(), (a*a - b*b)/5, 0.06*(a*a - b*b)/5);
    EXPECT_NEAR(s.centroid.norm(), 0, 1e-12);
    EXPECT_GT(s.sphericity(scalar(s.particles)*l0*l0*l0), 0.99);
}

TEST(DropletShape, oscillationGivesPeriodAndDecayOfADampedCosine)
{
    const scalar T = 4.8e-3, rate = 50, offset = 3e-9, amplitude = 3e-8;
    std::mt19937 rng(3);
    std::normal_distribution<scalar> noise(0, 0.02*amplitude);
    const Signal g = dampedCosine(T, rate, offset, amplitude, 0, 0.02*amplitude, 3, 120);
    const std::vector<scalar>& t = g.t;
    const std::vector<scalar>& s = g.s;
    const sph::Oscillation o = sph::analyseOscillation(t, s, 0.2*amplitude);
    ASSERT_TRUE(o.valid());
    EXPECT_EQ(o.extrema, 5u);      // t = T/2, T, 3T/2, 2T, 5T/2
    EXPECT_NEAR(o.period, T, 0.01*T);

    // Without the noise the decay rate is exact but for the sampling.
    std::vector<scalar> clean(s.size());
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        clean[i] = offset + amplitude*std::exp(-rate*t[i])*std::cos(2*sph::pi*t[i]/T);
    }
    const sph::Oscillation c = sph::analyseOscillation(t, clean, 0.2*amplitude);
    EXPECT_NEAR(c.period, T, 0.002*T);
    EXPECT_NEAR(c.dampingRate, rate, 0.02*rate);

    // The same noise on a signal that does not oscillate: no extrema.
    std::vector<scalar> still(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) still[i] = amplitude + noise(rng);
    EXPECT_FALSE(sph::analyseOscillation(t, still, 0.2*amplitude).valid());
}

TEST(DropletShape, dampedCosineFitReadsThePeriodThroughHeavyJitter)
{
    // Jitter of 5 % of the amplitude, a strongly damped swing and an
    // offset, sampled 40 times a period over four periods.
    const scalar T = 8.8e-3, rate = 80, offset = -2e-9, amplitude = 6e-8;
    const Signal g = dampedCosine(T, rate, offset, amplitude, -sph::pi/2, 0.05*amplitude, 5, 160);
    const sph::Oscillation o =
        sph::analyseOscillation(g.t, g.s, sph::minimumSwingFraction*amplitude);
    ASSERT_TRUE(o.valid());
    EXPECT_TRUE(o.fitted);
    // From the first sample at or after the first extremum.
    EXPECT_GE(o.fitFrom, o.extremumTimes.front());
    EXPECT_LT(o.fitFrom, o.extremumTimes.front() + T/40);
    EXPECT_NEAR(o.period, T, 0.01*T);
    EXPECT_NEAR(o.dampingRate, rate, 0.15*rate);
    // What is left is the jitter.
    EXPECT_NEAR(o.rmsResidual, 0.05*amplitude, 0.01*amplitude);
}


TEST(DropletShape, rayleighAndLambForWater)
{
    // R = 0.7 mm: omega^2 = 8 gamma/(rho R^3).
    EXPECT_NEAR(sph::rayleighPeriod(0.0728, 998.2, 7e-4), 4.8175e-3, 1e-6);
    EXPECT_NEAR(sph::lambDampingRate(1e-6, 1e-3), 5, 1e-12);
}
