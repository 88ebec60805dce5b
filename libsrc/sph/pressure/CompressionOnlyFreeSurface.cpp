// Only compression is corrected: a surface particle's missing neighbours
// are not a deficit to be filled by pulling it inwards.
#include "sph/pressure/FreeSurfaceTreatment.hpp"

namespace sph
{

namespace
{

class CompressionOnlyFreeSurface final : public FreeSurfaceTreatment
{
public:
    static constexpr const char* typeName = "compressionOnly";

    explicit CompressionOnlyFreeSurface(const Dictionary&) {}

    const char* name() const override { return typeName; }
    bool compressionOnly() const override { return true; }
};

const FreeSurfaceTreatment::Selection::Add<CompressionOnlyFreeSurface>
    addCompressionOnlyFreeSurface;

} // namespace

} // namespace sph
