// Sieve-class particle size distribution: validation, moments, CSV reader.
#include "seg/psd.hpp"
#include "seg/text.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <utility>

#include <sys/stat.h>

#include "seg/errors.hpp"
#include "seg/numberText.hpp"

namespace seg
{

namespace
{

// A line as it can appear in a one-line message: bytes outside printable
// ASCII shown as \xNN, cut after 60 characters.
std::string printable(const std::string& s)
{
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        if (out.size() >= 60)
        {
            return out + "...";
        }
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c >= 32 && c < 127)
        {
            out += s[i];
        }
        else
        {
            static const char hex[] = "0123456789ABCDEF";
            out += "\\x";
            out += hex[c >> 4];
            out += hex[c & 15];
        }
    }
    return out;
}

using seg::trim;

// Strict conversion: the whole field must be a finite number.
bool parseNumber(const std::string& field, double& value)
{
    const std::string t = trim(field);
    if (t.empty())
    {
        return false;
    }
    errno = 0;
    char* end = nullptr;
    value = std::strtod(t.c_str(), &end);
    return errno == 0 && end == t.c_str() + t.size() && std::isfinite(value);
}

} // namespace

Psd::Psd(const std::vector<double>& diameters,
         const std::vector<double>& fractions,
         double sumTolerance)
{
    if (diameters.empty())
    {
        throw InputError("PSD: no size classes given (expected at least one)");
    }
    if (diameters.size() != fractions.size())
    {
        throw InputError("PSD: " + std::to_string(diameters.size()) + " diameters but "
                         + std::to_string(fractions.size())
                         + " volume fractions (expected one fraction per class)");
    }
    if (!(sumTolerance >= 0.0) || !std::isfinite(sumTolerance))
    {
        throw InputError("PSD: sum tolerance " + numberText(sumTolerance, 10)
                         + " is not a finite non-negative number");
    }

    std::vector<std::pair<double, double>> classes;
    classes.reserve(diameters.size());
    for (std::size_t i = 0; i < diameters.size(); ++i)
    {
        const double d = diameters[i];
        const double f = fractions[i];
        if (!std::isfinite(d) || !(d > 0.0))
        {
            throw InputError("PSD: class " + std::to_string(i) + " has diameter "
                             + numberText(d, 10) + " (expected a finite diameter > 0)");
        }
        if (!std::isfinite(f) || !(f >= 0.0))
        {
            throw InputError("PSD: class " + std::to_string(i) + " has volume fraction "
                             + numberText(f, 10) + " (expected a finite fraction >= 0)");
        }
        classes.push_back(std::make_pair(d, f));
    }

    std::stable_sort(classes.begin(), classes.end(),
                     [](const std::pair<double, double>& a, const std::pair<double, double>& b)
                     { return a.first < b.first; });
    for (std::size_t i = 1; i < classes.size(); ++i)
    {
        if (!(classes[i].first > classes[i - 1].first))
        {
            throw InputError("PSD: diameter " + numberText(classes[i].first, 10)
                             + " appears twice (expected distinct class diameters)");
        }
    }

    double sum = 0.0;
    for (const auto& c : classes)
    {
        sum += c.second;
    }
    if (!(std::fabs(sum - 1.0) <= sumTolerance))
    {
        throw InputError("PSD: volume fractions sum to " + numberText(sum, 10)
                         + " (expected 1 within " + numberText(sumTolerance, 10) + ")");
    }

    d_.reserve(classes.size());
    f_.reserve(classes.size());
    for (const auto& c : classes)
    {
        d_.push_back(c.first);
        f_.push_back(c.second / sum);   // renormalise: M_0 = 1 exactly
    }
}

Psd Psd::readCsv(const std::string& path, double sumTolerance)
{
    // bounded: /dev/zero is binary at byte 0, an endless stream stops at 64 MiB
    const std::string content = readTextFile(path, "PSD file");
    std::istringstream in(content);

    const std::string expectedHeader = "diameter_mm,volume_fraction";
    bool headerSeen = false;
    std::vector<double> diameters;
    std::vector<double> fractions;
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line))
    {
        ++lineNo;
        if (lineNo == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0)
        {
            line.erase(0, 3);   // a UTF-8 byte-order mark (spreadsheet export)
        }
        const std::string t = trim(line);
        if (t.empty() || t[0] == '#')
        {
            continue;
        }
        const std::string where = "PSD file " + path + ", line " + std::to_string(lineNo) + ": ";
        if (!headerSeen)
        {
            // Tolerate blanks around the column names.
            std::string compact;
            for (char c : t)
            {
                if (c != ' ' && c != '\t')
                {
                    compact += c;
                }
            }
            if (compact != expectedHeader)
            {
                throw InputError(where + "header '" + printable(t) + "' (expected '" + expectedHeader + "')");
            }
            headerSeen = true;
            continue;
        }
        const std::size_t comma = t.find(',');
        if (comma == std::string::npos || t.find(',', comma + 1) != std::string::npos)
        {
            throw InputError(where + "'" + printable(t) + "' (expected two comma-separated numbers)");
        }
        double d = 0.0;
        double f = 0.0;
        if (!parseNumber(t.substr(0, comma), d))
        {
            throw InputError(where + "diameter '" + printable(trim(t.substr(0, comma)))
                             + "' is not a finite number");
        }
        if (!parseNumber(t.substr(comma + 1), f))
        {
            throw InputError(where + "volume fraction '" + printable(trim(t.substr(comma + 1)))
                             + "' is not a finite number");
        }
        if (!(d > 0.0))
        {
            throw InputError(where + "diameter " + numberText(d, 10) + " (expected > 0)");
        }
        if (!(f >= 0.0))
        {
            throw InputError(where + "volume fraction " + numberText(f, 10) + " (expected >= 0)");
        }
        diameters.push_back(d);
        fractions.push_back(f);
    }
    if (in.bad())
    {
        throw InputError("PSD file " + path + ": read error after line " + std::to_string(lineNo));
    }
    if (!headerSeen)
    {
        throw InputError("PSD file " + path + ": no header line (expected '" + expectedHeader + "')");
    }
    if (diameters.empty())
    {
        throw InputError("PSD file " + path + ": no size classes after the header");
    }
    try
    {
        return Psd(diameters, fractions, sumTolerance);
    }
    catch (const InputError& e)
    {
        // Same message, with the file in place of the generic "PSD:" prefix.
        std::string what = e.what();
        const std::string prefix = "PSD: ";
        if (what.compare(0, prefix.size(), prefix) == 0)
        {
            what = what.substr(prefix.size());
        }
        throw InputError("PSD file " + path + ": " + what);
    }
}

std::size_t Psd::distinctClasses() const
{
    std::size_t count = 0;
    for (double f : f_)
    {
        if (f > 0.0)
        {
            ++count;
        }
    }
    return count;
}

double Psd::moment(int k) const
{
    double m = 0.0;
    for (std::size_t i = 0; i < d_.size(); ++i)
    {
        m += f_[i] * std::pow(d_[i], k);
    }
    return m;
}

std::vector<double> Psd::moments(int count) const
{
    if (count < 0)
    {
        throw InputError("PSD: requested " + std::to_string(count)
                         + " moments (expected a count >= 0)");
    }
    std::vector<double> m(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k)
    {
        m[static_cast<std::size_t>(k)] = moment(k);
    }
    return m;
}

} // namespace seg
