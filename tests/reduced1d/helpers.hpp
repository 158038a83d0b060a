// Shared set-up of the reduced1d tests.
#ifndef R1D_TEST_HELPERS_HPP
#define R1D_TEST_HELPERS_HPP

#include <cmath>
#include <vector>

#include "r1d/grid.hpp"
#include "r1d/model.hpp"
#include "r1d/population.hpp"
#include "r1d/prediction.hpp"
#include "seg/errors.hpp"
#include "seg/psd.hpp"

namespace r1dtest
{

// The paper's 10-class PSD (data/seed_psd_10class.csv).
inline seg::Psd paperPsd()
{
    return seg::Psd::readCsv(R1D_DEFAULT_PSD);
}

inline double maxAbsM0Error(const r1d::Population& s)
{
    double e = 0.0;
    for (int i = 0; i < s.cells; ++i)
    {
        e = std::fmax(e, std::fabs(s.moment(i, 0) - 1.0));
    }
    return e;
}

// max_a |total_a / (H X_a) - 1| over members with X_a > 0
inline double maxConservationError(const r1d::Population& s, const std::vector<double>& X,
                                   const r1d::Grid& grid)
{
    double e = 0.0;
    for (int a = 0; a < s.members; ++a)
    {
        if (X[a] > 0.0)
        {
            e = std::fmax(e, std::fabs(s.total(a, grid.dz()) / (X[a] * grid.depth()) - 1.0));
        }
    }
    return e;
}

inline double minWeight(const r1d::Population& s)
{
    double m = 1.0;
    for (double w : s.weight)
    {
        m = std::fmin(m, w);
    }
    return m;
}

inline double maxWeight(const r1d::Population& s)
{
    double m = 0.0;
    for (double w : s.weight)
    {
        m = std::fmax(m, w);
    }
    return m;
}

// The paper's chute and PSD, 100 cells, transient to 2 s.
inline r1d::PredictionOptions paperOptions()
{
    r1d::PredictionOptions o;
    const seg::Psd psd = paperPsd();
    o.psdDiameterMm = psd.diameters();
    o.psdFraction = psd.fractions();
    o.cells = 100;
    o.tEnd = 2.0;
    return o;
}

// max_{a,i} |phi_a,i - psi_a,i|
inline double maxDifference(const r1d::Population& a, const r1d::Population& b)
{
    double e = 0.0;
    for (std::size_t k = 0; k < a.weight.size(); ++k)
    {
        e = std::fmax(e, std::fabs(a.weight[k] - b.weight[k]));
    }
    return e;
}

} // namespace r1dtest

#endif
