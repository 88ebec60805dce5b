#include "post/droplet/DropletShape.hpp"

#include "core/error/error.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph
{

scalar DropletShape::sphericity(scalar volume) const
{
    const scalar Rv = std::cbrt(3*volume/(4*pi));
    return std::sqrt(0.6*Rv*Rv/moments.trace());
}


DropletShape dropletShape(const ParticleCloud& cloud, scalar l0)
{
    DropletShape s;
    Vector3 lo = Vector3::Constant(std::numeric_limits<scalar>::max());
    Vector3 hi = -lo;
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        if (cloud.kind[i] != ParticleKind::fluid) continue;
        const Vector3& x = cloud.positions[i];
        s.centroid += x;
        lo = lo.cwiseMin(x);
        hi = hi.cwiseMax(x);
        ++s.particles;
    }
    if (s.particles == 0)
    {
        throw Error("no fluid particles: no droplet shape");
    }
    s.centroid /= scalar(s.particles);
    s.extent = (hi - lo).array() + l0;
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        if (cloud.kind[i] != ParticleKind::fluid) continue;
        const Vector3 d = cloud.positions[i] - s.centroid;
        s.moments += d*d.transpose();
    }
    s.moments /= scalar(s.particles);
    return s;
}


namespace
{

//- Residual sum of squares of the best B + exp(-rate t)(a cos + b sin) for
//  fixed omega and rate (normal equations of the three linear unknowns).
scalar fitResidual(const std::vector<scalar>& t, const std::vector<scalar>& s,
                   std::size_t first, scalar omega, scalar rate)
{
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    scalar ss = 0;
    for (std::size_t i = first; i < t.size(); ++i)
    {
        const scalar tau = t[i] - t[first];
        const scalar e = std::exp(-rate*tau);
        const Eigen::Vector3d f(1, e*std::cos(omega*tau), e*std::sin(omega*tau));
        A += f*f.transpose();
        rhs += f*s[i];
        ss += s[i]*s[i];
    }
    const Eigen::Vector3d c = A.ldlt().solve(rhs);
    return std::max(ss - c.dot(rhs), scalar(0));
}


//- o's period and decay rate from the damped cosine fitted to the samples
//  from the first extremum on (see analyseOscillation).
void fitDampedCosine(const std::vector<scalar>& t, const std::vector<scalar>& s, Oscillation& o)
{
    std::size_t first = 0;
    while (first < t.size() && t[first] < o.extremumTimes.front()) ++first;
    if (t.size() - first < 8) return;

    // omega from one period in the window to a quarter of the sampling
    // rate, the rate up to an e-fold every tenth of the window: a coarse
    // grid fine enough not to miss the global minimum (a quarter of the
    // window's frequency resolution), then zooms around the best point.
    const scalar window = t.back() - t[first];
    const scalar dt = window/scalar(t.size() - 1 - first);
    scalar omegaLo = 2*pi/window, omegaHi = 0.5*pi/dt;
    scalar rateLo = 0, rateHi = 10/window;
    int nOmega = std::max(40, int(std::ceil((omegaHi - omegaLo)/(0.25*2*pi/window))));
    int nRate = 20;
    scalar bestOmega = 2*pi/o.period, bestRate = 0;
    scalar best = std::numeric_limits<scalar>::max();
    for (int round = 0; round < 6; ++round)
    {
        for (int i = 0; i <= nOmega; ++i)
        {
            const scalar omega = omegaLo + (omegaHi - omegaLo)*i/nOmega;
            for (int j = 0; j <= nRate; ++j)
            {
                const scalar rate = rateLo + (rateHi - rateLo)*j/nRate;
                const scalar r = fitResidual(t, s, first, omega, rate);
                if (r < best)
                {
                    best = r;
                    bestOmega = omega;
                    bestRate = rate;
                }
            }
        }
        // Zoom in on the best point, four grid cells wide.
        const scalar dOmega = 2*(omegaHi - omegaLo)/nOmega, dRate = 2*(rateHi - rateLo)/nRate;
        omegaLo = std::max(bestOmega - dOmega, scalar(0));
        omegaHi = bestOmega + dOmega;
        rateLo = std::max(bestRate - dRate, scalar(0));
        rateHi = bestRate + dRate;
        nOmega = nRate = 40;
    }
    // No finite residual (a signal with NaN): the extrema's estimate stays.
    if (!(best < std::numeric_limits<scalar>::max())) return;
    o.period = 2*pi/bestOmega;
    o.dampingRate = bestRate;
    o.fitted = true;
    o.fitFrom = t[first];
    o.rmsResidual = std::sqrt(best/scalar(t.size() - first));
}

} // namespace


