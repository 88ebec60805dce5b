#include "post/jet/JetBreakup.hpp"

#include "core/dictionary/Dictionary.hpp"
#include "core/error/error.hpp"
#include "sph/boundaries/PeriodicTransform.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

namespace sph
{

scalar rayleighGrowthRate(scalar sigma, scalar rho, scalar R, scalar kR)
{
    if (!(kR > 0 && kR < 1)) return 0;
    const scalar x = kR;
    const scalar omega2 = sigma/(rho*R*R*R)*x*std::cyl_bessel_i(1.0, x)
                         /std::cyl_bessel_i(0.0, x)*(1 - x*x);
    return std::sqrt(omega2);
}

JetBreakupSettings JetBreakupSettings::read(const Dictionary& dict,
                                            const Dictionary& sphProperties,
                                            scalar l0)
{
    JetBreakupSettings s;
    s.l0 = l0;

    // Placed anywhere: only the pairs' names and separations are taken here.
    const std::vector<PeriodicPair> pairs = readPeriodicPairs(sphProperties, {}, l0);
    std::vector<const PeriodicPair*> translational;
    for (const PeriodicPair& p : pairs)
    {
        if (!p.rotational) translational.push_back(&p);
    }
    const PeriodicPair* pair = nullptr;
    if (const auto name = dict.getOptional<std::string>("periodicPair"))
    {
        for (const PeriodicPair* p : translational)
        {
            if (p->name == *name) pair = p;
        }
        if (!pair)
        {
            dict.fail("periodicPair", "no translational pair '" + *name
                      + "' in the periodic entry of constant/sphProperties");
        }
    }
    else if (translational.size() == 1)
    {
        pair = translational.front();
    }
    else
    {
        const std::string why = translational.empty()
            ? "the jet needs a translational periodic pair along its axis in"
              " constant/sphProperties"
            : "constant/sphProperties has several translational pairs: name the jet's";
        dict.fail("periodicPair", why);
    }
    s.pair = pair->name;
    s.length = pair->forward.t.norm();
    s.axis = pair->forward.t/s.length;

    s.linkingLength = dict.getOrDefault<double>("linkingLength", 1.5);
    if (!(s.linkingLength > 1))
    {
        dict.fail("linkingLength", "expected a linking length > 1 [l0], so that lattice"
                  " neighbours are linked");
    }
    const int minDrop = dict.getOrDefault<int>("minDropParticles", 20);
    if (minDrop < 1) dict.fail("minDropParticles", "expected a particle count >= 1");
    s.minDropParticles = std::size_t(minDrop);
    s.waves = dict.getOrDefault<int>("waves", 0);
    if (s.waves < 0) dict.fail("waves", "expected a whole number of wavelengths >= 1");
    if (dict.found("fitRange"))
    {
        const std::vector<double> range = dict.get<std::vector<double>>("fitRange");
        if (range.size() != 2 || !(range[0] > 0 && range[0] < range[1]))
        {
            dict.fail("fitRange", "expected (low high) relative amplitudes, 0 < low < high");
        }
        s.fitLow = range[0];
        s.fitHigh = range[1];
    }
    return s;
}

void JetBreakupSettings::placeSideA
(
    const Dictionary& sphProperties,
    const std::vector<Vector3>& positions
)
{
    for (const PeriodicPair& p : readPeriodicPairs(sphProperties, positions, l0))
    {
        if (p.name == pair) sideA = p.sideA.point;
    }
}

std::vector<scalar> sliceCentres(scalar length, std::size_t slices)
{
    std::vector<scalar> s(slices);
    for (std::size_t j = 0; j < slices; ++j) s[j] = (scalar(j) + 0.5)*length/scalar(slices);
    return s;
}

scalar modeAmplitude(const std::vector<scalar>& profile, int waves)
{
    const std::size_t n = profile.size();
    std::complex<scalar> c = 0;
    scalar sum = 0;
    for (std::size_t j = 0; j < n; ++j)
    {
        const scalar phase = 2*pi*waves*(scalar(j) + 0.5)/scalar(n);
        c += profile[j]*std::complex<scalar>(std::cos(phase), -std::sin(phase));
        sum += profile[j];
    }
    return sum > 0 ? 2*std::abs(c)/sum : 0;
}

JetBreakupAnalyser::JetBreakupAnalyser(const JetBreakupSettings& settings)
:
    s_(settings),
    slices_(std::max<std::size_t>(1, std::size_t(std::lround(settings.length/settings.l0))))
{}

const JetState& JetBreakupAnalyser::analyse(const std::vector<Vector3>& points)
{
    const std::size_t n = points.size();
    if (n == 0) throw Error("jetBreakup: no fluid particles");
    const scalar L = s_.length, l0 = s_.l0;
    const scalar dz = L/scalar(slices_);
    JetState& st = state_;
    st.particles = n;

    // Axial coordinates in [0, L).
    axial_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        scalar s = std::fmod((points[i] - s_.sideA).dot(s_.axis), L);
        if (s < 0) s += L;
        if (s >= L) s = 0;
        axial_[i] = s;
    }

