// Layer statistics of the paper's section 6: three 4 mm layers (bottom from
// the base, top down to the free surface, middle centred at mid-depth), the
// volume average of the cell moments M0..M3 over each layer (partial cells
// weighted by their overlap) and their two-node quadrature (seg::wheeler).
// A layer is clipped to the bed when the bed is thinner than the layer.
// When the layer's moments admit no two distinct nodes (monodisperse, or a
// spread lost to round-off) the quadrature is the single node M1/M0 with
// weight M0 and the second node repeats it with weight 0 (twoNodes = false).
#ifndef R1D_LAYERS_HPP
#define R1D_LAYERS_HPP

#include <string>
#include <vector>

#include "r1d/grid.hpp"
#include "r1d/population.hpp"

namespace r1d
{

struct LayerStatistics
{
    std::string name;        // bottom, middle, top
    double zLow = 0.0;       // [m]
    double zHigh = 0.0;
    double M[4] = {0, 0, 0, 0};   // M0 .. M3 [mm^k]
    double xi[2] = {0, 0};        // nodes [mm]
    double w[2] = {0, 0};         // weights
    bool twoNodes = true;
    // layer average of each member's weight (the class fractions of a
    // class-resolved run; node weights for DQMOM)
    std::vector<double> memberFraction;
    double meanDiameter() const { return M[1] / M[0]; }
};

constexpr double paperLayerThickness = 4e-3;   // [m]

std::vector<LayerStatistics> layerStatistics(const Grid& grid, const Population& state,
                                             double thickness = paperLayerThickness);

} // namespace r1d

#endif
