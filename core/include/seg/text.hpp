// Small text helpers shared by the core's and reduced1d's CSV readers.
#ifndef SEG_TEXT_HPP
#define SEG_TEXT_HPP

#include <cstddef>
#include <string>

namespace seg
{

// The largest input file the readers accept: 64 MiB, a thousand times a
// DEM run's velocity.csv (the PSD files are a few hundred bytes).
const std::size_t maxTextFileBytes = std::size_t(64) << 20;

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

// The whole content of the text file at `path`, read in bounded chunks:
// throws InputError "<what> <path>: ..." for a folder, a file that cannot be
// opened, a NUL byte (binary content, e.g. /dev/zero: found in the first
// chunk, not after gigabytes) or more than maxBytes (e.g. an endless
// device or pipe). what: "PSD file", "kinematics file", ...
std::string readTextFile(const std::string& path, const std::string& what,
                         std::size_t maxBytes = maxTextFileBytes);

} // namespace seg

#endif
