#include "functionObjects/FunctionObject.hpp"

#include "core/error/error.hpp"

namespace sph
{

std::unique_ptr<FunctionObject> FunctionObject::New
(
    const std::string& name,
    const Dictionary& dict,
    const Context& context,
    const std::string& deflt
)
{
    return Selection::New(dict, {"type", "function object", deflt}, name, dict, context);
}

FunctionObject::FunctionObject(std::string name, const Context& context)
:
    name_(std::move(name)),
    context_(context)
{}

void FunctionObject::check() const
{
    throw Error(name_ + " has no reference to check against");
}

} // namespace sph
