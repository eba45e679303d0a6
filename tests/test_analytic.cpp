// The analytic references against the paper's published numbers (Table 2,
// the text after Eq. 20) and against independent limits.
#include "beam.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

using namespace unifsi::analytic;
using Catch::Detail::Approx;

namespace {
const double E = 4e9, nu = 0.3, rho = 1450, h = 5, tau = 1e6;
// Within one unit of the published last digit: the paper rounds, and used
// 1.875 for the root (which lowers its frequencies by 1.1e-4 relative, so
// that 13.4152 Hz is printed 13.41).
void published(double x, double value, double lastDigit) {
    INFO("computed " << x << ", published " << value);
    CHECK(std::abs(x - value) <= lastDigit);
}
}  // namespace

TEST_CASE("Eq. 19: static end deflection of the 20x5 beam is 0.340 m", "[analytic]") {
    published(cantileverEndDeflection(tau, 20, h, E, nu), 0.340, 0.001);
}

TEST_CASE("Table 2: analytic maximum deflection 2*delta and frequency of the three beams", "[analytic]") {
    published(2 * cantileverEndDeflection(tau, 10, h, E, nu), 0.0995, 0.0001);
    published(2 * cantileverEndDeflection(tau, 20, h, E, nu), 0.68, 0.01);
    published(2 * cantileverEndDeflection(tau, 40, h, E, nu), 5.2, 0.1);
    published(eulerBernoulliFrequency(E, rho, 10, h), 13.41, 0.01);
    published(eulerBernoulliFrequency(E, rho, 20, h), 3.35, 0.01);
    published(eulerBernoulliFrequency(E, rho, 40, h), 0.84, 0.01);
}

TEST_CASE("stress-wave speed sqrt(E/rho) is 1660 m/s; 2D dilatational and shear speeds", "[analytic]") {
    published(barWaveSpeed(E, rho), 1660, 1.0);  // 1660.9, printed 1660
    double mu = E / (2 * (1 + nu)), lambda3 = E * nu / ((1 + nu) * (1 - 2 * nu));
    CHECK(dilatationalSpeedPlaneStrain(E, nu, rho) == Approx(std::sqrt((lambda3 + 2 * mu) / rho)).epsilon(1e-14));
    CHECK(dilatationalSpeedPlaneStress(E, nu, rho) == Approx(std::sqrt((E * nu / (1 - nu * nu) + 2 * mu) / rho)).epsilon(1e-14));
    CHECK(shearWaveSpeed(E, nu, rho) == Approx(std::sqrt(mu / rho)).epsilon(1e-14));
}

TEST_CASE("the cantilever root of cos x cosh x = -1 is 1.8751...", "[analytic]") {
    double x = cantileverRoot();
    CHECK(x == Approx(1.87510406871196).epsilon(1e-12));  // Abramowitz & Stegun / Blevins
    CHECK(std::abs(std::cos(x) * std::cosh(x) + 1.0) < 1e-12);
}

TEST_CASE("Cowper's shear coefficient of a rectangle: 10(1+nu)/(12+11nu)", "[analytic]") {
    CHECK(cowperShearCoefficient(0.0) == Approx(10.0 / 12.0));
    CHECK(cowperShearCoefficient(0.3) == Approx(13.0 / 15.3));
}

TEST_CASE("Timoshenko frequency tends to Euler-Bernoulli for a slender beam", "[analytic]") {
    double k = cowperShearCoefficient(nu);
    // The correction is of order (h/L)^2: below 0.05% at L/h = 100.
    double r100 = timoshenkoFrequency(E, nu, rho, 500, h, k) / eulerBernoulliFrequency(E, rho, 500, h);
    CHECK(r100 < 1.0);
    CHECK(r100 > 0.9995);
    // ...and it lowers the frequency more for stubbier beams.
    double r4 = timoshenkoFrequency(E, nu, rho, 20, h, k) / eulerBernoulliFrequency(E, rho, 20, h);
    double r2 = timoshenkoFrequency(E, nu, rho, 10, h, k) / eulerBernoulliFrequency(E, rho, 10, h);
    CHECK(r2 < r4);
    CHECK(r4 < r100);
}

namespace {
// An independent solution of the same eigenproblem: shooting with GSL's
// Runge-Kutta-Prince-Dormand integrator instead of a matrix exponential.
struct Params { double rho, w2, kG, a, E; };
int rhs(double, const double y[], double dy[], void* p) {
    auto& q = *static_cast<Params*>(p);
    dy[0] = y[1];
    dy[1] = -q.rho * q.w2 / q.kG * y[0] + y[3];
    dy[2] = y[3];
    dy[3] = -q.a * y[1] + (q.a - q.rho * q.w2 / q.E) * y[2];
    return GSL_SUCCESS;
}
double shootingDet(double omega, double L, double kappa) {
    double G = E / (2 * (1 + nu));
    Params p{rho, omega * omega, kappa * G, 12 * kappa * G / (E * h * h), E};
    gsl_odeiv2_system sys{rhs, nullptr, 4, &p};
    double col[2][4];
    for (int c = 0; c < 2; ++c) {
        gsl_odeiv2_driver* d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-3, 1e-12, 1e-12);
        double y[4] = {0, c == 0 ? 1.0 : 0.0, 0, c == 1 ? 1.0 : 0.0}, t = 0;
        gsl_odeiv2_driver_apply(d, &t, L, y);
        gsl_odeiv2_driver_free(d);
        for (int i = 0; i < 4; ++i) col[c][i] = y[i];
    }
    return col[0][3] * (col[1][1] - col[1][2]) - col[1][3] * (col[0][1] - col[0][2]);
}
}  // namespace

TEST_CASE("Timoshenko frequency: the free-end determinant of an independent shooting solve vanishes there",
          "[analytic]") {
    double k = cowperShearCoefficient(nu);
    for (double L : {10.0, 20.0}) {
        double w = 2 * M_PI * timoshenkoFrequency(E, nu, rho, L, h, k);
        // The determinant changes sign across the root, within 1e-6 relative.
        CHECK(shootingDet(w * (1 - 1e-6), L, k) * shootingDet(w * (1 + 1e-6), L, k) < 0);
    }
}

TEST_CASE("plane strain is plane stress with E/(1-nu^2), nu/(1-nu)", "[analytic]") {
    auto m = planeStrainEquivalent(E, nu);
    // The in-plane Lame constants must be those of plane strain.
    double lambdaStrain = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
    CHECK(m.E * m.nu / (1 - m.nu * m.nu) == Approx(lambdaStrain));
    CHECK(m.E / (2 * (1 + m.nu)) == Approx(mu));
}