Oscillation analyseOscillation(const std::vector<scalar>& t, const std::vector<scalar>& s,
                               scalar minSwing)
{
    Oscillation o;
    std::vector<scalar> value;
    const auto refine = [&](std::size_t i)
    {
        // Vertex of the parabola through the sample and its neighbours.
        const scalar t0 = t[i - 1], t1 = t[i], t2 = t[i + 1];
        const scalar a = s[i - 1], b = s[i], c = s[i + 1];
        const scalar d1 = (b - a)/(t1 - t0);
        const scalar curvature = ((c - b)/(t2 - t1) - d1)/(t2 - t0);
        scalar te = t1;
        scalar se = b;
        if (curvature != 0)
        {
            const scalar slope = d1 + curvature*(t1 - t0);       // at t1
            te = std::clamp(t1 - slope/(2*curvature), t0, t2);
            se = b + slope*(te - t1) + curvature*(te - t1)*(te - t1);
        }
        o.extremumTimes.push_back(te);
        value.push_back(se);
    };

    // An extremum counts once the signal has come back from it by more
    // than minSwing (hysteresis), so noise on a still signal gives none.
    if (s.size() >= 3)
    {
        std::size_t candidate = 0;
        int direction = 0;          // +1 looking for a maximum, -1 a minimum
        for (std::size_t i = 1; i < s.size(); ++i)
        {
            if (direction == 0)
            {
                if (std::abs(s[i] - s[0]) > minSwing)
                {
                    direction = s[i] > s[0] ? 1 : -1;
                    candidate = i;
                }
                continue;
            }
            if ((s[i] - s[candidate])*direction > 0)
            {
                candidate = i;
            }
            else if ((s[candidate] - s[i])*direction > minSwing)
            {
                if (candidate > 0 && candidate + 1 < s.size()) refine(candidate);
                direction = -direction;
                candidate = i;
            }
        }
    }
    o.extrema = o.extremumTimes.size();
    if (o.extrema < 2) return o;
    o.period = 2*(o.extremumTimes.back() - o.extremumTimes.front())/scalar(o.extrema - 1);

    // log(amplitude) = log(A0) - rate t, least squares.
    scalar n = 0, st = 0, sy = 0, stt = 0, sty = 0;
    for (std::size_t k = 0; k + 1 < o.extrema; ++k)
    {
        const scalar amp = 0.5*std::abs(value[k + 1] - value[k]);
        const scalar tm = 0.5*(o.extremumTimes[k] + o.extremumTimes[k + 1]);
        const scalar y = std::log(amp);
        if (k == 0) o.firstAmplitude = amp;
        n += 1; st += tm; sy += y; stt += tm*tm; sty += tm*y;
    }
    if (n >= 2)
    {
        o.dampingRate = -(n*sty - st*sy)/(n*stt - st*st);
    }
    if (o.valid()) fitDampedCosine(t, s, o);
    return o;
}


scalar rayleighPeriod(scalar gamma, scalar rho, scalar R, int l)
{
    const scalar omega2 = scalar(l*(l - 1)*(l + 2))*gamma/(rho*R*R*R);
    return 2*pi/std::sqrt(omega2);
}


scalar lambDampingRate(scalar nu, scalar R, int l)
{
    return scalar((l - 1)*(2*l + 1))*nu/(R*R);
}

} // namespace sph
