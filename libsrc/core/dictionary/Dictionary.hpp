/*---------------------------------------------------------------------------*\
Description
    An OpenFOAM-syntax dictionary (the FoamFile header, entries, nested
    sub-dictionaries, lists, #include, $ substitution, dimensioned values:
    docs/userGuide.md, "4. Dictionaries"). Entries keep their order and
    their source location. Every look-up is remembered, so after an
    application has read what it needs, unusedEntries() lists the keywords
    nothing asked for, with the closest keyword that was asked for (users
    mistype: `endtime` for `endTime`).

Usage
    \verbatim
    const auto dict = sph::Dictionary::fromFile(casePath/"system/controlDict");
    const double endTime = dict.get<double>("endTime");
    const int precision = dict.getOrDefault<int>("writePrecision", 6);
    const auto fmt = dict.getWord("writeFormat", {"ascii", "binary"}, "ascii");
    const sph::Dictionary& sub = dict.subDict("regions");
    for (const std::string& key : sub.keys()) { ... }
    sph::reportUnused(dict);   // warnings with suggestions
    \endverbatim

    Errors are sph::IOError naming file, line and keyword, e.g.
    "system/controlDict:12: keyword 'endTime': expected a scalar, found word 'ten'".
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/error/error.hpp"
#include "core/primitives/types.hpp"

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace sph
{

//- One lexical token of a primitive entry, with where it came from.
struct Token
{
    enum class Type
    {
        word,           // identifiers, also `on`, `uniform`, `List<scalar>`
        string,         // "quoted"; text holds the unquoted content
        number,         // text is the spelling, value the parsed number
        punctuation     // one of ( ) [ ] { } ; : , etc.; text is the char
    };

    Type type = Type::word;
    std::string text;
    double value = 0;
    bool isInteger = false;
    SourceLocation where;

    bool isPunct(char c) const
    {
        return type == Type::punctuation && text.size() == 1 && text[0] == c;
    }
    //- For messages: "word 'ten'", "number 3", "'('", "string \"a b\"".
    std::string describe() const;
};

class Dictionary;

//- A keyword and either a token stream or a sub-dictionary.
class Entry
{
public:
    std::string keyword;
    SourceLocation where;                 // location of the keyword
    std::vector<Token> tokens;            // for a primitive entry
    std::shared_ptr<Dictionary> dict;     // for a sub-dictionary entry

    bool isDict() const { return bool(dict); }
};

class Dictionary
{
public:
    //- Empty dictionary, named for messages.
    explicit Dictionary(std::string name = "<dictionary>");

    //- Copies are deep (sub-dictionaries are copied too). A copy, or the
    //  target of a move, is a top-level dictionary (parent() is nullptr)
    //  whose sub-dictionaries have it as their parent.
    Dictionary(const Dictionary& other);
    Dictionary(Dictionary&& other) noexcept;
    Dictionary& operator=(const Dictionary& other);
    Dictionary& operator=(Dictionary&& other) noexcept;
    ~Dictionary() = default;

    //- Read and parse a file. Throws IOError (file:line) on syntax errors,
    //  a missing file, or a missing #include.
    static Dictionary fromFile(const std::filesystem::path& file);

    //- Parse text; `name` stands for the file in messages and #include
    //  paths are relative to `includeDir`.
    static Dictionary fromString(const std::string& text,
                                 const std::string& name = "<string>",
                                 const std::filesystem::path& includeDir = ".");

    //- File name (as given) or scoped name ("controlDict/regions/disk").
    const std::string& name() const { return name_; }
    //- Where the dictionary itself starts (its keyword, or the file).
    const SourceLocation& where() const { return where_; }
    const Dictionary* parent() const { return parent_; }

    // Structure

    //- Keywords in file order (not counting FoamFile).
    std::vector<std::string> keys() const;
    bool found(const std::string& keyword) const;
    bool isDict(const std::string& keyword) const;
    //- The entry, or nullptr. Marks the keyword as read.
    const Entry* findEntry(const std::string& keyword) const;
    //- The entry. Throws IOError "keyword 'x' is missing" (with the closest
    //  present keyword as a suggestion).
    const Entry& entry(const std::string& keyword) const;
    const Dictionary& subDict(const std::string& keyword) const;
    const Dictionary* findDict(const std::string& keyword) const;
    //- The FoamFile header, or nullptr.
    const Dictionary* header() const;

    // Typed look-ups. T is one of: double, int (label), long, bool,
    // std::string (word or quoted string), Vector3, std::vector<double>,
    // std::vector<int>, std::vector<std::string>, std::vector<Vector3>.
    // Throw IOError naming the entry's file and line and what was expected.

    template<class T> T get(const std::string& keyword) const;
    template<class T> T getOrDefault(const std::string& keyword,
                                     const T& deflt) const;
    template<class T> std::optional<T> getOptional(const std::string& keyword) const;

    //- A word from a fixed set; the error lists the valid words.
    std::string getWord(const std::string& keyword,
                        std::initializer_list<std::string> allowed) const;
    std::string getWord(const std::string& keyword,
                        std::initializer_list<std::string> allowed,
                        const std::string& deflt) const;

    //- A scalar that must satisfy lo <= value <= hi (either bound optional).
    double getScalarInRange(const std::string& keyword,
                            std::optional<double> lo,
                            std::optional<double> hi) const;

    //- Throw an IOError located at the entry (or at this dictionary if the
    //  keyword is absent). For checks the dictionary cannot do itself.
    [[noreturn]] void fail(const std::string& keyword,
                           const std::string& message) const;

    // Unused-keyword report

    struct Unused
    {
        SourceLocation where;
        std::string scope;         // e.g. "controlDict" or "particleSetupDict/regions/disk"
        std::string keyword;
        std::string suggestion;    // closest keyword that was looked up, or ""
    };

    //- Entries (recursively) that no look-up touched. FoamFile is exempt.
    std::vector<Unused> unusedEntries() const;

    //- keyword and what it holds are another reader's (controlDict's
    //  functions): never reported unused here.
    void readElsewhere(const std::string& keyword) const { elsewhere_.insert(keyword); }

    // Building (used by the parser and by code that writes dictionaries)

    //- Append or replace an entry; returns it.
    Entry& set(Entry e);
    void add(const std::string& keyword, const std::string& valueText);
    Dictionary& addDict(const std::string& keyword);

private:
    friend class DictionaryParser;

    std::string name_;
    SourceLocation where_;
    const Dictionary* parent_ = nullptr;
    std::vector<Entry> entries_;
    std::shared_ptr<Dictionary> header_;

    // Look-up bookkeeping for the unused-keyword report.
    mutable std::set<std::string> queried_;
    mutable std::set<std::string> read_;
    mutable std::set<std::string> elsewhere_;

    const Entry* lookup(const std::string& keyword) const;
    void reparent();
};

//- Print one warning per unused entry (file:line, keyword, suggestion).
//  Returns how many were found.
std::size_t reportUnused(const Dictionary& dict);

//- Levenshtein distance, for "did you mean" suggestions.
std::size_t editDistance(const std::string& a, const std::string& b);

} // namespace sph
