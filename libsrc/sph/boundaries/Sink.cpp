#include "sph/boundaries/Sink.hpp"

namespace sph
{

std::unique_ptr<Sink> Sink::New(const std::string& name, const Dictionary& dict)
{
    return Selection::New(dict, {"type", "sink", ""}, name, dict);
}


void Sink::changeParticles(ParticleCloud& cloud, scalar, ParticleChanges& changes)
{
    const std::size_t n = cloud.size();
    std::size_t removed = 0;
    remove_.assign(n, false);
    for (std::size_t i = 0; i < n; ++i)
    {
        if (cloud.kind[i] == ParticleKind::fluid && contains(cloud.positions[i]))
        {
            remove_[i] = true;
            ++removed;
        }
    }
    if (removed)
    {
        cloud.erase(remove_);
        changes.removed += removed;
    }
}


void Sink::report(std::ostream& os) const
{
    os << "Sink " << name_ << "\n";
}

} // namespace sph
