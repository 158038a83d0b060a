#include "r1d/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "r1d/csvTable.hpp"
#include "seg/errors.hpp"

namespace r1d
{

namespace
{

// Linear interpolation in ascending x, held constant outside.
double linear(const std::vector<double>& x, const std::vector<double>& y, double at)
{
    if (at <= x.front())
    {
        return y.front();
    }
    if (at >= x.back())
    {
        return y.back();
    }
    const std::size_t k = std::upper_bound(x.begin(), x.end(), at) - x.begin();
    const double s = (at - x[k - 1]) / (x[k] - x[k - 1]);
    return y[k - 1] + s * (y[k] - y[k - 1]);
}

} // namespace

Kinematics Kinematics::readCsv(const std::string& path)
{
    const CsvTable table = CsvTable::read(path);
    const std::string what = "a kinematics file with columns t_s,z_m,u_m_s";
    table.requireColumns({"t_s", "z_m", "u_m_s"}, what);
    const int ct = table.column("t_s"), cz = table.column("z_m"), cu = table.column("u_m_s");
    std::vector<double> times;
    std::vector<std::vector<double>> z, u;
    std::vector<std::size_t> firstLine;
    for (std::size_t r = 0; r < table.rows(); ++r)
    {
        const double t = table.number(r, ct);
        const double zz = table.number(r, cz);
        const double uu = table.number(r, cu, true);
        std::ostringstream at;
        at << path << " line " << table.line(r) << ": ";
        if (t < 0.0)
        {
            throw seg::InputError(at.str() + "t_s = " + table.text(r, ct)
                                  + " is negative, expected times >= 0");
        }
        if (zz < 0.0)
        {
            throw seg::InputError(at.str() + "z_m = " + table.text(r, cz)
                                  + " is below the base, expected z >= 0");
        }
        if (times.empty() || t != times.back())
        {
            if (!times.empty() && t < times.back())
            {
                throw seg::InputError(at.str() + "t_s = " + table.text(r, ct)
                                      + " after a later time, expected rows grouped by ascending time");
            }
            times.push_back(t);
            z.emplace_back();
            u.emplace_back();
            firstLine.push_back(table.line(r));
        }
        if (std::isnan(uu))
        {
            continue;
        }
        if (!z.back().empty() && !(zz > z.back().back()))
        {
            throw seg::InputError(at.str() + "z_m = " + table.text(r, cz)
                                  + " is not above the previous z of this time, expected z strictly "
                                    "increasing within each time (monotone profiles)");
        }
        z.back().push_back(zz);
        u.back().push_back(uu);
    }
    if (times.empty())
    {
        throw seg::InputError(path + ": no data rows, expected " + what);
    }
    for (std::size_t k = 0; k < times.size(); ++k)
    {
        if (z[k].size() < 2)
        {
            std::ostringstream os;
            os << path << " line " << firstLine[k] << ": time " << times[k] << " s has "
               << z[k].size() << " point(s) with a velocity, expected at least 2 per time";
            throw seg::InputError(os.str());
        }
    }
    return Kinematics(times, z, u, path);
}

Kinematics::Kinematics(const std::vector<double>& times,
                       const std::vector<std::vector<double>>& z,
                       const std::vector<std::vector<double>>& u,
                       const std::string& source)
    : source_(source), t_(times), z_(z), u_(u), depth_(0.0), zMin_(0.0)
{
    if (t_.empty() || z_.size() != t_.size() || u_.size() != t_.size())
    {
        throw seg::InputError(source + ": no profiles, expected at least one time");
    }
    for (std::size_t k = 0; k < t_.size(); ++k)
    {
        if (k > 0 && !(t_[k] > t_[k - 1]))
        {
            throw seg::InputError(source + ": times not strictly ascending");
        }
        if (z_[k].size() < 2 || u_[k].size() != z_[k].size())
        {
            throw seg::InputError(source + ": a profile needs at least two points");
        }
        std::vector<double> mid, slope;
        for (std::size_t m = 0; m + 1 < z_[k].size(); ++m)
        {
            const double dz = z_[k][m + 1] - z_[k][m];
            if (!(dz > 0.0))
            {
                throw seg::InputError(source + ": z not strictly ascending");
            }
            mid.push_back(0.5 * (z_[k][m] + z_[k][m + 1]));
            slope.push_back(std::fabs(u_[k][m + 1] - u_[k][m]) / dz);
        }
        zMid_.push_back(mid);
        slope_.push_back(slope);
        depth_ = std::max(depth_, z_[k].back());
        zMin_ = k == 0 ? z_[k].front() : std::min(zMin_, z_[k].front());
    }
}

void Kinematics::requireDepth(double depth, const std::string& flag) const
{
    if (depth > depth_ || !(depth > zMin_))
    {
        std::ostringstream os;
        os << flag << " " << depth << ": " << (depth > depth_ ? "above" : "below") << " the data of "
           << source_ << " (z from " << zMin_ << " to " << depth_ << " m), expected a depth in (" << zMin_
           << ", " << depth_ << "] m (or no " << flag << ": the file's largest z, " << depth_ << " m)";
        throw seg::InputError(os.str());
    }
}

double Kinematics::atTime(std::size_t k, double z, bool shear) const
{
    return shear ? linear(zMid_[k], slope_[k], z) : linear(z_[k], u_[k], z);
}

double Kinematics::interpolate(double z, double t, bool shear) const
{
    if (t <= t_.front())
    {
        return atTime(0, z, shear);
    }
    if (t >= t_.back())
    {
        return atTime(t_.size() - 1, z, shear);
    }
    const std::size_t k = std::upper_bound(t_.begin(), t_.end(), t) - t_.begin();
    const double s = (t - t_[k - 1]) / (t_[k] - t_[k - 1]);
    return (1.0 - s) * atTime(k - 1, z, shear) + s * atTime(k, z, shear);
}

double Kinematics::shearRate(double z, double t) const
{
    return interpolate(z, t, true);
}

double Kinematics::velocity(double z, double t) const
{
    return interpolate(z, t, false);
}

} // namespace r1d
