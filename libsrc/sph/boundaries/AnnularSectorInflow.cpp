#include "sph/boundaries/AnnularSectorInflow.hpp"

#include "core/dictionary/readEntries.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace sph
{

namespace
{

// particleSetup's lattice index rounding (setup/lattice/Lattice.cpp), so
// the created rings and layers are the setup's.
constexpr scalar indexTolerance = 1e-9;
long firstIndex(scalar x) { return long(std::ceil(x - indexTolerance)); }
long lastIndex(scalar x) { return long(std::floor(x + indexTolerance)); }


const Inflow::Selection::Add<AnnularSectorInflow> addAnnularSectorInflow;

} // namespace


AnnularSectorInflow::AnnularSectorInflow(const Dictionary& dict, const BoundaryContext& context)
:
    l0_(context.l0),
    rho0_(context.rho0)
{
    const scalar l0 = l0_;
    centre_ = dict.get<Vector3>("centre");
    axis_ = readDirection(dict, "axis");
    e1_ = readReferenceDirection(dict, axis_);
    e2_ = axis_.cross(e1_);

    const auto [rMin, rMax] = readRange(dict, "radialRange");
    if (!(rMin > 0))
    {
        dict.fail("radialRange", "the inner radius must be > 0");
    }
    rOut_ = rMax;
    const long i0 = firstIndex(rMin/l0 - 0.5);
    rIn_ = (i0 + 0.5)*l0;
    if (!(rIn_ < rOut_))
    {
        dict.fail("radialRange", "the buffer holds no ring of the polar lattice:"
                                 " make it at least one particle spacing wide");
    }

    const auto [a0, a1] = readRange(dict, "angleRange");
    if (a1 - a0 > 360)
    {
        dict.fail("angleRange", "the angle span must be in (0, 360] degrees");
    }
    angleStart_ = a0*pi/180;
    angleSpan_ = (a1 - a0)*pi/180;

    const auto [z0, z1] = readRange(dict, "axialRange");
    height_ = z1 - z0;
    for (long k = firstIndex(z0/l0 - 0.5); k <= lastIndex(z1/l0 - 0.5); ++k)
    {
        layers_.push_back((k + 0.5)*l0);
    }
    if (layers_.empty())
    {
        dict.fail("axialRange", "the buffer holds no layer of the lattice:"
                                " make it at least one particle spacing high");
    }

    vr_ = dict.get<double>("radialVelocity");
    if (!(vr_ > 0))
    {
        dict.fail("radialVelocity", "the inflow's radial velocity must be > 0 (outward)");
    }
    omega_ = readAngularSpeed(dict);

    // Wrapping the new rings into the sector is the periodic image only
    // when the sector is the buffer's: the same angle about the same axis.
    if (const PeriodicPair* sector = context.sector)
    {
        const Vector3 d = centre_ - sector->centre;
        wrap_ = std::abs(sector->angle - angleSpan_) < 1e-9*angleSpan_
             && std::abs(std::abs(sector->axis.dot(axis_)) - 1) < 1e-12
             && (d - d.dot(axis_)*axis_).norm() < 1e-9*l0;
    }

    nRing_ = std::max(1L, std::lround(rIn_*angleSpan_/l0));
    dr_ = scalar(nRing_)*scalar(layers_.size())*l0*l0*l0/(rOut_*angleSpan_*height_);
    if (!(dr_ > 0.5*l0 && dr_ < 2*l0))
    {
        std::ostringstream msg;
        msg << "the ring spacing that gives the flux, " << dr_/l0
            << " l0, is far from the lattice spacing: the film thickness ("
            << height_ << " m) should be a whole number of spacings l0";
        dict.fail("axialRange", msg.str());
    }
}


scalar AnnularSectorInflow::radius(const Vector3& x) const
{
    const Vector3 d = x - centre_;
    return (d - d.dot(axis_)*axis_).norm();
}


void AnnularSectorInflow::move
(
    Vector3* x,
    Vector3* u,
    const std::uint32_t* idx,
    std::size_t n,
    scalar dt
) const
{
    const scalar c = std::cos(omega_*dt);
    const scalar s = std::sin(omega_*dt);
    const Vector3 a = axis_;
    const Vector3 o = centre_;
    const scalar vr = vr_;
    const scalar w = omega_;
    #pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < n; ++k)
    {
        const std::uint32_t i = idx[k];
        const Vector3 d = x[i] - o;
        const scalar z = d.dot(a);
        const Vector3 radial = d - z*a;
        const scalar r = radial.norm();
        const Vector3 er = radial/r;
        const Vector3 erNew = c*er + s*a.cross(er);
        const scalar rNew = r + vr*dt;
        x[i] = o + z*a + rNew*erNew;
        u[i] = vr*erNew + w*rNew*a.cross(erNew);
    }
}


std::size_t AnnularSectorInflow::convert(ParticleCloud& cloud) const
{
    std::size_t converted = 0;
    const std::size_t n = cloud.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        if (cloud.kind[i] == ParticleKind::inflow && radius(cloud.positions[i]) > rOut_)
        {
            cloud.kind[i] = ParticleKind::fluid;
            ++converted;
        }
    }
    return converted;
}


