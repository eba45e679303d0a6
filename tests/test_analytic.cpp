// The analytic references against the paper's published numbers (Table 2,
// the text after Eq. 20) and against independent limits.
#include "beam.hpp"
#include "layered_beam.hpp"
#include "layered_cylinder.hpp"
#include "lame.hpp"
#include "compliant_pipe.hpp"
#include "plane_wave.hpp"
#include "oscillating_shear.hpp"
#include "suction_couette.hpp"
#include "compliant_channel.hpp"
#include "catch.hpp"
#include <cmath>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

using namespace unifsi::analytic;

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

TEST_CASE("layered beam: one material in layers is the rectangle (EI = E h^3/12, kappa = 5/6)", "[analytic][layered]") {
    const std::vector<Layer> one{{E, nu, rho, 2.0}}, three{{E, nu, rho, 0.5}, {E, nu, rho, 1.2}, {E, nu, rho, 0.3}};
    for (const auto& layers : {one, three}) {
        const BeamSection s = layeredSection(layers);
        const double G = E / (2 * (1 + nu));
        CHECK(s.EI == Approx(E * 8.0 / 12).epsilon(1e-14));
        CHECK(s.shearStiffness == Approx(5.0 / 6 * G * 2.0).epsilon(1e-13));
        CHECK(s.rhoA == Approx(rho * 2.0).epsilon(1e-14));
        CHECK(neutralAxis(layers) == Approx(1.0).epsilon(1e-14));
        // ...and the Timoshenko frequency of that section is the rectangle's
        CHECK(timoshenkoFrequency(s, 10.0) == Approx(timoshenkoFrequency(E, nu, rho, 10.0, 2.0, 5.0 / 6)).epsilon(1e-12));
    }
}

TEST_CASE("layered beam: the shear compliance against a direct quadrature of Q(y)^2/G", "[analytic][layered]") {
    // Stiff bottom, soft top (1:10), different nu: Q(y) = int_y^top E (y'-y0) dy'
    // summed by the midpoint rule on 20000 strips (error ~1e-9 relative).
    const std::vector<Layer> layers{{200e9, 0.25, 7800, 0.5}, {20e9, 0.35, 2000, 0.5}};
    const BeamSection s = layeredSection(layers);
    const int n = 20000;
    const double dy = 1.0 / n;
    auto Eof = [&](double y) { return y < 0.5 ? 200e9 : 20e9; };
    auto Gof = [&](double y) { return y < 0.5 ? 200e9 / 2.5 : 20e9 / 2.7; };
    double EA = 0, EAy = 0;
    for (int i = 0; i < n; ++i) {
        const double y = (i + 0.5) * dy;
        EA += Eof(y) * dy;
        EAy += Eof(y) * y * dy;
    }
    const double y0 = EAy / EA;
    double EI = 0;
    for (int i = 0; i < n; ++i) {
        const double y = (i + 0.5) * dy;
        EI += Eof(y) * (y - y0) * (y - y0) * dy;
    }
    double Q = 0, compliance = 0;  // from the top down
    for (int i = n - 1; i >= 0; --i) {
        const double y = (i + 0.5) * dy;
        const double Qmid = Q + Eof(y) * (y - y0) * 0.5 * dy;
        compliance += Qmid * Qmid / Gof(y) * dy;
        Q += Eof(y) * (y - y0) * dy;
    }
    CHECK(neutralAxis(layers) == Approx(y0).epsilon(1e-9));
    CHECK(s.EI == Approx(EI).epsilon(1e-8));
    CHECK(s.shearStiffness == Approx(EI * EI / compliance).epsilon(1e-6));
    CHECK(std::abs(Q) < 1e-6 * s.EI);  // the first moment about the neutral axis vanishes
}

TEST_CASE("layered cylinder: two equal layers are Lame's cylinder; unequal ones keep u_r and sigma_rr continuous",
          "[analytic][layered]") {
    const LameCylinder lame(1.0, 1.0, 1e6, 4e9, 0.3);
    const LayeredCylinder same(1.0, {{4e9, 0.3, 1.4}, {4e9, 0.3, 2.0}}, true, 1e6);
    for (double r : {1.0, 1.2, 1.4, 1.7, 2.0}) {
        CHECK(same.radialDisplacement(r) == Approx(lame.radialDisplacement(r)).epsilon(1e-12));
        CHECK(same.sigmaTT(r) == Approx(lame.sigmaTT(r)).epsilon(1e-12));
        CHECK(same.solidPressure(r) == Approx(lame.solidPressure(r)).epsilon(1e-12));
    }
    const LayeredCylinder two(1.0, {{4e9, 0.3, 1.5}, {40e9, 0.2, 2.0}}, true, 1e6);
    const double below = 1.5 * (1 - 1e-12), above = 1.5;
    CHECK(two.radialDisplacement(below) == Approx(two.radialDisplacement(above)).epsilon(1e-9));
    CHECK(two.sigmaRR(below) == Approx(two.sigmaRR(above)).epsilon(1e-9));
    CHECK(two.sigmaRR(1.0) == Approx(-1e6).epsilon(1e-12));
    CHECK(std::abs(two.sigmaRR(2.0)) < 1e-6);
    // The pressure is constant in each layer (-2K A) and jumps at the interface.
    CHECK(two.solidPressure(1.1) == Approx(two.solidPressure(1.45)).epsilon(1e-12));
    CHECK(std::abs(two.solidPressure(1.45) - two.solidPressure(1.55)) > 0.1 * 1e6);
}