    // Cloud in cell between the two nearest slice centres (j + 1/2) dz.
    st.profile.assign(slices_, 0);
    const long m = long(slices_);
    for (std::size_t i = 0; i < n; ++i)
    {
        const scalar u = axial_[i]/dz - 0.5;
        const scalar j = std::floor(u);
        const scalar w = u - j;
        const long j0 = ((long(j) % m) + m) % m;
        const long j1 = (j0 + 1) % m;
        st.profile[std::size_t(j0)] += 1 - w;
        st.profile[std::size_t(j1)] += w;
    }
    const scalar volume = l0*l0*l0;
    for (scalar& r : st.profile) r = std::sqrt(r*volume/(pi*dz));
    st.meanRadius = std::sqrt(scalar(n)*volume/(pi*L));
    st.neckMin = *std::min_element(st.profile.begin(), st.profile.end());
    st.neckMax = *std::max_element(st.profile.begin(), st.profile.end());
    // The default mode is fixed by the first analysis (the set-up radius).
    if (s_.waves == 0)
    {
        s_.waves = std::max(1, int(std::lround(L*rayleighFastestKR/(2*pi*st.meanRadius))));
    }
    st.amplitude = modeAmplitude(st.profile, s_.waves);

    // Structures, linked across the periodic ends.
    const scalar b = s_.linkingLength*l0;
    const std::size_t clusters =
        finder_.find(points, b, {RigidTransform::translation(L*s_.axis)});
    const std::vector<label>& c = finder_.clusters();
    clusterSize_.assign(clusters, 0);
    for (std::size_t i = 0; i < n; ++i) ++clusterSize_[std::size_t(c[i])];
    if (footprint_.size() < clusters) footprint_.resize(clusters);
    for (std::size_t k = 0; k < clusters; ++k) footprint_[k].clear();
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t k = std::size_t(c[i]);
        if (clusterSize_[k] >= s_.minDropParticles) footprint_[k].push_back(axial_[i]);
    }

    st.structures = 0;
    st.drops = 0;
    st.intact = false;
    st.dropParticles.clear();
    for (std::size_t k = 0; k < clusters; ++k)
    {
        if (clusterSize_[k] < s_.minDropParticles) continue;
        ++st.structures;
        std::vector<scalar>& f = footprint_[k];
        std::sort(f.begin(), f.end());
        scalar gap = f.front() + L - f.back();      // across the periodic end
        for (std::size_t i = 1; i < f.size(); ++i) gap = std::max(gap, f[i] - f[i - 1]);
        if (gap >= b)
        {
            ++st.drops;
            st.dropParticles.push_back(clusterSize_[k]);
        }
        else
        {
            st.intact = true;
        }
    }
    std::sort(st.dropParticles.rbegin(), st.dropParticles.rend());
    const scalar waveParticles =
        scalar(n)*(2*pi*st.meanRadius/rayleighFastestKR)/L;
    st.satellites = std::size_t(std::count_if(st.dropParticles.begin(), st.dropParticles.end(),
        [&](std::size_t m) { return scalar(m) < 0.25*waveParticles; }));
    return st;
}

GrowthFit fitGrowthRate(const std::vector<scalar>& t, const std::vector<scalar>& a,
                        scalar lo, scalar hi, std::size_t count)
{
    GrowthFit fit;
    count = std::min({count, t.size(), a.size()});
    std::size_t first = 0;
    while (first < count && !(a[first] >= lo && a[first] <= hi)) ++first;
    std::size_t last = first;
    while (last < count && a[last] >= lo && a[last] <= hi) ++last;
    const std::size_t m = last - first;
    if (m < 3) return fit;

    scalar st = 0, sy = 0, stt = 0, sty = 0;
    for (std::size_t i = first; i < last; ++i)
    {
        const scalar y = std::log(a[i]);
        st += t[i];
        sy += y;
        stt += t[i]*t[i];
        sty += t[i]*y;
    }
    const scalar denom = scalar(m)*stt - st*st;
    if (!(denom > 0)) return fit;
    fit.valid = true;
    fit.rate = (scalar(m)*sty - st*sy)/denom;
    fit.tStart = t[first];
    fit.tEnd = t[last - 1];
    fit.samples = m;
    return fit;
}

} // namespace sph
