#include "r1d/output.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "seg/errors.hpp"

namespace r1d
{

namespace
{

std::string number(double v)
{
    if (std::isinf(v))
    {
        return v > 0 ? "inf" : "-inf";
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.12g", v);
    return buf;
}

const char* methodName(Method m)
{
    return m == Method::dqmom ? "dqmom" : "classes";
}

} // namespace

std::string csvNumber(double v)
{
    return number(v);
}

void writeLayersCsv(const Prediction& p, std::ostream& os)
{
    os << "t_s,layer,M0,M1_mm,M2_mm2,M3_mm3,xi1_mm,w1,xi2_mm,w2\n";
    for (const LayerRecord& rec : p.history)
    {
        for (const LayerStatistics& L : rec.layers)
        {
            os << number(rec.t) << ',' << L.name;
            for (int k = 0; k < 4; ++k)
            {
                os << ',' << number(L.M[k]);
            }
            os << ',' << number(L.xi[0]) << ',' << number(L.w[0]) << ',' << number(L.xi[1]) << ','
               << number(L.w[1]) << '\n';
        }
    }
}

void writeProfileCsv(const Prediction& p, std::ostream& os)
{
    const bool nodes = p.options.method == Method::dqmom;
    os << "z_m,u_m_s,gammaDot_1_s,p_Pa,I,M0,M1_mm,M2_mm2,M3_mm3";
    for (int a = 0; a < p.members; ++a)
    {
        if (nodes)
        {
            os << ",w" << a + 1 << ",xi" << a + 1 << "_mm";
        }
        else
        {
            os << ",phi_" << number(p.initialSize[a]) << "mm";
        }
    }
    os << '\n';
    for (std::size_t i = 0; i < p.profile.size(); ++i)
    {
        const ProfileRow& r = p.profile[i];
        os << number(r.z) << ',' << number(r.u) << ',' << number(r.gammaDot) << ',' << number(r.p)
           << ',' << number(r.I);
        for (int k = 0; k < 4; ++k)
        {
            os << ',' << number(r.M[k]);
        }
        for (int a = 0; a < p.members; ++a)
        {
            os << ',' << number(p.state.w(a, static_cast<int>(i)));
            if (nodes)
            {
                os << ',' << number(p.state.xi(a, static_cast<int>(i)));
            }
        }
        os << '\n';
    }
}

void writeOutputs(const Prediction& p, StagedOutput& out)
{
    std::ostringstream layers, profile;
    writeLayersCsv(p, layers);
    writeProfileCsv(p, profile);
    out.write("layers.csv", layers.str());
    out.write("profile.csv", profile.str());
    out.write("case.csv", caseCsv(p));
    std::ostringstream psd;
    psd << "diameter_mm,volume_fraction\n";
    for (std::size_t k = 0; k < p.options.psdDiameterMm.size(); ++k)
    {
        psd << number(p.options.psdDiameterMm[k]) << ',' << number(p.options.psdFraction[k]) << '\n';
    }
    out.write("input_psd.csv", psd.str());
}

std::string caseCsv(const Prediction& p)
{
    const PredictionOptions& o = p.options;
    const ModelParameters& m = o.model;
    std::ostringstream os;
    os << "key,value\n"
       << "theta_deg," << number(m.chute.theta * 180.0 / M_PI) << '\n'
       << "depth_m," << number(m.chute.depth) << '\n'
       << "psd," << o.psdSource << '\n'
       << "method," << methodName(o.method) << '\n'
       << "members," << p.members << '\n'
       << "cells," << o.cells << '\n'
       << "t_end_s," << (o.steady ? std::string("inf") : number(o.tEnd)) << '\n'
       << "layer_thickness_m," << number(o.layerThickness) << '\n'
       << "segregation_velocity," << m.segregationVelocity << '\n'
       << "drag," << m.drag << '\n'
       << "c_1_s2," << number(m.c) << '\n'
       << "diffusivity," << m.diffusivityModel << '\n'
       << "D_m2_s," << number(m.diffusivity) << '\n'
       << "surface_velocity_m_s," << number(p.surfaceVelocity) << '\n'
       << "flux_per_width_m2_s," << number(p.fluxPerWidth) << '\n'
       << "I_theta," << number(p.inertialNumberTheta) << '\n';
    return os.str();
}

void printSummary(const Prediction& p, std::ostream& os)
{
    const PredictionOptions& o = p.options;
    const ModelParameters& m = o.model;
    const double degree = M_PI / 180.0;
    os << std::setprecision(6);
    // the inputs that define the case
    os << "reduced1d: theta " << m.chute.theta / degree << " deg, depth " << m.chute.depth << " m, PSD "
       << (o.psdSource.empty() ? std::string("(given in the options)") : o.psdSource) << " ("
       << o.psdDiameterMm.size() << " classes, " << o.psdDiameterMm.front() << " to "
       << o.psdDiameterMm.back() << " mm)\n";
    os << "  closures: segregationVelocity " << m.segregationVelocity << ", drag " << m.drag;
    if (m.drag == "power")
    {
        os << " (c0 " << m.c << " s^-2, p0 " << m.p0 << " Pa, betaP " << m.betaP << ", Ir " << m.Ir
           << ", betaI " << m.betaI << ")";
    }
    else
    {
        os << " (c " << m.c << " s^-2)";
    }
    os << ", diffusivity " << m.diffusivityModel;
    if (m.diffusivityModel == "shearScaled")
    {
        os << " (a " << m.diffusivityA << ", D0 " << m.diffusivityFloor << " m^2/s)";
    }
    else
    {
        os << " (D " << m.diffusivity << " m^2/s)";
    }
    os << "\n";
    const char* flowName = m.flow == FlowModel::bagnold ? "bagnold (steady mu(I))"
                           : m.flow == FlowModel::startup ? "startup (from rest, regularised mu(I))"
                                                          : "measured kinematics";
    os << "  flow " << flowName << ", mu(I): mu_s " << m.muI.muS << ", mu_2 " << m.muI.mu2 << ", I0 "
       << m.muI.I0 << "; rho_p " << m.chute.rhoP << " kg/m^3, phi " << m.chute.phi << ", g "
       << m.chute.g << " m/s^2";
    if (m.shear == ShearModel::bagnoldFixedDiameter)
    {
        os << ", fixed d " << m.fixedDiameterMm << " mm in I";
    }
    os << "\n";
    os << "  method " << methodName(o.method);
    if (o.method == Method::dqmom)
    {
        os << " (" << p.members << " nodes)";
    }
    else
    {
        os << " (" << p.members << " classes)";
    }
    os << ", " << o.cells << " cells, " << (o.steady ? std::string("steady state") : "transient to " + number(o.tEnd) + " s");
    if (o.steady)
    {
        os << " (" << p.steps << " Newton iterations)";
    }
    else
    {
        os << " (" << p.steps << " " << timeSchemeName(o.timeScheme) << " steps, largest " << p.largestStep << " s";
        if (o.timeScheme == TimeScheme::adaptive)
        {
            os << ", local error tolerance " << o.timeTolerance << ", " << p.rejectedSteps << " rejected";
        }
        if (p.schemeFallbacks > 0)
        {
            os << "; " << p.schemeFallbacks << " redone with euler to stay positive";
        }
        os << ")";
    }
    os << "\n";
    os << "  solver time " << std::fixed << std::setprecision(2) << 1e3 * p.solverSeconds << " ms\n";
    os.unsetf(std::ios::floatfield);
    const LayerRecord& last = p.history.back();
    const std::string when = o.steady ? std::string("at steady state") : "at t = " + number(last.t) + " s";
    // what an engineer asks first
    os << std::setprecision(4) << "  flow " << when << ": surface velocity " << p.surfaceVelocity
       << " m/s, flux per unit width " << p.fluxPerWidth << " m^2/s (bulk; "
       << p.fluxPerWidth * m.chute.phi * m.chute.rhoP << " kg/(m s) of grains), I_theta ";
    if (std::isnan(p.inertialNumberTheta))
    {
        os << "n/a (measured kinematics)";
    }
    else
    {
        os << p.inertialNumberTheta;
    }
    os << "\n";
    os << "  layer mean diameter M1/M0 [mm] " << when << " (" << 1e3 * o.layerThickness
       << " mm layers):";
    for (const LayerStatistics& L : last.layers)
    {
        os << "  " << L.name << " " << std::setprecision(5) << L.meanDiameter();
    }
    os << "\n";
    const LayerRecord& first = p.history.front();
    if (!o.steady)
    {
        os << "  (well mixed at t = 0: " << std::setprecision(5) << first.layers[0].meanDiameter() << " mm)\n";
    }
    os << "  conservation: max relative error of a " << (o.method == Method::dqmom ? "weight's" : "class's")
       << " total volume " << std::setprecision(3) << p.conservationError << ", max |M0 - 1| "
       << p.maxM0Error << "\n";
    for (const std::string& n : p.notes)
    {
        os << "  note: " << n << "\n";
    }
}

} // namespace r1d
