/*---------------------------------------------------------------------------*\
Description
    Fills the regions of system/particleSetupDict with particles: reads the
    particle spacing l0 (constant/sphProperties) and the rest density rho0
    (constant/transportProperties), builds the regions in file order, fills
    each with its lattice, resolves the overlaps (no two particles closer
    than 0.5 l0), perturbs and packs the regions that ask for it, and
    returns the cloud with a report per region and per kind.

    See docs/method.md, "18. Setting up the particles" (the lattices and
    the overlap rules) and "19. Packing and settling", and
    docs/userGuide.md, "particleSetup", for the entries.

Usage
    system/particleSetupDict:
    \verbatim
    lattice         cubic;      // optional: cubic | hcp (default cubic)
    latticeOrigin   (0 0 0);    // optional: anchor of the global lattice
    overlap         laterWins;  // optional: laterWins | earlierWins
    regions
    {
        disk { type annularSector; kind solid; ... }   // see the region types
        film { type annularSector; kind fluid; ... }
    }
    \endverbatim
    constant/sphProperties:      `particleSpacing 1e-4;`   (l0 [m], > 0),
                                 `periodic { ... }` (used by packing)
    system/sphSchemes:           `kernel wendlandC2; hRatio 1.3;` (needed by packing)
    constant/transportProperties: `rho0 [1 -3 0 0 0 0 0] 998.2;`  (> 0)

    \verbatim
    sph::ParticleSetup setup(setupDict, sphProperties, transportProperties, &sphSchemes);
    sph::ParticleSetup::Result result = setup.build();
    result.report.print(std::cout);
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/dictionary/Dictionary.hpp"
#include "core/fields/ParticleCloud.hpp"
#include "setup/lattice/Lattice.hpp"
#include "setup/packing/ParticlePacking.hpp"
#include "setup/regions/Region.hpp"

#include <array>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sph
{

enum class OverlapRule
{
    laterWins,
    earlierWins
};

//- What one region contributed.
struct RegionReport
{
    std::string name;
    std::string type;
    ParticleKind kind;
    LatticeType lattice;
    scalar volume;              // of the shape [m^3]
    std::size_t generated;      // lattice points in the shape
    std::size_t particles;      // kept after overlap removal
    std::optional<PackingResult> packing;     // regions with `packing`
};

struct SetupReport
{
    std::vector<RegionReport> regions;
    std::array<std::size_t, 3> perKind{};     // indexed by ParticleKind
    std::size_t total = 0;
    LatticeType lattice = LatticeType::cubic;
    OverlapRule overlap = OverlapRule::laterWins;
    scalar spacing = 0;
    scalar rho0 = 0;
    scalar particleMass = 0;                  // rho0 l0^3
    scalar totalMass = 0;

    //- Print in the style of an OpenFOAM log; warns about regions that
    //  ended up without particles.
    void print(std::ostream& os) const;
};

class ParticleSetup
{
public:
    //- Read the entries above; errors are IOErrors at the entry.
    //  sphSchemes is needed only when a region has `packing`.
    ParticleSetup(const Dictionary& setupDict,
                  const Dictionary& sphProperties,
                  const Dictionary& transportProperties,
                  const Dictionary* sphSchemes = nullptr);

    scalar spacing() const { return spacing_; }
    scalar rho0() const { return rho0_; }
    LatticeType lattice() const { return lattice_; }
    const Vector3& latticeOrigin() const { return latticeOrigin_; }
    OverlapRule overlap() const { return overlap_; }
    const std::vector<std::unique_ptr<Region>>& regions() const { return regions_; }

    struct Result
    {
        ParticleCloud cloud;
        SetupReport report;
    };

    //- Generate the particles.
    Result build() const;

private:
    scalar spacing_;
    scalar rho0_;
    LatticeType lattice_;
    Vector3 latticeOrigin_;
    OverlapRule overlap_;
    std::vector<std::unique_ptr<Region>> regions_;
    //- Per region: its packing controls, if it has `packing`.
    std::vector<std::optional<PackingControls>> packing_;
    std::optional<Kernel> kernel_;
    //- A copy, for the periodic sides of the packing.
    Dictionary sphProperties_;

    void pack(ParticleCloud& cloud, SetupReport& report) const;
};

} // namespace sph
