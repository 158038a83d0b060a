// Segregation-velocity, drag and diffusivity closures against their
// closed forms (the pair form of the header must equal the mean-diameter
// form of each reference) and conservation.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "seg/dragCoefficient.hpp"
#include "seg/diffusivity.hpp"
#include "seg/errors.hpp"
#include "seg/segregationVelocity.hpp"

namespace
{

// A 4-class mixture whose weights do not sum to one (M0 = 0.9), so that
// the M0 normalisation of each mean diameter is exercised.
const std::vector<double> xi = {0.6, 1.0, 1.3, 2.2};    // [mm]
const std::vector<double> phi = {0.1, 0.3, 0.35, 0.15};

double moment(int k)
{
    double M = 0.0;
    for (std::size_t b = 0; b < xi.size(); ++b) M += phi[b]*std::pow(xi[b], k);
    return M;
}

} // namespace

TEST_CASE("Each segregation-velocity closure equals its mean-diameter form", "[closures]")
{
    const double M0 = moment(0), M1 = moment(1), Mm1 = moment(-1);
    double lnG = 0.0;
    for (std::size_t b = 0; b < xi.size(); ++b) lnG += phi[b]*std::log(xi[b]);
    const double dbarG = std::exp(lnG/M0);
    const int n = static_cast<int>(xi.size());
    const auto marks = seg::SegregationVelocityModel::New("marks2012");
    const auto harmonic = seg::SegregationVelocityModel::New("harmonic");
    const auto logRatio = seg::SegregationVelocityModel::New("logRatio");
    for (double x : xi)
    {
        CHECK(marks->sizeExcess(x, xi.data(), phi.data(), n)
              == Approx(x/(M1/M0) - 1).margin(1e-14));
        CHECK(harmonic->sizeExcess(x, xi.data(), phi.data(), n)
              == Approx(1 - (M0/Mm1)/x).margin(1e-14));
        CHECK(logRatio->sizeExcess(x, xi.data(), phi.data(), n)
              == Approx(std::log(x/dbarG)).margin(1e-14));
    }
}

TEST_CASE("Every segregation-velocity closure has zero net flux and an antisymmetric kernel", "[closures]")
{
    const int n = static_cast<int>(xi.size());
    for (const std::string& type : seg::SegregationVelocityModel::typeNames())
    {
        const auto model = seg::SegregationVelocityModel::New(type);
        CHECK(model->name() == type);
        double net = 0.0, gross = 0.0;
        for (int a = 0; a < n; ++a)
        {
            const double v = model->sizeExcess(xi[a], xi.data(), phi.data(), n);
            net += phi[a]*v;
            gross += std::fabs(phi[a]*v);
            for (int b = 0; b < n; ++b)
            {
                CHECK(model->pairKernel(xi[a], xi[b]) == -model->pairKernel(xi[b], xi[a]));
            }
        }
        INFO(type);
        CHECK(gross > 0.1);
        CHECK(std::fabs(net) < 1e-15*gross);
        // larger than the mean rises, smaller sinks
        CHECK(model->sizeExcess(xi.back(), xi.data(), phi.data(), n) > 0.0);
        CHECK(model->sizeExcess(xi.front(), xi.data(), phi.data(), n) < 0.0);
    }
}

TEST_CASE("An unknown segregation-velocity type names the valid ones", "[closures]")
{
    CHECK_THROWS_WITH(seg::SegregationVelocityModel::New("marks"),
                      "unknown segregationVelocity type 'marks' (valid types: "
                      "marks2012, harmonic, logRatio)");
}

TEST_CASE("Drag closures: constant, and power with betas 0 equal to constant", "[closures]")
{
    const seg::ConstantDragCoefficient constant(6e4);
    CHECK(constant(123.0, 0.4) == 6e4);
    CHECK(constant.isUniform());
    seg::PowerDragParameters p{6e4, 100.0, 0.0, 0.5, 0.0};
    const seg::PowerDragCoefficient flat(p);
    CHECK(flat.isUniform());
    CHECK(flat(3.0, 0.01) == 6e4);
    p.betaP = 0.5;
    p.betaI = -1.0;
    const seg::PowerDragCoefficient power(p);
    CHECK_FALSE(power.isUniform());
    // 6e4 (400/100)^0.5 (0.25/0.5)^-1 = 6e4 * 2 * 2
    CHECK(power(400.0, 0.25) == Approx(2.4e5).epsilon(1e-14));
    // bounded below at the free surface and at rest
    CHECK(power(0.0, 0.25) == Approx(power(p.pMin, 0.25)).epsilon(1e-14));
    CHECK(power(400.0, 0.0) == Approx(power(400.0, p.IMin)).epsilon(1e-14));
    CHECK(std::isfinite(power(0.0, 0.0)));
}

TEST_CASE("Drag closures refuse invalid parameters naming them", "[closures]")
{
    CHECK_THROWS_WITH(seg::ConstantDragCoefficient(-1.0),
                      Catch::Contains("c = -1") && Catch::Contains("> 0"));
    seg::PowerDragParameters p{6e4, 0.0, 0.5, 0.5, 0.0};
    CHECK_THROWS_WITH(seg::PowerDragCoefficient(p), Catch::Contains("p0 = 0"));
    p.p0 = 100.0;
    p.betaI = NAN;
    CHECK_THROWS_WITH(seg::PowerDragCoefficient(p), Catch::Contains("betaI"));
}

TEST_CASE("Diffusivity closures: shearScaled with a floor", "[closures]")
{
    const seg::Diffusivity shear = seg::Diffusivity::shearScaled(0.1, 2e-6);
    // 0.1 * 50 /s * (1.25e-3 m)^2 + 2e-6 = 9.8125e-6 m^2/s
    CHECK(shear(50.0, 1.25e-3) == Approx(9.8125e-6).epsilon(1e-14));
    CHECK(shear(0.0, 1.25e-3) == 2e-6);
    CHECK(shear.name() == "shearScaled");
    CHECK_FALSE(shear.isZero());
    CHECK(seg::Diffusivity::shearScaled(0.0).isZero());
    CHECK_THROWS_WITH(seg::Diffusivity::shearScaled(0.1, -1.0),
                      Catch::Contains("floor D0 = -1"));
}
