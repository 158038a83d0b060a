// Segregation-velocity closures in pair form (see the header).
#include "seg/segregationVelocity.hpp"

#include <cmath>

#include "seg/errors.hpp"

namespace seg
{

double SegregationVelocityModel::scaleMoment
(
    const double* xi, const double* phi, int n
) const
{
    const int q = scaleMomentOrder();
    double M = 0.0;
    for (int b = 0; b < n; ++b)
    {
        M += q == 1 ? phi[b]*xi[b] : (q == -1 ? phi[b]/xi[b] : phi[b]);
    }
    return M;
}

double SegregationVelocityModel::sizeExcess
(
    double xiA, const double* xi, const double* phi, int n
) const
{
    const double M = scaleMoment(xi, phi, n);
    if (!(M > 0.0))
    {
        return 0.0;
    }
    double sum = 0.0;
    for (int b = 0; b < n; ++b)
    {
        sum += phi[b]*pairKernel(xiA, xi[b]);
    }
    return sum/M;
}

double LogRatioSegregationVelocity::pairKernel(double xiA, double xiB) const
{
    // difference of logs, not log of the ratio: exactly antisymmetric
    return std::log(xiA) - std::log(xiB);
}

std::vector<std::string> SegregationVelocityModel::typeNames()
{
    return {"marks2012", "harmonic", "logRatio"};
}

std::unique_ptr<SegregationVelocityModel>
SegregationVelocityModel::New(const std::string& name)
{
    std::unique_ptr<SegregationVelocityModel> model;
    if (name == "marks2012")
    {
        model.reset(new Marks2012SegregationVelocity);
    }
    else if (name == "harmonic")
    {
        model.reset(new HarmonicSegregationVelocity);
    }
    else if (name == "logRatio")
    {
        model.reset(new LogRatioSegregationVelocity);
    }
    else
    {
        std::string valid;
        for (const std::string& t : typeNames())
        {
            valid += (valid.empty() ? "" : ", ") + t;
        }
        throw InputError("unknown segregationVelocity type '" + name
                         + "' (valid types: " + valid + ")");
    }
    return model;
}

} // namespace seg
