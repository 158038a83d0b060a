// Small text helpers shared by the core's and reduced1d's CSV readers.
#ifndef SEG_TEXT_HPP
#define SEG_TEXT_HPP

#include <string>

namespace seg
{

// s without leading and trailing blanks (space, tab, CR, LF).
inline std::string trim(const std::string& s)
{
    const char* blanks = " \t\r\n";
    const std::size_t b = s.find_first_not_of(blanks);
    if (b == std::string::npos)
    {
        return std::string();
    }
    const std::size_t e = s.find_last_not_of(blanks);
    return s.substr(b, e - b + 1);
}

} // namespace seg

#endif
