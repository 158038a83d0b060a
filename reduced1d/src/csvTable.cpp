#include "r1d/csvTable.hpp"
#include "seg/text.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "seg/errors.hpp"

namespace r1d
{

namespace
{

using seg::trim;

std::vector<std::string> split(const std::string& line)
{
    std::vector<std::string> out;
    std::string field;
    std::istringstream is(line);
    while (std::getline(is, field, ','))
    {
        out.push_back(trim(field));
    }
    if (!line.empty() && line.back() == ',')
    {
        out.push_back(std::string());
    }
    return out;
}

} // namespace

CsvTable CsvTable::read(const std::string& path)
{
    // bounded: /dev/zero is binary at byte 0, an endless stream stops at 64 MiB
    std::istringstream in(seg::readTextFile(path, ""));
    CsvTable t;
    t.path_ = path;
    std::string line;
    std::size_t n = 0;
    while (std::getline(in, line))
    {
        ++n;
        if (n == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0)
        {
            line.erase(0, 3);
        }
        if (trim(line).empty())
        {
            continue;
        }
        std::vector<std::string> f = split(trim(line));
        if (t.header_.empty())
        {
            t.header_ = f;
            continue;
        }
        if (f.size() != t.header_.size())
        {
            std::ostringstream os;
            os << path << " line " << n << ": " << f.size() << " fields, expected "
               << t.header_.size() << " as in the header";
            throw seg::InputError(os.str());
        }
        t.fields_.push_back(f);
        t.lines_.push_back(n);
    }
    if (in.bad())
    {
        throw seg::InputError(path + ": read error, expected a readable CSV file");
    }
    if (t.header_.empty())
    {
        throw seg::InputError(path + ": empty file, expected a CSV header and data rows");
    }
    return t;
}

int CsvTable::column(const std::string& name) const
{
    for (std::size_t k = 0; k < header_.size(); ++k)
    {
        if (header_[k] == name)
        {
            return static_cast<int>(k);
        }
    }
    return -1;
}

void CsvTable::requireColumns(const std::vector<std::string>& names, const std::string& expected) const
{
    std::string missing;
    for (const std::string& n : names)
    {
        if (column(n) < 0)
        {
            missing += (missing.empty() ? "" : ",") + n;
        }
    }
    if (!missing.empty())
    {
        throw seg::InputError(path_ + ": no column " + missing + ", expected " + expected);
    }
}

double CsvTable::number(std::size_t row, int col, bool allowNan) const
{
    const std::string& s = fields_[row][col];
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    const bool ok = !s.empty() && *end == '\0' && errno != ERANGE
                    && (std::isfinite(v) || (allowNan && std::isnan(v)));
    if (!ok)
    {
        std::ostringstream os;
        os << path_ << " line " << lines_[row] << ": " << header_[col] << " = '"
           << (s.size() > 40 ? s.substr(0, 40) + "..." : s) << "' is not a "
           << (allowNan ? "number" : "finite number");
        throw seg::InputError(os.str());
    }
    return v;
}

} // namespace r1d
