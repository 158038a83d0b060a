// The fit file of reduced1d-calibrate (--out DIR: DIR/fitParameters) and the
// predictions with intervals of reduced1d --fit-file FILE.
//
// The file is an OpenFOAM-format dictionary (read with seg::Dictionary):
//   closures { segregationVelocity; dragCoefficient; diffusivityModel; flow; }
//   model { muS; mu2; I0; rhoP; phi; c; p0; betaP; Ir; betaI; D; a; D0; }
//       (the fitted model of the first data set: every value reduced1d needs)
//   fitted { NAME { value; standardError; scale log|linear; lower; upper;
//       determined yes|no; atBound no|lower|upper; } ... }   (the fit's order)
//   covariance { NAME (row); ... }   data-scaled covariance of the parameters
//       [their units]: correlation x standard errors
//   residualScale { chi2; degreesOfFreedom; reducedChi2; residuals; sigmaM1;
//       sigmaPhi; sigmaU; }
//
// Intervals (linearised propagation): y_k = ln p_k (scale log) or p_k,
// C_y = D C D with D = diag(1/p_k) for log; the sensitivities of each
// output q to y_k by central differences over +-h_k, h_k = max(sqrt(C_y,kk),
// 1e-4 max(1, |y_k|)) (one standard error: the secant over the range the
// interval spans, and above the solvers' tolerance); var q = J C_y J^T; the
// 95 % interval q +- t(0.975, dof) sqrt(var q), Student's t because C is
// scaled by the residuals' own variance (reduced chi^2).
#ifndef R1D_FIT_FILE_HPP
#define R1D_FIT_FILE_HPP

#include <ostream>
#include <string>
#include <vector>

#include "r1d/calibration.hpp"
#include "r1d/material.hpp"

namespace r1d
{

// The text of the fit file of a converged fit.
std::string fitFileText(const CalibrationResult& r, const CalibrationOptions& o,
                        const std::vector<DataSet>& data, const std::string& version);

struct FitFile
{
    std::string path;
    ModelParameters model;                 // closures and every value (fitted ones at their fit)
    std::vector<std::string> names;        // fitted parameters
    std::vector<bool> logScale;
    std::vector<double> value, standardError;
    std::vector<bool> determined;
    std::vector<std::string> atBound;      // no | lower | upper
    std::vector<std::vector<double>> covariance;   // of p [units^2]
    int degreesOfFreedom = 0;
    double reducedChi2 = 0.0;
};

// InputError naming the file, line and entry for anything missing or not
// positive definite.
FitFile readFitFile(const std::string& path);

// The fit's closures and values into m, except the values given as flags
// (given: the range names, as for applyMaterial; "g" for --g). A flag for
// a fitted parameter or a closure is an InputError (the intervals are the
// fit's); the fit's flow unless flowGiven (measured kinematics: an
// InputError asking for --kinematics or --flow). Returns each value's origin.
std::vector<ValueSource> applyFitFile(const FitFile& f, const std::vector<std::string>& given, bool flowGiven,
                                      ModelParameters& m);

struct Interval
{
    std::string quantity;     // "bottom layer M1 [mm]", "surface velocity [m/s]"
    std::string key;          // bottom_M1_mm, ..., surface_velocity_m_s
    double value = 0.0;
    double standardError = 0.0;
    double halfWidth = 0.0;   // of the level interval
};

struct IntervalResult
{
    std::vector<Interval> intervals;
    double level = 0.95;
    double tQuantile = 0.0;
    int runs = 0;             // model runs (1 + 2 per parameter)
    std::vector<std::string> notes;
};

// The layer means at the end (the last layer record: tEnd or steady) and
// the surface velocity of o (whose model holds the fit's values), with
// their intervals from the fit's covariance.
IntervalResult predictionIntervals(const PredictionOptions& o, const FitFile& f, double level = 0.95);

// The intervals as CSV (quantity,value,standard_error,half_width,lower,
// upper, level) and as the summary's lines.
std::string intervalsCsv(const IntervalResult& r);
void printIntervals(const IntervalResult& r, std::ostream& os);

} // namespace r1d

#endif
