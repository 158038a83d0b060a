// One complete reduced1d prediction: problem set-up from the options (PSD,
// chute, method), the transient or steady solve, layer statistics over time
// and the final depth profile. Computes only; writing is in output.hpp.
#ifndef R1D_PREDICTION_HPP
#define R1D_PREDICTION_HPP

#include <limits>
#include <string>
#include <vector>

#include "r1d/layers.hpp"
#include "r1d/model.hpp"
#include "r1d/population.hpp"
#include "r1d/transientSolver.hpp"
#include "seg/psd.hpp"

namespace r1d
{

enum class Method
{
    dqmom,
    classes
};

struct PredictionOptions
{
    ModelParameters model = paperChute();
    std::vector<double> psdDiameterMm;     // the PSD (sieve classes)
    std::vector<double> psdFraction;
    Method method = Method::dqmom;
    int nodes = 2;
    bool nodesGiven = false;     // false: reduced to the distinct classes with a note
    int cells = 200;
    bool steady = false;
    double tEnd = 6.0;           // [s]
    double maxStep = 0.01;       // [s]; adaptive: only if maxStepGiven
    bool maxStepGiven = false;
    TimeScheme timeScheme = TimeScheme::adaptive;   // of the transient (transientSolver.hpp)
    double timeTolerance = TransientSolver::defaultTolerance;   // adaptive
    double outputInterval = 0.1; // [s] (grows to tEnd / maxOutputTimes for long runs)
    // Thickness of the bottom, middle and top layers [m] (the paper's 4 mm;
    // set it to a CFD's or an experiment's sampling layers).
    double layerThickness = paperLayerThickness;
    // If not empty: record the layers at these times (ascending, > 0,
    // <= tEnd) instead of every outputInterval (calibration data times).
    std::vector<double> outputTimes;
    std::string psdSource;       // the PSD file's name, echoed in the summary
};

// Largest number of layer records of a transient run.
constexpr long maxOutputTimes = 100000;

struct LayerRecord
{
    double t;   // [s], +inf for a steady run
    std::vector<LayerStatistics> layers;
};

struct ProfileRow
{
    double z, u, gammaDot, p, I;
    double M[4];
};

struct Prediction
{
    PredictionOptions options;
    int members = 0;                   // classes or nodes transported
    std::vector<double> initialWeight; // per member (total fraction)
    std::vector<double> initialSize;   // per member, mm (DQMOM: initial nodes)
    Population state;                  // final state
    std::vector<LayerRecord> history;
    std::vector<ProfileRow> profile;
    double solverSeconds = 0.0;        // wall time of the solve
    double solverCpuSeconds = 0.0;     // CPU time of the solve (this process)
    long steps = 0;                    // transient steps, or Newton iterations (steady)
    long schemeFallbacks = 0;          // BDF2 steps redone with backward Euler
    long substeps = 0;                 // transient: steps and halves taken (above steps: halvings)
    long rejectedSteps = 0;            // adaptive: steps redone shorter
    double largestStep = 0.0;          // transient: longest step taken [s]
    double conservationError = 0.0;    // max_a |total_a / initial_a - 1|
    double maxM0Error = 0.0;           // max_i |M0_i - 1| at the end
    std::vector<std::string> notes;
    // The flow at the end: u(H) [m/s], q = int_0^H u dz [m^2/s] (bulk volume
    // flux per unit width, Simpson's rule per cell), and I_theta, the
    // inertial number of mu(I) = tan(theta) (NaN for measured kinematics).
    double surfaceVelocity = 0.0;
    double fluxPerWidth = 0.0;
    double inertialNumberTheta = 0.0;
};

// Throws seg::InputError (bad option values, naming the flag) or
// seg::RealizabilityError.
Prediction predict(const PredictionOptions& options);

// The run a transient's error is measured against (benchmarks/stability,
// its tests): twice the cells, a quarter of the step, bdf2.
PredictionOptions refinedOptions(const PredictionOptions& options);

// The PSD's n-node quadrature used as DQMOM's initial state: moment
// inversion (seg::wheeler); when the moments are not realizable beyond
// round-off although the PSD has n distinct classes (nearly monodisperse),
// the same Gauss quadrature from the classes directly (Stieltjes); returns
// false in that case. Throws seg::RealizabilityError if the PSD has fewer
// than n distinct classes.
bool initialQuadrature(const seg::Psd& psd, int n,
                       std::vector<double>& weights, std::vector<double>& nodes);

} // namespace r1d

#endif
