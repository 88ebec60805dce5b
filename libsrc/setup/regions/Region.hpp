/*---------------------------------------------------------------------------*\
Description
    A named region of space filled with particles of one kind: the base of
    the region types (box, cylinder, annularSector, sphere, ellipsoid, ...),
    chosen by the `type` word through RunTimeSelection, each type in its
    own .cpp. It reads the entries common to all types: kind, velocity
    (InitialVelocity.hpp), lattice and the random perturbation.

    See docs/userGuide.md, "particleSetup" (the entries), and
    docs/method.md, "18. Setting up the particles".

Usage
    A region is a sub-dictionary of `regions` in system/particleSetupDict;
    its keyword is its name:
    \verbatim
    tank
    {
        type        box;                 // the region type
        kind        fluid;               // fluid | solid | inflow
        lattice     hcp;                 // optional: cubic | hcp | polar
        perturbation 0.2;                // optional: random offsets up to 0.2 l0
        perturbationSeed 1;              // optional (default 1)
        velocity    { type uniform; value (0 0 0); }   // optional
        min         (0 0 0);             // ... entries of the type
        max         (0.1 0.01 0.2);
    }
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/fields/ParticleCloud.hpp"
#include "core/selection/RunTimeSelection.hpp"
#include "setup/lattice/Lattice.hpp"
#include "setup/velocity/InitialVelocity.hpp"

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sph
{

class Region
{
public:
    //- The table of region types; each registers itself in its own .cpp:
    //  `const Region::Selection::Add<BoxRegion> addBoxRegion;`
    using Selection = RunTimeSelection<Region, const std::string&, const Dictionary&>;

    //- Construct the region of the type named by dict's `type` entry and
    //  read its lattice choice. Throws IOError listing the valid types.
    static std::unique_ptr<Region> New(const std::string& name,
                                       const Dictionary& dict);

    virtual ~Region() = default;

    Region(const Region&) = delete;
    Region& operator=(const Region&) = delete;

    const std::string& name() const { return name_; }
    virtual const char* type() const = 0;
    ParticleKind kind() const { return kind_; }
    const InitialVelocity& velocity() const { return *velocity_; }

    //- Amplitude of the random offsets, in l0 (0: none), and their seed.
    scalar perturbation() const { return perturbation_; }
    unsigned long perturbationSeed() const { return perturbationSeed_; }

    //- The lattice this region uses when the global one is `global`.
    LatticeType lattice(LatticeType global) const;

    //- Whether x is inside the shape (boundary included).
    virtual bool contains(const Vector3& x) const = 0;

    //- An axis-aligned box (lo, hi) around the shape.
    virtual std::pair<Vector3, Vector3> bounds() const = 0;

    //- Exact volume of the shape [m^3].
    virtual scalar volume() const = 0;

    //- The shape as a body of revolution, for the polar lattice; empty for
    //  shapes that are not one.
    virtual std::optional<PolarExtent> polarExtent() const;

    //- The lattice points that fill the region, for the global lattice
    //  `global` anchored at origin with spacing l0.
    std::vector<Vector3> points(LatticeType global, const Vector3& origin,
                                scalar l0) const;

protected:
    //- Reads kind and velocity.
    Region(const std::string& name, const Dictionary& dict);

    //- Whether the polar lattice is this type's default.
    virtual bool polarByDefault() const { return false; }

private:
    std::string name_;
    ParticleKind kind_;
    std::unique_ptr<InitialVelocity> velocity_;
    std::optional<LatticeType> lattice_;
    scalar perturbation_;
    unsigned long perturbationSeed_;
};

} // namespace sph