std::size_t AnnularSectorInflow::create(ParticleCloud& cloud, scalar t) const
{
    scalar rLast = std::numeric_limits<scalar>::max();
    const std::size_t n = cloud.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        if (cloud.kind[i] == ParticleKind::inflow)
        {
            rLast = std::min(rLast, radius(cloud.positions[i]));
        }
    }
    // An empty buffer starts with a ring at rIn.
    if (rLast == std::numeric_limits<scalar>::max())
    {
        rLast = rIn_ + dr_;
    }

    std::size_t created = 0;
    const scalar step = angleSpan_/scalar(nRing_);
    // A ring overshooting by round-off is due now, not a step later.
    const scalar slack = 1e-9*l0_;
    while (rLast - dr_ >= rIn_ - slack)
    {
        const scalar r = rLast - dr_;
        for (const scalar z : layers_)
        {
            for (long j = 0; j < nRing_; ++j)
            {
                // The ring turns with the disk; in a periodic sector its
                // image inside the sector is made, not a ring that the
                // halo's wrap (one sector per rebuild) would bring back.
                scalar phase = (scalar(j) + 0.5)*step + omega_*t;
                if (wrap_)
                {
                    phase = std::fmod(phase, angleSpan_);
                    if (phase < 0) phase += angleSpan_;
                }
                const scalar theta = angleStart_ + phase;
                const Vector3 er = std::cos(theta)*e1_ + std::sin(theta)*e2_;
                cloud.push_back(centre_ + z*axis_ + r*er,
                                vr_*er + omega_*r*axis_.cross(er), rho0_,
                                ParticleKind::inflow);
                ++created;
            }
        }
        rLast = r;
    }
    return created;
}


scalar AnnularSectorInflow::volumeFlux() const
{
    return vr_*rOut_*angleSpan_*height_;
}


scalar AnnularSectorInflow::creationRate() const
{
    return scalar(nRing_)*scalar(layers_.size())*vr_/dr_;
}


void AnnularSectorInflow::changeParticles(ParticleCloud& cloud, scalar t, ParticleChanges& changes)
{
    changes.converted += convert(cloud);
    changes.created += create(cloud, t);
}


void AnnularSectorInflow::report(std::ostream& os) const
{
    const scalar l03 = l0_*l0_*l0_;
    os << "Inflow: rings of " << nRing_ << " x " << layers_.size()
       << " particles created at r = " << rIn_ << " every " << dr_/l0_
       << " l0, fluid beyond r = " << rOut_ << "; flux Q = " << volumeFlux()
       << " m^3/s, Q/l0^3 = " << volumeFlux()/l03 << " particles/s, created "
       << creationRate() << " particles/s\n";
}

} // namespace sph
