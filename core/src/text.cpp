// Bounded reading of text input files (see the header).
#include "seg/text.hpp"

#include <fstream>
#include <sys/stat.h>

#include "seg/errors.hpp"

namespace seg
{

std::string readTextFile(const std::string& path, const std::string& what, std::size_t maxBytes)
{
    const std::string where = (what.empty() ? "" : what + " ") + path + ": ";
    struct stat st;
    if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    {
        throw InputError(where + "is a folder, expected a CSV file");
    }
    std::ifstream file(path.c_str(), std::ios::binary);
    if (!file)
    {
        throw InputError(where + "cannot open it for reading, expected a readable CSV file");
    }
    std::string content;
    char chunk[65536];
    while (file)
    {
        file.read(chunk, sizeof chunk);
        const std::size_t got = static_cast<std::size_t>(file.gcount());
        const std::size_t before = content.size();
        content.append(chunk, got);
        const std::size_t nul = content.find('\0', before);
        if (nul != std::string::npos)
        {
            throw InputError(where + "binary content (a NUL byte at byte " + std::to_string(nul)
                             + "), expected a text CSV file");
        }
        if (content.size() > maxBytes)
        {
            throw InputError(where + "more than " + std::to_string(maxBytes >> 20)
                             + " MiB, expected a CSV file (not a device or an endless stream)");
        }
    }
    if (file.bad())
    {
        throw InputError(where + "read error, expected a readable CSV file");
    }
    return content;
}

} // namespace seg
