// The time-scheme theory against a direct step-by-step integration of the
// oscillator, its known limits, and the paper's measured dissipation.
#include "time_schemes.hpp"
#include "catch.hpp"
#include <cmath>
#include <vector>
#include "observed_order.hpp"

using namespace unifsi::analytic;

namespace {
const SchemeKind all[] = {SchemeKind::displacementEuler, SchemeKind::displacementBDF2,
                          SchemeKind::velocityPressureEuler, SchemeKind::velocityPressureBDF2};

// The oscillator x'' = -w^2 x (dt = 1) advanced step by step with the scheme's
// own recurrences, written out independently of the matrix, from a unit-
// amplitude start (history at rest before: x = 1, v = 0 at every past level).
struct Oscillator {
    SchemeKind s;
    double w;
    double D0 = 1, Dm = 1, V0 = 0, Vm = 0;  // D^n, D^{n-1}, rate^n, rate^{n-1}
    void step() {
        const bool bdf2 = s == SchemeKind::displacementBDF2 || s == SchemeKind::velocityPressureBDF2;
        const double c0 = bdf2 ? 1.5 : 1.0, c1 = bdf2 ? -2.0 : -1.0, c2 = bdf2 ? 0.5 : 0.0;
        double D1, V1;
        if (s == SchemeKind::displacementEuler || s == SchemeKind::displacementBDF2) {
            // c0 (c0 D1 + c1 D0 + c2 Dm) + c1 V0 + c2 Vm = -w^2 D1
            D1 = -(c0 * (c1 * D0 + c2 * Dm) + c1 * V0 + c2 * Vm) / (c0 * c0 + w * w);
            V1 = c0 * D1 + c1 * D0 + c2 * Dm;
        } else {
            // D1 = D0 + (V1 + V0)/2 and c0 V1 + c1 V0 + c2 Vm = -w^2 D1: two unknowns
            // a V1 = b with a = c0 + w^2/2, b = -w^2 (D0 + V0/2) - c1 V0 - c2 Vm
            V1 = (-w * w * (D0 + 0.5 * V0) - c1 * V0 - c2 * Vm) / (c0 + 0.5 * w * w);
            D1 = D0 + 0.5 * (V1 + V0);
        }
        Dm = D0; D0 = D1; Vm = V0; V0 = V1;
    }
};

// The amplitude sqrt(x^2 + (v/w)^2) after n steps.
double integrate(SchemeKind s, double w, int n) {
    Oscillator o{s, w};
    for (int k = 0; k < n; ++k) o.step();
    return std::sqrt(o.D0 * o.D0 + (o.V0 / w) * (o.V0 / w));
}
}  // namespace

TEST_CASE("amplitude decay of each scheme: theory against step-by-step integration", "[analytic][time]") {
    for (SchemeKind s : all)
        for (double w : {0.02, 0.1, 0.5}) {
            // Decay from one period after the start (when the spurious roots of
            // BDF2 have died out) to ~30 periods, whole periods apart.
            const int period = static_cast<int>(std::lround(2 * M_PI / w));
            const int n0 = period, n = 30 * period;
            double theory = std::pow(schemeProperties(s, w).amplitudePerStep, n - n0);
            double direct = integrate(s, w, n) / integrate(s, w, n0);
            INFO("scheme " << static_cast<int>(s) << " w " << w << ": theory " << theory << ", direct " << direct);
            // sqrt(x^2 + (v/w)^2) is not exactly the mode's invariant (v is the
            // scheme's rate): it wobbles with the phase by O(w^2).
            CHECK(direct == Approx(theory).epsilon(0.02 + w * w));
        }
}

TEST_CASE("numerical damping vanishes at the scheme's order as omega dt -> 0", "[analytic][time][order]") {
    // Euler: zeta ~ w (ratio 2 per halving); BDF2: zeta ~ w^3 (ratio 8).
    for (SchemeKind s : all) {
        bool bdf2 = s == SchemeKind::displacementBDF2 || s == SchemeKind::velocityPressureBDF2;
        double r = schemeProperties(s, 0.02).dampingRatio / schemeProperties(s, 0.01).dampingRatio;
        double p = std::log2(r);
        INFO("scheme " << static_cast<int>(s) << ": damping order " << p);
        CHECK(p == Approx(bdf2 ? 3.0 : 1.0).margin(0.05));
        CHECK(schemeProperties(s, 0.01).dampingRatio > 0);  // all dissipative, none unstable
        CHECK(std::abs(schemeProperties(s, 0.01).periodError) < 1e-3);
    }
}

TEST_CASE("Euler with the trapezoidal Eq. 8 predicts the paper's measured dissipation", "[analytic][time][paper]") {
    // The paper: the peak of the 20x5 beam's end displacement (3.32 Hz, dt = 1e-4 s)
    // loses 14.7% over 30 s and 33.3% over 100 s with Euler implicit.  One mode of
    // the scheme predicts it within one percentage point.
    const double omega = 2 * M_PI * 3.32;
    CHECK(100 * stepResponsePeakLoss(SchemeKind::velocityPressureEuler, omega, 1e-4, 30) == Approx(14.7).margin(1.0));
    CHECK(100 * stepResponsePeakLoss(SchemeKind::velocityPressureEuler, omega, 1e-4, 100) == Approx(33.3).margin(1.0));
    // ...and BDF2 is "much smaller": below 0.01% over 30 s.
    CHECK(100 * stepResponsePeakLoss(SchemeKind::velocityPressureBDF2, omega, 1e-4, 30) < 0.01);
}

namespace {
// The same recurrences as integrate(), returning the mean period (in steps)
// between the first and last up-crossing of D through 0 after the first period,
// linearly interpolated.
double measuredPeriod(SchemeKind s, double w, int periods) {
    Oscillator o{s, w};
    std::vector<double> up;
    const int n = static_cast<int>((periods + 1) * 2 * M_PI / w);
    for (int k = 0; k < n; ++k) {
        const double before = o.D0;
        o.step();
        if (k * w > 2 * M_PI && before < 0 && o.D0 >= 0) up.push_back(k + before / (before - o.D0));
    }
    return (up.back() - up.front()) / (up.size() - 1);
}
}  // namespace

TEST_CASE("period error of each scheme: theory against step-by-step integration, and its order", "[analytic][time]") {
    for (SchemeKind s : all)
        for (double w : {0.05, 0.1, 0.3}) {
            const double theory = 2 * M_PI / w * (1 + schemeProperties(s, w).periodError);
            const double direct = measuredPeriod(s, w, 40);
            INFO("scheme " << static_cast<int>(s) << " w " << w << ": period theory " << theory << ", direct " << direct
                           << " steps (period error " << schemeProperties(s, w).periodError << ")");
            // Linear interpolation of a crossing errs by O(w^3) of a step per
            // crossing (curvature ~0 at a zero), averaged over 40 periods.
            CHECK(direct == Approx(theory).epsilon(1e-5));
        }
    // All four schemes are second-order accurate in phase: the period error
    // falls by 4 per halving of omega dt (Euler is first order only in amplitude).
    for (SchemeKind s : all) {
        const double p = observedOrder(schemeProperties(s, 0.02).periodError, schemeProperties(s, 0.01).periodError);
        INFO("scheme " << static_cast<int>(s) << ": period error order " << p);
        CHECK(p == Approx(2.0).margin(0.05));
    }
}
