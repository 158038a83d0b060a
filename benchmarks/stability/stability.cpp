// reduced1d-stability: where each reduced1d method and time scheme stays
// bounded, conservative and convergent on stiff and extreme inputs, and at
// what cost (issue 24). Computes only: one CSV row per case, method and
// scheme on stdout (or into --csv FILE); benchmarks/stability/benchmark.py
// prints the table and writes result.md and the figure from it.
//
// Per run: whether every member weight stays in [0, 1] (every layer's
// member fractions at every 0.1 s output and every cell at the end; the
// solver redoes any step that would leave them, so a run either stays
// bounded or fails), the largest relative error of a member's total volume
// and of |M0 - 1| (conservation), the largest relative error of layer M1
// over the outputs against the same method refined (twice the cells, a
// quarter of the step, bdf2), the steps, the step halvings (substeps beyond
// the steps), the BDF2 steps redone with euler, the adaptive rejections,
// the CPU time; or the failure's message.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "r1d/prediction.hpp"
#include "seg/bagnold.hpp"
#include "seg/errors.hpp"
#include "seg/muI.hpp"
#include "seg/psd.hpp"

namespace
{

using r1d::Method;
using r1d::Prediction;
using r1d::PredictionOptions;
using r1d::TimeScheme;

const double pi = 3.14159265358979323846;

struct Case
{
    std::string group, name;
    std::function<void(PredictionOptions&)> set;
};

void psd(PredictionOptions& o, const std::vector<double>& d, const std::vector<double>& f)
{
    o.psdDiameterMm = d;
    o.psdFraction = f;
    o.psdSource = "";
}

// n classes from d0 to d1 mm, equal volume fractions
void evenPsd(PredictionOptions& o, double d0, double d1, int n)
{
    std::vector<double> d, f;
    for (int k = 0; k < n; ++k)
    {
        d.push_back(d0 + (d1 - d0) * k / (n - 1));
        f.push_back(1.0 / n);
    }
    psd(o, d, f);
}

std::vector<Case> cases(const PredictionOptions& base)
{
    std::vector<Case> c;
    c.push_back({"reference", "paper's chute", [](PredictionOptions&) {}});
    for (double drag : {6e3, 6e2, 6e1, 6.0, 2.0, 1.0})
    {
        std::ostringstream n;
        n << "c " << drag;
        c.push_back({"strong segregation", n.str(), [drag](PredictionOptions& o) { o.model.c = drag; }});
    }
    for (double D : {1e-3, 3e-3})
    {
        std::ostringstream n;
        n << "c 1, D " << D;
        c.push_back({"strong segregation", n.str(), [D](PredictionOptions& o) {
                         o.model.c = 1.0;
                         o.model.diffusivity = D;
                     }});
    }
    for (double ratio : {2.0, 5.0, 10.0})
    {
        std::ostringstream n;
        n << "sizes " << ratio << ":1";
        c.push_back({"strong segregation", n.str(), [ratio](PredictionOptions& o) {
                         psd(o, {0.5, 0.5 * ratio}, {0.5, 0.5});
                     }});
    }
    c.push_back({"strong segregation", "sizes 10:1, c 6e2", [](PredictionOptions& o) {
                     psd(o, {0.5, 5.0}, {0.5, 0.5});
                     o.model.c = 6e2;
                 }});
    for (double D : {1e-7, 1e-9, 0.0})
    {
        std::ostringstream n;
        n << "D " << D;
        c.push_back({"vanishing D", n.str(), [D](PredictionOptions& o) { o.model.diffusivity = D; }});
    }
    for (double spread : {1e-3, 1e-6})
    {
        std::ostringstream n;
        n << "spread " << spread;
        c.push_back({"nearly monodisperse", n.str(),
                     [spread](PredictionOptions& o) { evenPsd(o, 1.0, 1.0 + spread, 10); }});
    }
    c.push_back({"bimodal with a gap", "0.5-0.65 + 1.7-1.85 mm", [base](PredictionOptions& o) {
                     // the default PSD's classes with the middle six emptied
                     std::vector<double> f = base.psdFraction;
                     for (std::size_t k = 2; k + 2 < f.size(); ++k)
                     {
                         f[k] = 0.0;
                     }
                     double s = 0.0;
                     for (double v : f)
                     {
                         s += v;
                     }
                     for (double& v : f)
                     {
                         v /= s;
                     }
                     psd(o, base.psdDiameterMm, f);
                 }});
    c.push_back({"bimodal with a gap", "0.5 + 1.85 mm, equal", [](PredictionOptions& o) {
                     psd(o, {0.5, 0.65, 1.7, 1.85}, {0.25, 0.25, 0.25, 0.25});
                 }});
    for (int cells : {5, 4, 3})
    {
        std::ostringstream n;
        n << cells << " cells";
        c.push_back({"thin bed", n.str(), [cells](PredictionOptions& o) { o.cells = cells; }});
    }
    // atan(mu_2) = 32.741 deg for the paper's mu_2 = 0.643
    for (double deg : {32.0, 32.5, 32.7, 32.741})
    {
        std::ostringstream n;
        n << "theta " << deg;
        c.push_back({"near atan(mu_2)", n.str(), [deg](PredictionOptions& o) { o.model.chute.theta = deg * pi / 180.0; }});
    }
    // the power drag at the edges of the ranges the DEM calibration found
    // (cases/demChute/calibration: betaP 0.5-1.75, betaI 0.4-1.0 in the
    // multi-angle fits; I_r 0.1, p0 80 Pa, c0 4e4)
    for (double bP : {0.5, 1.75})
    {
        for (double bI : {0.4, 1.0})
        {
            std::ostringstream n;
            n << "betaP " << bP << ", betaI " << bI;
            c.push_back({"power drag", n.str(), [bP, bI](PredictionOptions& o) {
                             o.model.drag = "power";
                             o.model.c = 4e4;
                             o.model.p0 = 80.0;
                             o.model.Ir = 0.1;
                             o.model.betaP = bP;
                             o.model.betaI = bI;
                         }});
        }
    }
    c.push_back({"startup flow", "from rest", [](PredictionOptions& o) { o.model.flow = r1d::FlowModel::startup; }});
    c.push_back({"startup flow", "from rest, c 6e2", [](PredictionOptions& o) {
                     o.model.flow = r1d::FlowModel::startup;
                     o.model.c = 6e2;
                 }});
    return c;
}

// The time a grain of the largest size needs to cross the bed at the
// base's segregation velocity (steady Bagnold shear of the PSD's mean
// size, constant drag): below the step, one step segregates the bed.
double segregationTime(const PredictionOptions& o)
{
    const seg::Psd p(o.psdDiameterMm, o.psdFraction);
    const std::vector<double> M = p.moments(2);
    const double mean = M[1] / M[0];
    const double dMax = *std::max_element(o.psdDiameterMm.begin(), o.psdDiameterMm.end());
    const seg::BagnoldFlow flow(o.model.chute, seg::MuILaw(o.model.muI));
    const double gammaDot = flow.shearRate(0.0, 1e-3 * mean);
    const double v = gammaDot * o.model.chute.g * std::cos(o.model.chute.theta) / o.model.c
                     * (dMax / mean - 1.0);
    return v > 0.0 ? o.model.chute.depth / v : HUGE_VAL;
}

struct Outcome
{
    bool ok = false;
    std::string error;
    Prediction p;
};

Outcome attempt(const PredictionOptions& o)
{
    Outcome r;
    try
    {
        r.p = r1d::predict(o);
        r.ok = true;
    }
    catch (const std::exception& e)
    {
        r.error = e.what();
    }
    return r;
}

bool bounded(const Prediction& p, double& wMin, double& wMax)
{
    wMin = HUGE_VAL;
    wMax = -HUGE_VAL;
    for (const r1d::LayerRecord& rec : p.history)
    {
        for (const r1d::LayerStatistics& L : rec.layers)
        {
            for (double w : L.memberFraction)
            {
                wMin = std::min(wMin, w);
                wMax = std::max(wMax, w);
            }
        }
    }
    for (double w : p.state.weight)
    {
        wMin = std::min(wMin, w);
        wMax = std::max(wMax, w);
    }
    return wMin >= 0.0 && wMax <= 1.0 + 1e-12;
}

double m1Error(const Prediction& run, const Prediction& ref)
{
    double e = 0.0;
    const std::size_t n = std::min(run.history.size(), ref.history.size());
    for (std::size_t t = 0; t < n; ++t)
    {
        for (std::size_t L = 0; L < ref.history[t].layers.size(); ++L)
        {
            const double a = run.history[t].layers[L].meanDiameter();
            const double b = ref.history[t].layers[L].meanDiameter();
            e = std::max(e, std::fabs(a / b - 1.0));
        }
    }
    return e;
}

std::string csvField(const std::string& s)
{
    std::string q = "\"";
    for (char ch : s)
    {
        q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    }
    return q + "\"";
}

} // namespace

