#include "r1d/layers.hpp"

#include <algorithm>
#include <cmath>

#include "seg/errors.hpp"
#include "seg/quadrature.hpp"

namespace r1d
{

namespace
{

LayerStatistics average(const Grid& grid, const Population& s, const char* name,
                        double zLow, double zHigh)
{
    LayerStatistics L;
    L.name = name;
    L.zLow = std::max(0.0, zLow);
    L.zHigh = std::min(grid.depth(), zHigh);
    const double length = L.zHigh - L.zLow;
    L.memberFraction.assign(s.members, 0.0);
    for (int i = 0; i < grid.cells(); ++i)
    {
        const double w = grid.overlap(i, L.zLow, L.zHigh) / length;
        if (w == 0.0)
        {
            continue;
        }
        for (int k = 0; k < 4; ++k)
        {
            L.M[k] += w * s.moment(i, k);
        }
        for (int a = 0; a < s.members; ++a)
        {
            L.memberFraction[a] += w * s.w(a, i);
        }
    }
    bool ok = false;
    try
    {
        const seg::Quadrature q = seg::wheeler(std::vector<double>(L.M, L.M + 4), 2);
        // two nodes closer than round-off of the moments carry no information
        if (q.nodes[1] - q.nodes[0] > 1e-9 * q.nodes[1] && q.weights[0] > 0.0 && q.weights[1] > 0.0)
        {
            for (int a = 0; a < 2; ++a)
            {
                L.xi[a] = q.nodes[a];
                L.w[a] = q.weights[a];
            }
            ok = true;
        }
    }
    catch (const seg::RealizabilityError&)
    {
    }
    if (!ok)
    {
        L.twoNodes = false;
        L.xi[0] = L.xi[1] = L.M[1] / L.M[0];
        L.w[0] = L.M[0];
        L.w[1] = 0.0;
    }
    return L;
}

} // namespace

std::vector<LayerStatistics> layerStatistics(const Grid& grid, const Population& state,
                                             double thickness)
{
    const double H = grid.depth();
    std::vector<LayerStatistics> out;
    out.push_back(average(grid, state, "bottom", 0.0, thickness));
    out.push_back(average(grid, state, "middle", 0.5 * (H - thickness), 0.5 * (H + thickness)));
    out.push_back(average(grid, state, "top", H - thickness, H));
    return out;
}

} // namespace r1d
