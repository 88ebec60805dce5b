/*---------------------------------------------------------------------------*\
Description
    The inflow `type annularSector;` (Inflow.hpp): an inlet buffer on a
    rotating disk, a band of an annular sector whose
    particles (kind inflow) move with a prescribed velocity, radial speed
    radialVelocity and circumferential speed Omega r (the disk's), and
    enter the density sums like fluid, so the film beyond them is pushed
    outward at the inflow speed.

    Motion (move()). Each step an inflow particle is rotated by Omega dt
    about the axis and moved outward by radialVelocity dt, and its velocity
    is set to radialVelocity e_r + Omega r e_theta: the exact path of the
    prescribed velocity field.

    Conversion (convert()). An inflow particle that has crossed the
    buffer's outer radius rOut becomes fluid.

    Creation (create()). A new ring of the setup's polar lattice is made at
    the innermost ring radius rIn when the innermost inflow ring has moved
    one ring spacing dr = n nz l0^3/(rOut theta h) beyond it, and is put
    exactly dr behind that ring, so that the particles cross rOut at the
    volume flux Q = radialVelocity rOut theta h, one per l0^3, at any time
    step. The ring turns with the disk; when the sides are periodic by a
    rotation of the buffer's own angle about its axis, it is made inside
    the sector (its angles modulo the sector), else where the turn puts it.
    A restart needs no state of its own: the phase of the creation is the
    innermost inflow radius, which the written positions hold.

    See docs/method.md, "13. Inflow and sinks".

Usage
    constant/sphProperties:
    \verbatim
    inflow
    {
        type            annularSector;
        centre          (0 0 0);        // on the disk axis
        axis            (0 0 1);
        referenceDirection (1 0 0);     // optional: angle 0 (as annularSector)
        radialRange     (0.0306 0.031); // [m] the buffer: created at the inner
                                        // edge, fluid beyond the outer one
        angleRange      (0 9);          // [deg]
        axialRange      (0 0.0004);     // [m] film thickness h = 400 um
        radialVelocity  1.0;            // [m/s]
        rpm             2500;           // or omega [rad/s]: circumferential Omega r
    }
    \endverbatim
    Without an inflow dictionary inflow particles keep their own velocity
    and nothing is created.
\*---------------------------------------------------------------------------*/
#pragma once

#include "sph/boundaries/Inflow.hpp"
#include "sph/boundaries/PeriodicTransform.hpp"

#include <vector>

namespace sph
{

class AnnularSectorInflow final : public Inflow
{
public:
    static constexpr const char* typeName = "annularSector";

    AnnularSectorInflow(const Dictionary& dict, const BoundaryContext& context);

    //- Move the inflow particles idx[0..n) of x, u by dt along their
    //  prescribed path.
    void move(Vector3* x, Vector3* u, const std::uint32_t* idx, std::size_t n,
              scalar dt) const override;

    //- Converts, then creates the rings due at t.
    void changeParticles(ParticleCloud& cloud, scalar t, ParticleChanges& changes) override;

    void report(std::ostream& os) const override;

    //- Turn the inflow particles beyond the outer radius into fluid.
    //  Returns how many.
    std::size_t convert(ParticleCloud& cloud) const;

    //- Create the rings due at time t (see above). Returns how many
    //  particles were appended.
    std::size_t create(ParticleCloud& cloud, scalar t) const;

    //- Volume flux Q through the outer radius [m^3/s].
    scalar volumeFlux() const;
    //- Particles per second the buffer creates, n nz radialVelocity/dr.
    scalar creationRate() const;
    //- Particles per ring and layer (n), layers (nz), ring spacing dr.
    long ringCount() const { return nRing_; }
    long layerCount() const { return long(layers_.size()); }
    scalar ringSpacing() const { return dr_; }
    scalar innerRadius() const { return rIn_; }
    scalar outerRadius() const { return rOut_; }
    scalar radialVelocity() const { return vr_; }
    scalar omega() const { return omega_; }

private:
    scalar l0_;
    scalar rho0_;
    Vector3 centre_ = Vector3::Zero();
    Vector3 axis_ = Vector3::UnitZ();
    Vector3 e1_ = Vector3::UnitX();     // angle 0
    Vector3 e2_ = Vector3::UnitY();     // axis x e1
    scalar rOut_ = 0;
    scalar rIn_ = 0;                    // radius of the created rings
    scalar angleStart_ = 0;
    scalar angleSpan_ = 0;
    scalar height_ = 0;
    std::vector<scalar> layers_;        // axial positions from centre
    long nRing_ = 0;
    scalar dr_ = 0;
    scalar vr_ = 0;
    scalar omega_ = 0;
    bool wrap_ = false;                 // new rings made inside the periodic sector

    scalar radius(const Vector3& x) const;
};

} // namespace sph