int main(int argc, char** argv)
{
    std::string csvPath;
    bool quick = false;
    for (int k = 1; k < argc; ++k)
    {
        const std::string a = argv[k];
        if (a == "--csv" && k + 1 < argc)
        {
            csvPath = argv[++k];
        }
        else if (a == "--quick")
        {
            quick = true;
        }
        else if (a == "--help")
        {
            std::cout << "Usage: reduced1d-stability [--csv FILE] [--quick]\n"
                         "Every reduced1d method (DQMOM 2 and 3 nodes, classes) and time scheme (euler,\n"
                         "bdf2, adaptive) on stiff and extreme cases, one CSV row each (stdout or FILE);\n"
                         "--quick: to 1 s instead of 6 s. benchmarks/stability/benchmark.py prints the table.\n";
            return 0;
        }
        else
        {
            std::cerr << "reduced1d-stability: unknown option '" << a << "' (expected --csv FILE, --quick or --help)\n";
            return 1;
        }
    }
    PredictionOptions base;
    const seg::Psd defaultPsd = seg::Psd::readCsv(R1D_DEFAULT_PSD);
    base.psdDiameterMm = defaultPsd.diameters();
    base.psdFraction = defaultPsd.fractions();
    base.cells = 100;
    base.maxStep = 0.01;
    base.maxStepGiven = true;
    base.tEnd = quick ? 1.0 : 6.0;
    struct Variant
    {
        std::string name;
        Method method;
        int nodes;
    };
    const std::vector<Variant> methods = {{"dqmom 2", Method::dqmom, 2}, {"dqmom 3", Method::dqmom, 3},
                                          {"classes", Method::classes, 0}};
    const std::vector<TimeScheme> schemes = {TimeScheme::euler, TimeScheme::bdf2, TimeScheme::adaptive};
    std::ofstream file;
    if (!csvPath.empty())
    {
        file.open(csvPath + ".tmp");
        if (!file)
        {
            std::cerr << "reduced1d-stability: cannot write " << csvPath << ".tmp\n";
            return 1;
        }
    }
    std::ostream& out = csvPath.empty() ? std::cout : file;
    out << "group,case,t_seg_over_dt,method,scheme,status,weights_in_0_1,w_min,w_max,"
           "volume_error,m0_error,m1_error_vs_refined,steps,halvings,euler_fallbacks,rejected,"
           "cpu_s,ref_cpu_s,message\n";
    out.precision(4);
    for (const Case& c : cases(base))
    {
        PredictionOptions caseOptions = base;
        c.set(caseOptions);
        const double tSeg = caseOptions.model.drag == "constant" ? segregationTime(caseOptions) : HUGE_VAL;
        for (const Variant& m : methods)
        {
            PredictionOptions o = caseOptions;
            o.method = m.method;
            o.nodes = m.nodes > 0 ? m.nodes : 2;
            o.nodesGiven = m.method == Method::dqmom;
            const Outcome ref = attempt(r1d::refinedOptions(o));
            const seg::Psd casePsd(o.psdDiameterMm, o.psdFraction);
            for (TimeScheme s : schemes)
            {
                o.timeScheme = s;
                out << csvField(c.group) << "," << csvField(c.name) << "," << tSeg / base.maxStep << ","
                    << m.name << "," << r1d::timeSchemeName(s) << ",";
                // not applicable: more nodes than the PSD's classes, an
                // adaptive step with a flow that cannot step back
                const char* na = static_cast<int>(casePsd.distinctClasses()) < o.nodes && m.method == Method::dqmom
                                     ? "more nodes than the PSD's classes"
                                     : (s == TimeScheme::adaptive && o.model.flow != r1d::FlowModel::bagnold
                                            ? "adaptive needs the steady Bagnold flow"
                                            : nullptr);
                if (na)
                {
                    out << "n/a" << std::string(13, ',') << csvField(na) << "\n";
                    continue;
                }
                const Outcome r = attempt(o);
                if (!r.ok)
                {
                    out << "failed" << std::string(12, ',') << (ref.ok ? ref.p.solverCpuSeconds : 0.0) << ","
                        << csvField(r.error) << "\n";
                    continue;
                }
                double wMin, wMax;
                const bool inside = bounded(r.p, wMin, wMax);
                out << "ok," << (inside ? "yes" : "NO") << "," << wMin << "," << wMax << ","
                    << r.p.conservationError << "," << r.p.maxM0Error << ",";
                if (ref.ok)
                {
                    out << m1Error(r.p, ref.p);
                }
                out << "," << r.p.steps << "," << r.p.substeps - r.p.steps - r.p.rejectedSteps << "," << r.p.schemeFallbacks << ","
                    << r.p.rejectedSteps << "," << r.p.solverCpuSeconds << ","
                    << (ref.ok ? ref.p.solverCpuSeconds : 0.0) << ","
                    << csvField(ref.ok ? "" : "refined run: " + ref.error) << "\n";
            }
            std::cerr << "." << std::flush;
        }
    }
    std::cerr << "\n";
    if (!csvPath.empty())
    {
        file.close();
        if (!file || std::rename((csvPath + ".tmp").c_str(), csvPath.c_str()) != 0)
        {
            std::cerr << "reduced1d-stability: cannot write " << csvPath << "\n";
            return 1;
        }
    }
    return 0;
}
