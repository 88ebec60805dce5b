/*---------------------------------------------------------------------------*\
Description
    The initial velocity of a region's particles, chosen by its `type`:

        uniform         u = value
        rigidRotation   u = omega x (x - centre)
                          + radialVelocity (unit radial direction, normal to axis)
                          + axialVelocity axis
        axisymmetricStrain
                        u = (strainRate/2) (3 (d . axis) axis - d),  d = x - centre

    omega = (2 pi rpm/60) axis, or omega [rad/s] given directly: exactly one
    of rpm and omega. On the axis the radial direction is undefined and
    contributes nothing. axisymmetricStrain is the potential flow of the
    l = 2 mode of a drop: see docs/method.md, "18. Setting up the
    particles", "Initial velocities".

Usage
    \verbatim
    velocity { type uniform; value (0 0 0); }
    velocity
    {
        type            rigidRotation;
        axis            (0 0 1);
        centre          (0 0 0);      // optional, default origin
        rpm             2500;         // or: omega 261.8; [rad/s]
        radialVelocity  1.0;          // optional [m/s]
        axialVelocity   0;            // optional [m/s]
    }
    velocity
    {
        type            axisymmetricStrain;
        axis            (1 0 0);
        centre          (0 0 0);      // optional, default origin
        strainRate      130;          // [1/s]
    }
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/selection/RunTimeSelection.hpp"

#include <memory>

namespace sph
{

class InitialVelocity
{
public:
    //- The table of velocity types (one .cpp each in setup/velocity).
    using Selection = RunTimeSelection<InitialVelocity, const Dictionary&>;

    //- The velocity of a region's `velocity` sub-dictionary.
    static std::unique_ptr<InitialVelocity> New(const Dictionary& dict);

    //- Zero everywhere: a region without a velocity entry.
    static std::unique_ptr<InitialVelocity> zero();

    virtual ~InitialVelocity() = default;

    virtual Vector3 operator()(const Vector3& x) const = 0;

    //- Angular velocity vector [rad/s]; zero for a velocity without rotation.
    virtual Vector3 omega() const { return Vector3::Zero(); }
};

} // namespace sph
