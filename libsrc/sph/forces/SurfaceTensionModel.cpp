#include "sph/forces/SurfaceTensionModel.hpp"

#include "core/error/error.hpp"

namespace sph
{

std::unique_ptr<SurfaceTensionModel> SurfaceTensionModel::named(const std::string& word)
{
    const Selection::Constructor make = Selection::find(word);
    if (!make)
    {
        throw Error("unknown surface tension model '" + word + "'; valid types: "
                    + Selection::wordList());
    }
    return make();
}

} // namespace sph
