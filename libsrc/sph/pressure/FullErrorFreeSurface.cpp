// The signed density error, expansion corrected as well: for confined flows
// without a free surface.
#include "sph/pressure/FreeSurfaceTreatment.hpp"

namespace sph
{

namespace
{

class FullErrorFreeSurface final : public FreeSurfaceTreatment
{
public:
    static constexpr const char* typeName = "full";

    explicit FullErrorFreeSurface(const Dictionary&) {}

    const char* name() const override { return typeName; }
    bool compressionOnly() const override { return false; }
};

const FreeSurfaceTreatment::Selection::Add<FullErrorFreeSurface> addFullErrorFreeSurface;

} // namespace

} // namespace sph
