/*---------------------------------------------------------------------------*\
Description
    Regions that remove the fluid particles entering them: liquid that has
    flown far from the disk costs particles and tells nothing more. Each
    region is chosen by its `type` word, one .cpp each; together they are
    one boundary model (Sinks, BoundaryModel.hpp):

        box             inside the box min..max
        cylinderShell   distance from the axis in radialRange and axial
                        coordinate (from centre along axis) in axialRange
        beyondRadius    farther than radius from the axis through centre

    Only fluid particles are removed: the walls and the inflow buffer are
    prescribed and never leave. A scene without sinks pays nothing.

    See docs/method.md, "13. Inflow and sinks" (and how the paper's removal
    region is read).

Usage
    constant/sphProperties:
    \verbatim
    sinks
    {
        rim                                 // any name; any number of regions
        {
            type        beyondRadius;       // box | cylinderShell | beyondRadius
            centre      (0 0 0);
            axis        (0 0 1);
            radius      0.045;              // [m]
        }
        above { type box; min (-1 -1 0.066); max (1 1 1); }
        ring
        {
            type        cylinderShell;
            centre      (0 0 0);
            axis        (0 0 1);
            radialRange (0.05 0.06);        // [m]
            axialRange  (-0.01 0.01);       // [m]
        }
    }
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "sph/boundaries/BoundaryModel.hpp"

#include <string>
#include <vector>

namespace sph
{

//- One region, chosen by its type word.
class Sink
{
public:
    //- Constructors take the region's name and dictionary.
    using Selection = RunTimeSelection<Sink, const std::string&, const Dictionary&>;

    //- The region `name` of sphProperties' `sinks` dictionary.
    static std::unique_ptr<Sink> New(const std::string& name, const Dictionary& dict);

    virtual ~Sink() = default;

    const std::string& name() const { return name_; }

    //- Whether x is inside the region.
    virtual bool contains(const Vector3& x) const = 0;

protected:
    explicit Sink(const std::string& name) : name_(name) {}

private:
    std::string name_;
};

//- All the regions of sphProperties' `sinks` dictionary as one boundary
//  model: one pass over the particles and one erase a step.
class Sinks final : public BoundaryModel
{
public:
    explicit Sinks(const Dictionary& sinksDict);

    bool changesParticles() const override { return true; }

    //- Removes the fluid particles inside any region.
    void changeParticles(ParticleCloud& cloud, scalar t, ParticleChanges& changes) override;

    void report(std::ostream& os) const override;

private:
    std::vector<std::unique_ptr<Sink>> regions_;
    std::vector<bool> remove_;      // kept: erase() masks without allocating
};

} // namespace sph