TEST_CASE("plane wave on water-steel: the speeds, impedances and R of the tables; energy conserved", "[analytic][fsi]") {
    // Published (Olympus NDT velocity and impedance tables; Kinsler et al.):
    // water 1480 m/s, 1.48 MRayl; steel (1020) longitudinal 5890 m/s, 46 MRayl.
    const PlaneWaveInterface w{1000, 2.2e9, 200e9, 0.3, 7850};
    CHECK(w.fluidSpeed() == Approx(1480).epsilon(0.005));
    CHECK(w.solidSpeed() == Approx(5890).epsilon(0.01));
    CHECK(w.fluidImpedance() == Approx(1.48e6).epsilon(0.005));
    CHECK(w.solidImpedance() == Approx(46e6).epsilon(0.01));
    CHECK(w.reflection() == Approx((46 - 1.48) / (46 + 1.48)).epsilon(0.002));
    // T = 1 + R (continuity of stress), and the reflected and transmitted
    // energy fluxes add up to the incident one: R^2 + (Z_f/Z_s) T^2 = 1.
    CHECK(w.transmission() == Approx(1 + w.reflection()).epsilon(1e-14));
    CHECK(w.reflection() * w.reflection() + w.fluidImpedance() / w.solidImpedance() * w.transmission() * w.transmission() ==
          Approx(1.0).epsilon(1e-14));
    // The solid pressure over the normal stress in uniaxial strain, K/(lambda+2mu)
    const double mu = 200e9 / 2.6, lambda = 200e9 * 0.3 / (1.3 * 0.4);
    CHECK(w.pressureJump() == Approx((lambda + 2 * mu / 3) / (lambda + 2 * mu)).epsilon(1e-14));
}

TEST_CASE("oscillating shear: Stokes' second problem, the ODEs and the interface conditions hold", "[analytic][fsi]") {
    // A water layer 10 delta deep on a nearly rigid layer: Stokes' second
    // problem, |U|/V = exp(-s/delta) at the distance s below the moving wall,
    // the phase lagging by s/delta (Stokes 1851; Schlichting, Boundary-Layer Theory, sec. 5.3).
    const double omega = 2 * M_PI * 10, eta = 1e-3, rho = 1000, delta = std::sqrt(2 * eta / (rho * omega));
    const OscillatingShear stokes{rho, eta, 10 * delta, 7850, 80e9, 1e-9, 1.0, omega};
    CHECK(stokes.penetrationDepth() == Approx(delta));
    for (double s : {0.5, 1.0, 2.0}) {
        const auto U = stokes.amplitude(stokes.Hs + stokes.Hf - s * delta);
        CHECK(std::abs(U) == Approx(std::exp(-s)).epsilon(1e-6));
        CHECK(std::arg(U) == Approx(-s).epsilon(1e-6));
    }
    // A soft solid under a viscous layer: each ODE by central differences, the
    // velocity and the shear stress continuous at the interface, U = V on top.
    const OscillatingShear os{1000, 0.5, 0.02, 1100, 2e4, 0.01, 0.1, 2 * M_PI * 20};
    const double h = 1e-6;
    auto second = [&](double y) { return (os.amplitude(y + h) - 2.0 * os.amplitude(y) + os.amplitude(y - h)) / (h * h); };
    const double k2 = os.omega * os.omega * os.rhoS / os.muS;
    const std::complex<double> q2(0, os.omega * os.rhoF / os.eta);
    CHECK(std::abs(second(0.005) + k2 * os.amplitude(0.005)) < 1e-5 * k2 * std::abs(os.amplitude(0.005)));
    CHECK(std::abs(second(0.02) - q2 * os.amplitude(0.02)) < 1e-5 * std::abs(q2) * std::abs(os.amplitude(0.02)));
    CHECK(std::abs(os.amplitude(os.Hs + 1e-12) - os.amplitude(os.Hs)) < 1e-9);
    CHECK(os.shearStress(os.Hs + 1e-12, 0.013) == Approx(os.shearStress(os.Hs, 0.013)).epsilon(1e-6));
    CHECK(std::abs(os.amplitude(0.0)) < 1e-15);
    CHECK(os.velocity(os.Hs + os.Hf, 0.0123) == Approx(0.1 * std::sin(os.omega * 0.0123)).epsilon(1e-12));
}

