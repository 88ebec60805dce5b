/*---------------------------------------------------------------------------*\
Description
    How the solid (wall) particles move: a family of boundary models
    (BoundaryModel.hpp) chosen by the `type` word, one .cpp each. The
    walls are not moved by the density
    corrections: walls follow their prescribed motion, and their velocity
    is the wall velocity seen by the viscosity (no-slip).

        fixed           velocity zero, positions never change
        ownVelocity     each solid particle keeps its set-up velocity and
                        moves with it (the default): fixed walls are set up
                        with U = 0, Couette plates with their speed
        rigidRotation   rotation about rotationAxis through rotationCentre at
                        `rpm` or `omega` [rad/s]; each step rotates the
                        positions by omega dt and sets U = omega x (x - c)

    See docs/method.md, "11. Walls".

Usage
    constant/sphProperties:
    \verbatim
    solidMotion
    {
        type            rigidRotation;  // fixed | ownVelocity | rigidRotation
        rotationAxis    (0 0 1);        // rigidRotation only
        rotationCentre  (0 0 0);
        rpm             2500;           // or: omega 261.8;
    }
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "sph/boundaries/BoundaryModel.hpp"

namespace sph
{

class SolidMotion : public BoundaryModel
{
public:
    using Selection = RunTimeSelection<SolidMotion, const Dictionary&>;

    //- The motion of sphProperties' `solidMotion` dictionary; ownVelocity
    //  without one.
    static std::unique_ptr<SolidMotion> New(const Dictionary& sphProperties);

    std::optional<ParticleKind> moves() const override { return ParticleKind::solid; }
};

} // namespace sph
