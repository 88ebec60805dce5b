#include "sph/boundaries/Sink.hpp"

namespace sph
{

std::unique_ptr<Sink> Sink::New(const std::string& name, const Dictionary& dict)
{
    return Selection::New(dict, {"type", "sink", ""}, name, dict);
}


Sinks::Sinks(const Dictionary& sinksDict)
{
    for (const std::string& name : sinksDict.keys())
    {
        if (!sinksDict.isDict(name))
        {
            sinksDict.fail(name, "expected a sub-dictionary { type ...; }, types: "
                                 + Sink::Selection::wordList());
        }
        regions_.push_back(Sink::New(name, sinksDict.subDict(name)));
    }
}


void Sinks::changeParticles(ParticleCloud& cloud, scalar, ParticleChanges& changes)
{
    const std::size_t n = cloud.size();
    std::size_t removed = 0;
    remove_.assign(n, false);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (cloud.kind[i] != ParticleKind::fluid) continue;
        for (const std::unique_ptr<Sink>& region : regions_)
        {
            if (region->contains(cloud.positions[i]))
            {
                remove_[i] = true;
                ++removed;
                break;
            }
        }
    }
    if (removed)
    {
        cloud.erase(remove_);
        changes.removed += removed;
    }
}


void Sinks::report(std::ostream& os) const
{
    for (const std::unique_ptr<Sink>& region : regions_)
    {
        os << "Sink " << region->name() << "\n";
    }
}

} // namespace sph
