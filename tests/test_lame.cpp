// The Lame cylinder (analytic/lame): equilibrium, boundary values, Hooke's law
// in plane strain for the displacement, and the thin-wall limits.
#include "lame.hpp"
#include "catch.hpp"
#include <cmath>

using namespace unifsi::analytic;

TEST_CASE("Lame: equilibrium d(srr)/dr + (srr - stt)/r = 0 and the boundary values", "[analytic][lame]") {
    for (double h : {0.05, 0.5, 2.0}) {
        LameCylinder c(1.0, h, 1e6, 4e9, 0.3);
        CHECK(c.sigmaRR(c.a) == Approx(-1e6).epsilon(1e-12));
        CHECK(std::abs(c.sigmaRR(c.b)) < 1e-6);
        for (double s : {0.1, 0.3, 0.5, 0.7, 0.9}) {
            const double r = c.a + s * h, e = 1e-5 * h;
            const double dsrr = (c.sigmaRR(r + e) - c.sigmaRR(r - e)) / (2 * e);
            INFO("h " << h << " r " << r);
            // central difference error ~ e^2 srr''' ~ 1e-10 relative
            CHECK(std::abs(dsrr + (c.sigmaRR(r) - c.sigmaTT(r)) / r) < 1e-6 * std::abs(c.sigmaTT(r)) / h);
        }
    }
}

TEST_CASE("Lame: u_r satisfies Hooke's law in plane strain", "[analytic][lame]") {
    // eps_tt = u/r and eps_rr = du/dr from the stresses with sigma_zz = nu(srr + stt)
    LameCylinder c(0.8, 0.6, 2e6, 2e11, 0.3);
    for (double r : {0.85, 1.0, 1.3}) {
        const double e = 1e-6, u = c.radialDisplacement(r);
        const double err = (c.radialDisplacement(r + e) - c.radialDisplacement(r - e)) / (2 * e);
        const double szz = c.sigmaZZ(r);
        CHECK(u / r == Approx((c.sigmaTT(r) - c.nu * (c.sigmaRR(r) + szz)) / c.E).epsilon(1e-9));
        CHECK(err == Approx((c.sigmaRR(r) - c.nu * (c.sigmaTT(r) + szz)) / c.E).epsilon(1e-7));
        CHECK(c.solidPressure(r) == Approx(-2 * (1 + c.nu) * c.A() / 3).epsilon(1e-12));
    }
}

TEST_CASE("Lame: interface ratios and the thin-wall limits", "[analytic][lame]") {
    // sigma_tt(a)/p -> a/h (the thin-tube hoop stress p a / h) and
    // p_s/p_fi -> -(1+nu)/(3 h/a) as h/a -> 0; both grow without bound.
    CHECK(interfaceHoopRatio(0.01) == Approx(1 / 0.01).epsilon(0.01));
    CHECK(interfacePressureRatio(0.01, 0.3) == Approx(-1.3 / (3 * 0.01)).epsilon(0.01));
    // h/a = 1 (b = 2a): sigma_tt(a)/p = (4+1)/(4-1) = 5/3, p_s/p = -(2/3)(1.3)/3
    CHECK(interfaceHoopRatio(1.0) == Approx(5.0 / 3.0));
    CHECK(interfacePressureRatio(1.0, 0.3) == Approx(-2.0 / 3.0 * 1.3 / 3.0));
    LameCylinder c(1.0, 1.0, 1.0, 1.0, 0.3);
    CHECK(c.sigmaTT(1.0) == Approx(interfaceHoopRatio(1.0)));
    CHECK(c.solidPressure(1.0) == Approx(interfacePressureRatio(1.0, 0.3)));
}