TEST_CASE("Couette flow with suction: the asymptotic suction profile, the linear limit and the ODE", "[analytic][fsi]") {
    // A thin layer (Re = 200): near the moving wall the asymptotic suction
    // profile u/U0 = exp(-V s/nu), s the distance from the wall, whose
    // displacement thickness is nu/V (Schlichting & Gersten, Boundary-Layer Theory).
    const SuctionCouette thin{1.0, 0.2, 1e-3, 1.0};
    CHECK(thin.reynolds() == Approx(200));
    for (double s : {0.002, 0.005, 0.02})
        CHECK(thin.velocity(thin.h - s) == Approx(std::exp(-thin.V * s / thin.nu)).epsilon(1e-12));
    CHECK(thin.displacementThickness() == Approx(thin.nu / thin.V).epsilon(1e-12));
    // The displacement thickness by quadrature (Simpson, 2000 intervals) for a thick layer
    const SuctionCouette c{2.0, 0.1, 0.01, 1.0};
    const int n = 2000;
    double integral = 0;
    for (int i = 0; i <= n; ++i) integral += (i == 0 || i == n ? 1 : i % 2 ? 4 : 2) * c.velocity(c.h * i / n) / c.U0;
    CHECK(integral * c.h / (3 * n) == Approx(c.displacementThickness()).epsilon(1e-9));
    // Re -> 0: the linear Couette profile
    const SuctionCouette slow{1.0, 1e-9, 1.0, 1.0};
    CHECK(slow.velocity(0.3) == Approx(0.3).epsilon(1e-8));
    // V u' = nu u'' by central differences, and the walls' values
    const double d = 1e-4, y = 0.8;
    const double u1 = (c.velocity(y + d) - c.velocity(y - d)) / (2 * d);
    const double u2 = (c.velocity(y + d) - 2 * c.velocity(y) + c.velocity(y - d)) / (d * d);
    CHECK(c.V * u1 == Approx(c.nu * u2).epsilon(1e-6));
    CHECK(c.velocity(0.0) == 0.0);
    CHECK(c.velocity(c.h) == Approx(c.U0).epsilon(1e-14));
}

TEST_CASE("compliant channel: the long-wave speed, its rigid limit and the slowing it is built for", "[analytic][waves]") {
    // Water (c = 1483.2 m/s: 2.2 GPa, 1000 kg/m^3) in a rigid channel, and with walls
    const CompliantChannel rigid{1000, 2.2e9, 0.01, 0.005, 1e30};
    CHECK(rigid.speed() == Approx(1483.2397).epsilon(1e-7));
    // 1/c^2 = rho (1/K + e/(a M)) evaluated directly
    const CompliantChannel soft{1000, 2.2e9, 0.01, 0.005, 1.375e8};
    CHECK(soft.speed() == Approx(1.0 / std::sqrt(1000 * (1 / 2.2e9 + 0.005 / (0.01 * 1.375e8)))).epsilon(1e-12));
    CHECK(soft.liquidSpeed() / soft.speed() == Approx(3.0).epsilon(1e-12));  // K e/(a M) = 8
    CHECK(CompliantChannel::modulusFor(2.2e9, 0.01, 0.005, 3.0) == Approx(1.375e8).epsilon(1e-12));
    // The same compliance from a thicker, stiffer wall gives the same speed
    const CompliantChannel thick{1000, 2.2e9, 0.01, 0.02, 5.5e8};
    CHECK(thick.speed() == Approx(soft.speed()).epsilon(1e-12));
}

