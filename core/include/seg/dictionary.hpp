// A reader of OpenFOAM-format dictionary files for the tools outside
// OpenFOAM: the materials/ files (reduced1d --material) and reduced1d-
// calibrate's fit file (reduced1d --fit-file). The same files are
// #include-able in a case's dictionaries, since they are OpenFOAM's format.
//
// Accepted: `keyword value...;` entries, sub-dictionaries `keyword { ... }`,
// lists of numbers `keyword (1 2 3);`, "strings" (with \" and \\), // and
// /* */ comments, the FoamFile header (read like any sub-dictionary). A
// later entry of the same keyword replaces the earlier one (OpenFOAM's
// rule). Not accepted (an error naming the line): #include and other
// directives, $macros, #calc (a material file holds plain numbers).
//
// Errors are seg::InputError with one line naming the file, the line and
// the entry (scoped: "muI/muS") and what was expected.
#ifndef SEG_DICTIONARY_HPP
#define SEG_DICTIONARY_HPP

#include <memory>
#include <string>
#include <vector>

namespace seg
{

class Dictionary
{
public:
    // The file's content (seg::readTextFile: bounded, no binary);
    // what names it in messages ("material file").
    static Dictionary readFile(const std::string& path, const std::string& what);
    // Text with the name `file` in messages.
    static Dictionary parse(const std::string& text, const std::string& file);

    bool found(const std::string& key) const;
    bool isDict(const std::string& key) const;
    // Keys in the file's order (a replaced entry at its first place).
    std::vector<std::string> keys() const;

    const Dictionary& subDict(const std::string& key) const;
    // One number; "FILE line N: entry 'scope/key' ..." on a missing entry,
    // a word, several values or a sub-dictionary.
    double getScalar(const std::string& key) const;
    // One word or string (quotes removed).
    std::string getWord(const std::string& key) const;
    // A list of numbers: (1 2 3).
    std::vector<double> getScalarList(const std::string& key) const;

    // "entry 'muI/muS'": the scoped name of key for messages.
    std::string entryName(const std::string& key) const;
    // "FILE line N" of the entry (of the dictionary when key is empty).
    std::string where(const std::string& key = "") const;
    const std::string& file() const { return file_; }

    struct Token
    {
        std::string text;
        bool quoted;
        int line;
    };

private:
    struct Entry
    {
        std::string key;
        int line;
        std::vector<Token> value;           // up to the ';' (empty for a sub-dictionary)
        std::shared_ptr<Dictionary> dict;   // a sub-dictionary
    };

    const Entry& entry(const std::string& key) const;
    static Dictionary parseTokens(const std::vector<Token>& t, std::size_t& k, const std::string& file,
                                  const std::string& scope, int line, bool top);

    std::string file_;
    std::string scope_;   // "" or "muI/"
    int line_ = 1;
    std::vector<Entry> entries_;
};

} // namespace seg

#endif
