#include "r1d/figures.hpp"

#include <cstdlib>
#include <sstream>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace r1d
{

namespace
{

bool exists(const std::string& path)
{
    struct stat st;
    return ::stat(path.c_str(), &st) == 0;
}

std::string shellQuote(const std::string& s)
{
    std::string q = "'";
    for (char c : s)
    {
        if (c == '\'')
        {
            q += "'\\''";
        }
        else
        {
            q += c;
        }
    }
    return q + "'";
}

} // namespace

std::string makeFigures(const std::string& python, const std::string& script, const std::string& dir)
{
    if (::access(python.c_str(), X_OK) != 0)
    {
        return "no figures: " + python + " not found (CSV files written)";
    }
    if (!exists(script))
    {
        return "no figures: plotting script " + script + " not found (CSV files written)";
    }
    const std::string cmd = shellQuote(python) + " " + shellQuote(script) + " " + shellQuote(dir);
    const int status = std::system(cmd.c_str());
    if (status == -1 || !WIFEXITED(status))
    {
        return "no figures: could not run " + python;
    }
    const int code = WEXITSTATUS(status);
    if (code == 3)
    {
        return "no figures: matplotlib is not installed for " + python + " (CSV files written)";
    }
    if (code != 0)
    {
        std::ostringstream os;
        os << "no figures: the plotting script failed with exit code " << code << " (CSV files written)";
        return os.str();
    }
    return "";
}

} // namespace r1d