TEST_CASE("Lame sphere: the boundary tractions, equilibrium, Hooke's law and the published inner hoop stress",
          "[analytic][axisymmetric]") {
    const double E = 4e9, nu = 0.3, p = 1e6;
    const LameSphere s(1.0, 1.0, p, E, nu);
    CHECK(s.sigmaRR(1.0) == Approx(-p).epsilon(1e-12));
    CHECK(std::abs(s.sigmaRR(2.0)) < 1e-9 * p);
    // Timoshenko & Goodier: sigma_tt(a) = p (b^3 + 2a^3)/(2(b^3 - a^3)) = 10/14 p for b = 2a
    CHECK(s.sigmaTT(1.0) == Approx(p * 10.0 / 14.0).epsilon(1e-12));
    for (double R : {1.1, 1.5, 1.9}) {
        // d(sigma_RR)/dR + 2 (sigma_RR - sigma_tt)/R = 0 (central difference, error ~ h^2)
        const double h = 1e-5, dS = (s.sigmaRR(R + h) - s.sigmaRR(R - h)) / (2 * h);
        CHECK(std::abs(dS + 2 * (s.sigmaRR(R) - s.sigmaTT(R)) / R) < 1e-6 * p);
        // the hoop strain u/R is Hooke's (sigma_tt - nu (sigma_RR + sigma_tt))/E
        CHECK(s.radialDisplacement(R) / R == Approx((s.sigmaTT(R) - nu * (s.sigmaRR(R) + s.sigmaTT(R))) / E).epsilon(1e-12));
        // and the radial strain du/dR is (sigma_RR - 2 nu sigma_tt)/E
        const double du = (s.radialDisplacement(R + h) - s.radialDisplacement(R - h)) / (2 * h);
        CHECK(du == Approx((s.sigmaRR(R) - 2 * nu * s.sigmaTT(R)) / E).epsilon(1e-6));
        CHECK(s.pressure(R) == Approx(-(s.sigmaRR(R) + 2 * s.sigmaTT(R)) / 3).epsilon(1e-12));
    }
}

TEST_CASE("compliant pipe: the thick-wall forms against Lame's tube and their thin-wall limit, Korteweg's formula",
          "[analytic][waves]") {
    using unifsi::analytic::AxialRestraint;
    using unifsi::analytic::CompliantPipe;
    const double p = 1e5;
    // With nu = 0 plane strain is the free tube too: u(a) of Lame's cylinder gives (1/A) dA/dp = 2 u(a)/(a p)
    const CompliantPipe pipe{1000, 2.2e9, 0.01, 0.002, 2e10, 0.0};
    const LameCylinder lame(0.01, 0.002, p, 2e10, 0.0);
    CHECK(pipe.distensibility() == Approx(2 * lame.radialDisplacement(0.01) / (0.01 * p)).epsilon(1e-12));
    CHECK(pipe.hoopStrain(p, 0.011) == Approx(lame.radialDisplacement(0.011) / 0.011).epsilon(1e-12));
    // Anchored (eps_z = 0) is Lame's plane strain for any nu
    const CompliantPipe anchored{1000, 2.2e9, 0.01, 0.002, 2e10, 0.3, AxialRestraint::anchored};
    const LameCylinder lame3(0.01, 0.002, p, 2e10, 0.3);
    CHECK(anchored.distensibility() == Approx(2 * lame3.radialDisplacement(0.01) / (0.01 * p)).epsilon(1e-12));
    // Closed ends: Lame's radial and hoop stresses with the end caps' axial
    // stress p a^2/(b^2 - a^2), the hoop strain at a by Hooke's law
    const CompliantPipe closed{1000, 2.2e9, 0.01, 0.002, 2e10, 0.3, AxialRestraint::closedEnds};
    const double szClosed = p * 0.01 * 0.01 / (0.012 * 0.012 - 0.01 * 0.01);
    const double hoopClosed = (lame3.sigmaTT(0.01) - 0.3 * (lame3.sigmaRR(0.01) + szClosed)) / 2e10;
    CHECK(closed.distensibility() == Approx(2 * hoopClosed / p).epsilon(1e-12));
    CHECK(closed.psi() == Approx(0.85));
    // Thin walls: the thick forms tend to Korteweg's with psi = 1, 1 - nu^2 and 1 - nu/2 (relative difference ~ e/D)
    for (AxialRestraint r : {AxialRestraint::free, AxialRestraint::anchored, AxialRestraint::closedEnds}) {
        double last = 1;
        for (double e : {1e-3, 1e-4, 1e-5}) {
            const CompliantPipe thin{1000, 2.2e9, 0.01, e, 2e10 * 1e-3 / e, 0.3, r};
            const double gap = std::abs(thin.thickSpeed() / thin.kortewegSpeed() - 1);
            CHECK(gap < last);
            last = gap;
        }
        CHECK(last < 1e-5 / 0.02);  // below e/D
    }
    // Water in a rigid pipe: sqrt(K/rho) = 1483 m/s; Joukowsky: 1000 * 1483 * 1 m/s = 1.483 MPa
    CHECK(pipe.rigidSpeed() == Approx(1483.24).epsilon(1e-5));
    CHECK(pipe.joukowsky(pipe.rigidSpeed(), 1.0) == Approx(1.48324e6).epsilon(1e-5));
    // The wall's modulus that slows the thin-wall wave three times
    const double E3 = CompliantPipe::modulusFor(2.2e9, 0.01, 5e-4, 1.0, 3.0);
    const CompliantPipe slow{1000, 2.2e9, 0.01, 5e-4, E3, 0.0};
    CHECK(slow.rigidSpeed() / slow.kortewegSpeed() == Approx(3.0).epsilon(1e-12));
}
