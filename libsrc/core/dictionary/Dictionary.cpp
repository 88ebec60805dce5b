#include "core/dictionary/Dictionary.hpp"
#include "core/dictionary/DictionaryParser.hpp"
#include "core/dictionary/Tokenizer.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace sph
{

namespace
{

std::string lowerCase(std::string s)
{
    for (char& c : s)
    {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return s;
}

//- The candidate that differs from keyword only in case, else the nearest
//  one within maxDistance edits, else "".
template<class Container>
std::string closestKeyword(const std::string& keyword, const Container& candidates,
                           std::size_t maxDistance)
{
    const std::string lower = lowerCase(keyword);
    std::string best;
    std::size_t bestDistance = maxDistance + 1;
    for (const std::string& c : candidates)
    {
        if (c == keyword)
        {
            continue;
        }
        if (lowerCase(c) == lower)
        {
            return c;
        }
        const std::size_t d = editDistance(keyword, c);
        if (d < bestDistance)
        {
            best = c;
            bestDistance = d;
        }
    }
    return best;
}

std::string formatScalar(double v)
{
    std::ostringstream os;
    os << std::setprecision(15) << v;
    return os.str();
}

//- Index of the first value token: skips the dimensions of
//  `[0 2 -1 0 0 0 0] 1e-6` and `nu [m^2/s] 1e-6`.
std::size_t valueStart(const std::vector<Token>& tokens)
{
    std::size_t open = 0;
    if (tokens.size() > 1 && tokens[0].type == Token::Type::word && tokens[1].isPunct('['))
    {
        open = 1;
    }
    if (open >= tokens.size() || !tokens[open].isPunct('['))
    {
        return 0;
    }
    for (std::size_t i = open + 1; i < tokens.size(); ++i)
    {
        if (tokens[i].isPunct(']'))
        {
            return i + 1 < tokens.size() ? i + 1 : 0;
        }
    }
    return 0;
}

//- Reads one typed value from a primitive entry's tokens, with messages
//  that name the entry and the offending token.
class ValueReader
{
public:
    explicit ValueReader(const Entry& entry)
    :
        entry_(entry),
        pos_(valueStart(entry.tokens))
    {}

    const Token* peek() const
    {
        return pos_ < entry_.tokens.size() ? &entry_.tokens[pos_] : nullptr;
    }

    const Token& take(const std::string& expected)
    {
        if (!peek())
        {
            fail(lastWhere(), "expected " + expected + ", found nothing");
        }
        return entry_.tokens[pos_++];
    }

    [[noreturn]] void fail(const SourceLocation& where, const std::string& message) const
    {
        throw IOError(where, entry_.keyword, message);
    }

    [[noreturn]] void expected(const std::string& what, const Token& found) const
    {
        fail(found.where, "expected " + what + ", found " + found.describe());
    }

    //- Nothing may follow the value. Extra tokens on a later line mostly
    //  mean a missing ';', so that is reported at the value's last line.
    void expectEnd() const
    {
        const Token* extra = peek();
        if (!extra)
        {
            return;
        }
        const Token& last = entry_.tokens[pos_ - 1];
        if (extra->where.file == last.where.file && extra->where.line > last.where.line)
        {
            fail(last.where, "expected ';' after " + last.describe() + " (found "
                + extra->describe() + " on line " + std::to_string(extra->where.line) + ")");
        }
        fail(extra->where, "unexpected " + extra->describe() + " after the value");
    }

private:
    const Entry& entry_;
    std::size_t pos_;

    SourceLocation lastWhere() const
    {
        return pos_ > 0 ? entry_.tokens[pos_ - 1].where : entry_.where;
    }
};


// What each type is called in messages.
template<class T> struct ValueKind;
template<> struct ValueKind<double>
{
    static std::string what() { return "a scalar"; }
};
template<> struct ValueKind<int>
{
    static std::string what() { return "a label (integer)"; }
};
template<> struct ValueKind<long>
{
    static std::string what() { return "an integer"; }
};
template<> struct ValueKind<bool>
{
    static std::string what() { return "a switch (on/off, yes/no, true/false, y/n)"; }
};
template<> struct ValueKind<std::string>
{
    static std::string what() { return "a word or string"; }
};
template<> struct ValueKind<Vector3>
{
    static std::string what() { return "a vector (x y z)"; }
};
template<class T> struct ValueKind<std::vector<T>>
{
    static std::string what() { return "a list of " + ValueKind<T>::what().substr(2); }
};


void readInto(ValueReader& r, double& value)
{
    const Token& t = r.take(ValueKind<double>::what());
    if (t.type != Token::Type::number)
    {
        r.expected(ValueKind<double>::what(), t);
    }
    value = t.value;
}

template<class Int>
void readInteger(ValueReader& r, Int& value)
{
    const std::string what = ValueKind<Int>::what();
    const Token& t = r.take(what);
    if (t.type != Token::Type::number || !t.isInteger)
    {
        r.expected(what, t);
    }
    const long long v = std::stoll(t.text);
    if (v < std::numeric_limits<Int>::min() || v > std::numeric_limits<Int>::max())
    {
        r.fail(t.where, "expected " + what + ", found number " + t.text + " (out of range)");
    }
    value = static_cast<Int>(v);
}

void readInto(ValueReader& r, int& value)
{
    readInteger(r, value);
}

void readInto(ValueReader& r, long& value)
{
    readInteger(r, value);
}

void readInto(ValueReader& r, bool& value)
{
    const Token& t = r.take(ValueKind<bool>::what());
    if (t.type == Token::Type::word)
    {
        for (const char* yes : {"on", "yes", "true", "y"})
        {
            if (t.text == yes)
            {
                value = true;
                return;
            }
        }
        for (const char* no : {"off", "no", "false", "n"})
        {
            if (t.text == no)
            {
                value = false;
                return;
            }
        }
    }
    r.expected(ValueKind<bool>::what(), t);
}

void readInto(ValueReader& r, std::string& value)
{
    const Token& t = r.take(ValueKind<std::string>::what());
    if (t.type != Token::Type::word && t.type != Token::Type::string)
    {
        r.expected(ValueKind<std::string>::what(), t);
    }
    value = t.text;
}

void readInto(ValueReader& r, Vector3& value)
{
    const std::string what = ValueKind<Vector3>::what();
    const Token& open = r.take(what);
    if (!open.isPunct('('))
    {
        r.expected(what, open);
    }
    std::vector<double> components;
    while (true)
    {
        const Token& t = r.take("')' closing the vector");
        if (t.isPunct(')'))
        {
            break;
        }
        if (t.type != Token::Type::number)
        {
            r.expected("a number in " + what, t);
        }
        components.push_back(t.value);
    }
    if (components.size() != 3)
    {
        r.fail(open.where, "expected " + what + " of 3 numbers, found "
            + std::to_string(components.size()));
    }
    value = Vector3(components[0], components[1], components[2]);
}

//- `(a b c)`, `N(a b c)` or `N{a}`.
template<class T>
void readInto(ValueReader& r, std::vector<T>& value)
{
    const std::string what = ValueKind<std::vector<T>>::what();
    const Token* size = nullptr;
    if (r.peek() && r.peek()->type == Token::Type::number)
    {
        size = &r.take(what);
        if (!size->isInteger || size->value < 0)
        {
            r.expected("a list size", *size);
        }
    }

    const Token& open = r.take(what);
    value.clear();
    if (open.isPunct('{') && size)
    {
        T element{};
        readInto(r, element);
        const Token& close = r.take("'}' closing the uniform list");
        if (!close.isPunct('}'))
        {
            r.expected("'}' closing the uniform list", close);
        }
        value.assign(static_cast<std::size_t>(size->value), element);
        return;
    }
    if (!open.isPunct('('))
    {
        r.expected(what, open);
    }
    while (!(r.peek() && r.peek()->isPunct(')')))
    {
        if (!r.peek())
        {
            r.fail(open.where, "expected ')' closing the list opened here");
        }
        T element{};
        readInto(r, element);
        value.push_back(std::move(element));
    }
    r.take("')'");
    if (size && static_cast<std::size_t>(size->value) != value.size())
    {
        r.fail(size->where, "list size " + size->text + " does not match the "
            + std::to_string(value.size()) + " elements given");
    }
}


template<class T>
T convertEntry(const Entry& entry)
{
    if (entry.isDict())
    {
        throw IOError(entry.where, entry.keyword,
            "expected " + ValueKind<T>::what() + ", found a sub-dictionary");
    }
    ValueReader reader(entry);
    T value{};
    readInto(reader, value);
    reader.expectEnd();
    return value;
}

//- Where the value of a primitive entry starts, for messages about it.
const SourceLocation& valueWhere(const Entry& entry)
{
    const std::size_t start = valueStart(entry.tokens);
    return start < entry.tokens.size() ? entry.tokens[start].where : entry.where;
}

void checkWord(const Entry& entry, const std::string& word,
               std::initializer_list<std::string> allowed)
{
    if (std::find(allowed.begin(), allowed.end(), word) != allowed.end())
    {
        return;
    }
    std::string valid;
    for (const std::string& a : allowed)
    {
        valid += (valid.empty() ? "" : ", ") + a;
    }
    throw IOError(valueWhere(entry), entry.keyword,
        "unknown word '" + word + "'; valid words are: " + valid);
}

} // namespace


std::string Token::describe() const
{
    switch (type)
    {
        case Type::word:   return "word '" + text + "'";
        case Type::string: return "string \"" + text + "\"";
        case Type::number: return "number " + text;
        case Type::punctuation: break;
    }
    return "'" + text + "'";
}


Dictionary::Dictionary(std::string name)
:
    name_(std::move(name)),
    where_{name_, 0}
{}


Dictionary::Dictionary(const Dictionary& other)
:
    name_(other.name_),
    where_(other.where_),
    entries_(other.entries_),
    header_(other.header_ ? std::make_shared<Dictionary>(*other.header_) : nullptr),
    queried_(other.queried_),
    read_(other.read_),
    elsewhere_(other.elsewhere_)
{
    for (Entry& e : entries_)
    {
        if (e.dict)
        {
            e.dict = std::make_shared<Dictionary>(*e.dict);
        }
    }
    reparent();
}


Dictionary::Dictionary(Dictionary&& other) noexcept
:
    name_(std::move(other.name_)),
    where_(std::move(other.where_)),
    entries_(std::move(other.entries_)),
    header_(std::move(other.header_)),
    queried_(std::move(other.queried_)),
    read_(std::move(other.read_)),
    elsewhere_(std::move(other.elsewhere_))
{
    reparent();
}


Dictionary& Dictionary::operator=(const Dictionary& other)
{
    if (this != &other)
    {
        *this = Dictionary(other);
    }
    return *this;
}


Dictionary& Dictionary::operator=(Dictionary&& other) noexcept
{
    if (this != &other)
    {
        name_ = std::move(other.name_);
        where_ = std::move(other.where_);
        parent_ = nullptr;
        entries_ = std::move(other.entries_);
        header_ = std::move(other.header_);
        queried_ = std::move(other.queried_);
        read_ = std::move(other.read_);
        elsewhere_ = std::move(other.elsewhere_);
        reparent();
    }
    return *this;
}


void Dictionary::reparent()
{
    for (Entry& e : entries_)
    {
        if (e.dict)
        {
            e.dict->parent_ = this;
        }
    }
    if (header_)
    {
        header_->parent_ = this;
    }
}


Dictionary Dictionary::fromFile(const std::filesystem::path& file)
{
    std::error_code ec;
    std::ifstream in;
    if (std::filesystem::is_regular_file(file, ec))
    {
        in.open(file, std::ios::binary);
    }
    if (!in.is_open())
    {
        throw IOError({file.string(), 0}, "", "cannot open file");
    }
    std::ostringstream text;
    text << in.rdbuf();

    Dictionary dict(file.string());
    DictionaryParser::parse(dict, text.str(), file.string(), file.parent_path());
    return dict;
}


Dictionary Dictionary::fromString
(
    const std::string& text,
    const std::string& name,
    const std::filesystem::path& includeDir
)
{
    Dictionary dict(name);
    DictionaryParser::parse(dict, text, name, includeDir);
    return dict;
}


std::vector<std::string> Dictionary::keys() const
{
    std::vector<std::string> result;
    result.reserve(entries_.size());
    for (const Entry& e : entries_)
    {
        result.push_back(e.keyword);
    }
    return result;
}


const Entry* Dictionary::lookup(const std::string& keyword) const
{
    queried_.insert(keyword);
    const Entry* e = DictionaryParser::find(*this, keyword);
    if (e)
    {
        read_.insert(keyword);
    }
    return e;
}


bool Dictionary::found(const std::string& keyword) const
{
    return lookup(keyword) != nullptr;
}


bool Dictionary::isDict(const std::string& keyword) const
{
    const Entry* e = lookup(keyword);
    return e && e->isDict();
}


const Entry* Dictionary::findEntry(const std::string& keyword) const
{
    return lookup(keyword);
}


const Entry& Dictionary::entry(const std::string& keyword) const
{
    if (const Entry* e = lookup(keyword))
    {
        return *e;
    }
    std::string message = "keyword '" + keyword + "' is missing in " + name_;
    const std::string suggestion = closestKeyword(keyword, keys(), 2);
    if (!suggestion.empty())
    {
        message += " (did you mean '" + suggestion + "'?)";
    }
    throw IOError(where_, "", message);
}


const Dictionary& Dictionary::subDict(const std::string& keyword) const
{
    const Entry& e = entry(keyword);
    if (!e.isDict())
    {
        throw IOError(e.where, keyword, "expected a sub-dictionary, found a primitive entry");
    }
    return *e.dict;
}


const Dictionary* Dictionary::findDict(const std::string& keyword) const
{
    const Entry* e = lookup(keyword);
    return e && e->isDict() ? e->dict.get() : nullptr;
}


const Dictionary* Dictionary::header() const
{
    return header_.get();
}


template<class T>
T Dictionary::get(const std::string& keyword) const
{
    return convertEntry<T>(entry(keyword));
}


template<class T>
T Dictionary::getOrDefault(const std::string& keyword, const T& deflt) const
{
    const Entry* e = lookup(keyword);
    return e ? convertEntry<T>(*e) : deflt;
}


template<class T>
std::optional<T> Dictionary::getOptional(const std::string& keyword) const
{
    const Entry* e = lookup(keyword);
    if (!e)
    {
        return std::nullopt;
    }
    return convertEntry<T>(*e);
}


std::string Dictionary::getWord
(
    const std::string& keyword,
    std::initializer_list<std::string> allowed
) const
{
    const Entry& e = entry(keyword);
    const std::string word = convertEntry<std::string>(e);
    checkWord(e, word, allowed);
    return word;
}


std::string Dictionary::getWord
(
    const std::string& keyword,
    std::initializer_list<std::string> allowed,
    const std::string& deflt
) const
{
    const Entry* e = lookup(keyword);
    if (!e)
    {
        return deflt;
    }
    const std::string word = convertEntry<std::string>(*e);
    checkWord(*e, word, allowed);
    return word;
}


double Dictionary::getScalarInRange
(
    const std::string& keyword,
    std::optional<double> lo,
    std::optional<double> hi
) const
{
    const Entry& e = entry(keyword);
    const double value = convertEntry<double>(e);
    if ((lo && value < *lo) || (hi && value > *hi))
    {
        const std::string range =
            lo && hi ? "in [" + formatScalar(*lo) + ", " + formatScalar(*hi) + "]"
          : lo ? ">= " + formatScalar(*lo)
          : "<= " + formatScalar(*hi);
        throw IOError(valueWhere(e), keyword, "value " + formatScalar(value)
            + " is out of range: expected a value " + range);
    }
    return value;
}


void Dictionary::fail(const std::string& keyword, const std::string& message) const
{
    const Entry* e = lookup(keyword);
    throw IOError(e ? e->where : where_, keyword, message);
}


std::vector<Dictionary::Unused> Dictionary::unusedEntries() const
{
    std::vector<Unused> result;
    for (const Entry& e : entries_)
    {
        if (elsewhere_.count(e.keyword)) continue;
        if (!read_.count(e.keyword))
        {
            result.push_back({e.where, name_, e.keyword, closestKeyword(e.keyword, queried_, 3)});
        }
        else if (e.isDict())
        {
            std::vector<Unused> inner = e.dict->unusedEntries();
            result.insert(result.end(), inner.begin(), inner.end());
        }
    }
    return result;
}


Entry& Dictionary::set(Entry e)
{
    // A sub-dictionary is copied: one dictionary has one parent.
    if (e.dict)
    {
        e.dict = std::make_shared<Dictionary>(*e.dict);
    }
    return DictionaryParser::insert(*this, std::move(e), false);
}


void Dictionary::add(const std::string& keyword, const std::string& valueText)
{
    Entry e;
    e.keyword = keyword;
    e.where = where_;
    e.tokens = tokenize(valueText, name_);
    for (Token& t : e.tokens)
    {
        if (t.isPunct(';'))
        {
            throw IOError(where_, keyword, "a value cannot contain ';': " + valueText);
        }
        t.where = where_;
    }
    DictionaryParser::insert(*this, std::move(e), false);
}


Dictionary& Dictionary::addDict(const std::string& keyword)
{
    if (const Entry* existing = DictionaryParser::find(*this, keyword))
    {
        if (existing->isDict())
        {
            return *existing->dict;
        }
    }
    Entry e;
    e.keyword = keyword;
    e.where = where_;
    e.dict = std::make_shared<Dictionary>();
    e.dict->where_ = where_;
    return *DictionaryParser::insert(*this, std::move(e), false).dict;
}


std::size_t reportUnused(const Dictionary& dict)
{
    const std::vector<Dictionary::Unused> unused = dict.unusedEntries();
    for (const Dictionary::Unused& u : unused)
    {
        warning(u.where, u.keyword, u.suggestion.empty()
            ? "is not used"
            : "is not used (did you mean '" + u.suggestion + "'?)");
    }
    return unused.size();
}


std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> previous(b.size() + 1);
    std::vector<std::size_t> current(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
    {
        previous[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        current[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t substitution = previous[j - 1] + (a[i - 1] != b[j - 1]);
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
        }
        std::swap(previous, current);
    }
    return previous[b.size()];
}


// The look-ups exist for these types only (declared in the header).
#define SPH_DICTIONARY_LOOKUPS(T)                                              \
    template T Dictionary::get<T>(const std::string&) const;                   \
    template T Dictionary::getOrDefault<T>(const std::string&, const T&) const;\
    template std::optional<T> Dictionary::getOptional<T>(const std::string&) const;

SPH_DICTIONARY_LOOKUPS(double)
SPH_DICTIONARY_LOOKUPS(int)
SPH_DICTIONARY_LOOKUPS(long)
SPH_DICTIONARY_LOOKUPS(bool)
SPH_DICTIONARY_LOOKUPS(std::string)
SPH_DICTIONARY_LOOKUPS(Vector3)
SPH_DICTIONARY_LOOKUPS(std::vector<double>)
SPH_DICTIONARY_LOOKUPS(std::vector<int>)
SPH_DICTIONARY_LOOKUPS(std::vector<std::string>)
SPH_DICTIONARY_LOOKUPS(std::vector<Vector3>)

#undef SPH_DICTIONARY_LOOKUPS

} // namespace sph
