#include "setup/regions/Region.hpp"

#include "core/dictionary/Dictionary.hpp"

namespace sph
{

std::unique_ptr<Region> Region::New(const std::string& name, const Dictionary& dict)
{
    std::unique_ptr<Region> region = Selection::New(dict, {"type", "region", ""}, name, dict);

    // Read here rather than in the constructor: which lattices a shape
    // offers depends on the shape, known only once it is constructed.
    if (dict.found("lattice"))
    {
        const std::string word = region->polarExtent()
            ? dict.getWord("lattice", {"cubic", "hcp", "polar"})
            : dict.getWord("lattice", {"cubic", "hcp"});
        region->lattice_ = latticeFromName(word);
    }
    else if (region->polarByDefault())
    {
        region->lattice_ = LatticeType::polar;
    }

    return region;
}

Region::Region(const std::string& name, const Dictionary& dict)
:
    name_(name),
    kind_(kindFromName(dict.getWord("kind", {"fluid", "solid", "inflow"}))),
    velocity_(dict.isDict("velocity") ? InitialVelocity::New(dict.subDict("velocity"))
                                      : InitialVelocity::zero()),
    perturbation_(dict.getOrDefault<double>("perturbation", 0)),
    perturbationSeed_(dict.getOrDefault<label>("perturbationSeed", 1))
{
    // Beyond half a spacing two neighbours could swap or coincide.
    if (!(perturbation_ >= 0 && perturbation_ <= 0.5))
    {
        dict.fail("perturbation", "expected an amplitude in [0, 0.5] spacings");
    }
    if (dict.found("velocity") && !dict.isDict("velocity"))
    {
        dict.fail("velocity", "expected a sub-dictionary { type ...; }");
    }
}

LatticeType Region::lattice(LatticeType global) const
{
    return lattice_ ? *lattice_ : global;
}

std::optional<PolarExtent> Region::polarExtent() const
{
    return std::nullopt;
}

std::vector<Vector3> Region::points(LatticeType global, const Vector3& origin,
                                    scalar l0) const
{
    const LatticeType chosen = lattice(global);
    if (chosen == LatticeType::polar)
    {
        const std::optional<PolarExtent> extent = polarExtent();
        if (!extent)
        {
            throw Error("region '" + name_ + "' of type " + type()
                      + " has no polar lattice");
        }
        return polarLatticePoints(*extent, l0);
    }

    const auto [lo, hi] = bounds();
    return cartesianLatticePoints(chosen, origin, l0, lo, hi,
                                  [this](const Vector3& x) { return contains(x); });
}

} // namespace sph
