// OpenFOAM-format dictionary files outside OpenFOAM (see the header).
#include "seg/dictionary.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sys/stat.h>

#include "seg/errors.hpp"
#include "seg/text.hpp"

namespace seg
{

namespace
{

std::string lineText(const std::string& file, int line)
{
    return file + " line " + std::to_string(line);
}

bool isPunctuation(char c)
{
    return c == '{' || c == '}' || c == '(' || c == ')' || c == ';';
}

std::vector<Dictionary::Token> tokenise(const std::string& s, const std::string& file)
{
    std::vector<Dictionary::Token> out;
    int line = 1;
    std::size_t i = 0;
    const std::size_t n = s.size();
    while (i < n)
    {
        const char c = s[i];
        if (c == '\n')
        {
            ++line;
            ++i;
        }
        else if (c == ' ' || c == '\t' || c == '\r')
        {
            ++i;
        }
        else if (c == '/' && i + 1 < n && s[i + 1] == '/')
        {
            while (i < n && s[i] != '\n')
            {
                ++i;
            }
        }
        else if (c == '/' && i + 1 < n && s[i + 1] == '*')
        {
            const int start = line;
            i += 2;
            while (i + 1 < n && !(s[i] == '*' && s[i + 1] == '/'))
            {
                line += s[i] == '\n';
                ++i;
            }
            if (i + 1 >= n)
            {
                throw InputError(lineText(file, start) + ": a /* comment is not closed, expected */");
            }
            i += 2;
        }
        else if (c == '"')
        {
            const int start = line;
            std::string text;
            ++i;
            while (i < n && s[i] != '"')
            {
                if (s[i] == '\\' && i + 1 < n)
                {
                    ++i;
                }
                line += s[i] == '\n';
                text += s[i++];
            }
            if (i >= n)
            {
                throw InputError(lineText(file, start) + ": a string is not closed, expected a closing \"");
            }
            ++i;
            out.push_back({text, true, start});
        }
        else if (isPunctuation(c))
        {
            out.push_back({std::string(1, c), false, line});
            ++i;
        }
        else
        {
            std::size_t j = i;
            while (j < n && !isPunctuation(s[j]) && s[j] != '"' && s[j] != ' ' && s[j] != '\t'
                   && s[j] != '\r' && s[j] != '\n'
                   && !(s[j] == '/' && j + 1 < n && (s[j + 1] == '/' || s[j + 1] == '*')))
            {
                ++j;
            }
            const std::string word = s.substr(i, j - i);
            if (word[0] == '#' || word[0] == '$')
            {
                throw InputError(lineText(file, line) + ": '" + word
                                 + "': directives and macros are not read here, expected plain entries "
                                   "(keyword value;)");
            }
            out.push_back({word, false, line});
            i = j;
        }
    }
    return out;
}

bool parseDouble(const std::string& s, double& v)
{
    errno = 0;
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return !s.empty() && *end == '\0' && errno != ERANGE && std::isfinite(v);
}

} // namespace

Dictionary Dictionary::parseTokens(const std::vector<Token>& t, std::size_t& k, const std::string& file,
                                   const std::string& scope, int line, bool top)
{
    Dictionary d;
    d.file_ = file;
    d.scope_ = scope;
    d.line_ = line;
    while (k < t.size())
    {
        const Token& key = t[k];
        if (!key.quoted && key.text == "}")
        {
            if (top)
            {
                throw InputError(lineText(file, key.line) + ": a '}' without its '{'");
            }
            ++k;
            return d;
        }
        if (key.quoted || isPunctuation(key.text[0]))
        {
            throw InputError(lineText(file, key.line) + ": '" + key.text + "' where a keyword was expected");
        }
        ++k;
        Entry e;
        e.key = key.text;
        e.line = key.line;
        if (k < t.size() && !t[k].quoted && t[k].text == "{")
        {
            ++k;
            e.dict = std::make_shared<Dictionary>(parseTokens(t, k, file, scope + key.text + "/", key.line, false));
        }
        else
        {
            int depth = 0;
            while (k < t.size() && !(depth == 0 && !t[k].quoted && t[k].text == ";"))
            {
                if (!t[k].quoted && (t[k].text == "{" || t[k].text == "}"))
                {
                    throw InputError(lineText(file, t[k].line) + ": entry '" + scope + key.text + "': a '"
                                     + t[k].text + "' before its ';', expected 'keyword value;'");
                }
                depth += !t[k].quoted && t[k].text == "(";
                depth -= !t[k].quoted && t[k].text == ")";
                if (depth < 0)
                {
                    throw InputError(lineText(file, t[k].line) + ": entry '" + scope + key.text
                                     + "': a ')' without its '('");
                }
                e.value.push_back(t[k++]);
            }
            if (k >= t.size())
            {
                throw InputError(lineText(file, key.line) + ": entry '" + scope + key.text
                                 + "' has no closing ';', expected 'keyword value;'");
            }
            ++k;   // the ';'
        }
        bool replaced = false;
        for (Entry& old : d.entries_)
        {
            if (old.key == e.key)
            {
                old = e;
                replaced = true;
            }
        }
        if (!replaced)
        {
            d.entries_.push_back(e);
        }
    }
    if (!top)
    {
        throw InputError(lineText(file, line) + ": sub-dictionary '" + scope.substr(0, scope.size() - 1)
                         + "' is not closed, expected a '}'");
    }
    return d;
}

Dictionary Dictionary::parse(const std::string& text, const std::string& file)
{
    const std::vector<Token> t = tokenise(text, file);
    std::size_t k = 0;
    return parseTokens(t, k, file, "", 1, true);
}

Dictionary Dictionary::readFile(const std::string& path, const std::string& what)
{
    struct stat st;
    if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    {
        throw InputError(what + " " + path + ": is a folder, expected a dictionary file");
    }
    return parse(readTextFile(path, what), path);
}

bool Dictionary::found(const std::string& key) const
{
    for (const Entry& e : entries_)
    {
        if (e.key == key)
        {
            return true;
        }
    }
    return false;
}

bool Dictionary::isDict(const std::string& key) const
{
    return found(key) && entry(key).dict;
}

std::vector<std::string> Dictionary::keys() const
{
    std::vector<std::string> k;
    for (const Entry& e : entries_)
    {
        k.push_back(e.key);
    }
    return k;
}

std::string Dictionary::entryName(const std::string& key) const
{
    return "entry '" + scope_ + key + "'";
}

std::string Dictionary::where(const std::string& key) const
{
    if (!key.empty() && found(key))
    {
        return lineText(file_, entry(key).line);
    }
    return lineText(file_, line_);
}

const Dictionary::Entry& Dictionary::entry(const std::string& key) const
{
    for (const Entry& e : entries_)
    {
        if (e.key == key)
        {
            return e;
        }
    }
    std::string in = scope_.empty() ? std::string("") : " in '" + scope_.substr(0, scope_.size() - 1) + "'";
    throw InputError(file_ + ": no " + entryName(key) + in + " (line " + std::to_string(line_)
                     + "), expected '" + key + " ...;'");
}

const Dictionary& Dictionary::subDict(const std::string& key) const
{
    const Entry& e = entry(key);
    if (!e.dict)
    {
        throw InputError(where(key) + ": " + entryName(key) + " is not a sub-dictionary, expected '" + key
                         + " { ... }'");
    }
    return *e.dict;
}

double Dictionary::getScalar(const std::string& key) const
{
    const Entry& e = entry(key);
    double v = 0.0;
    if (e.dict || e.value.size() != 1 || e.value[0].quoted || !parseDouble(e.value[0].text, v))
    {
        std::string got = e.dict ? "a sub-dictionary" : (e.value.empty() ? "nothing" : "'" + e.value[0].text + "'");
        if (!e.dict && e.value.size() > 1)
        {
            got = std::to_string(e.value.size()) + " values";
        }
        throw InputError(where(key) + ": " + entryName(key) + " is " + got + ", expected one finite number");
    }
    return v;
}

std::string Dictionary::getWord(const std::string& key) const
{
    const Entry& e = entry(key);
    if (e.dict || e.value.size() != 1)
    {
        const std::string got = e.dict ? std::string("a sub-dictionary") : std::to_string(e.value.size()) + " values";
        throw InputError(where(key) + ": " + entryName(key) + " is " + got + ", expected one word or \"string\"");
    }
    return e.value[0].text;
}

std::vector<double> Dictionary::getScalarList(const std::string& key) const
{
    const Entry& e = entry(key);
    const std::size_t n = e.value.size();
    const bool framed = !e.dict && n >= 2 && !e.value[0].quoted && e.value[0].text == "("
                        && !e.value[n - 1].quoted && e.value[n - 1].text == ")";
    if (!framed)
    {
        throw InputError(where(key) + ": " + entryName(key) + " is not a list, expected '" + key
                         + " (number number ...);'");
    }
    std::vector<double> v;
    for (std::size_t k = 1; k + 1 < n; ++k)
    {
        double x = 0.0;
        if (e.value[k].quoted || !parseDouble(e.value[k].text, x))
        {
            throw InputError(lineText(file_, e.value[k].line) + ": " + entryName(key) + ": '" + e.value[k].text
                             + "' is not a finite number, expected a list of numbers");
        }
        v.push_back(x);
    }
    return v;
}

} // namespace seg
