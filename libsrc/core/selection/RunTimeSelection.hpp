/*---------------------------------------------------------------------------*\
Description
    Run-time selection of models by a type word, as OpenFOAM's
    addToRunTimeSelectionTable: one table of constructors per family of
    models, keyed by the word that names the model in a dictionary. A
    model registers itself in its own .cpp with a static `Add` object;
    `New` fails at the keyword's file and line with the list of valid
    words (docs/userGuide.md, "7. Layout of the source", "Models").

    The constructors take the family's arguments Args... (usually the
    model's dictionary first), which they must not keep: a default model
    may be built from a temporary empty dictionary. A library whose models
    register themselves this way is linked as an OBJECT library or whole
    (libsrc/sph/CMakeLists.txt): from a static archive the linker drops
    object files nothing references, and the models with them.

Usage
    \verbatim
    // In the base's header: the family's table.
    class SolidMotion
    {
    public:
        using Selection = RunTimeSelection<SolidMotion, const Dictionary&>;
        ...
    };

    // In RigidRotation.cpp:
    const SolidMotion::Selection::Add<RigidRotation> addRigidRotation;

    // Where the model is needed:
    auto motion = SolidMotion::Selection::New(dict, {"type", "solid motion", "ownVelocity"}, dict);
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/dictionary/Dictionary.hpp"

#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace sph
{

template<class Base, class... Args>
class RunTimeSelection
{
public:
    using Constructor = std::unique_ptr<Base> (*)(Args...);

    //- Registers Type under Type::typeName (or the word given) at static
    //  initialisation.
    template<class Type>
    struct Add
    {
        explicit Add(const std::string& word = Type::typeName)
        {
            const Constructor make = [](Args... args) -> std::unique_ptr<Base>
            {
                return std::make_unique<Type>(std::forward<Args>(args)...);
            };
            // Two models under one word would leave one unreachable; this
            // runs before main, where an exception could not be reported.
            if (!table().emplace(word, make).second)
            {
                std::cerr << "RunTimeSelection: the type word '" << word
                          << "' is registered twice in one family\n";
                std::abort();
            }
        }
    };

    //- Where the type word is: dict's `keyword` entry, or deflt when the
    //  entry is absent and deflt is not empty; family names the kind of
    //  model in the error on an unknown word.
    struct Key
    {
        std::string keyword = "type";
        std::string family;
        std::string deflt;
    };

    //- The model named at key, constructed from args.
    static std::unique_ptr<Base> New(const Dictionary& dict, const Key& key, Args... args)
    {
        return constructor(dict, key)(std::forward<Args>(args)...);
    }

    //- The constructor New would call.
    static Constructor constructor(const Dictionary& dict, const Key& key)
    {
        const std::string word = key.deflt.empty() || dict.found(key.keyword)
            ? dict.get<std::string>(key.keyword) : key.deflt;
        const Constructor found = find(word);
        if (!found)
        {
            dict.fail(key.keyword,
                      "unknown " + key.family + " type '" + word + "'; valid types: " + wordList());
        }
        return found;
    }

    //- The constructor registered under word, or nullptr.
    static Constructor find(const std::string& word)
    {
        const auto found = table().find(word);
        return found == table().end() ? nullptr : found->second;
    }

    //- The registered words, sorted.
    static std::vector<std::string> words()
    {
        std::vector<std::string> result;
        for (const auto& entry : table()) result.push_back(entry.first);
        return result;
    }

    //- The registered words, sorted, separated by blanks.
    static std::string wordList()
    {
        std::string list;
        for (const auto& entry : table()) list += (list.empty() ? "" : " ") + entry.first;
        return list;
    }

private:
    static std::map<std::string, Constructor>& table()
    {
        // Function-local, so that it exists before the first registration
        // whatever the order of static initialisation.
        static std::map<std::string, Constructor> constructors;
        return constructors;
    }
};

} // namespace sph
