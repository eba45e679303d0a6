// Stability of the discretisations as they are solved: the spectral radius of
// the coupled step's homogeneous map y' = S y (CoupledStep::stepMatrix).
// A radius above 1 is a growing mode, however slow; the tolerance 1e-8 is far
// above the probes' round-off (~1e-11) and far below the growth once measured
// with a linearly extrapolated wall pressure (5e-6 to 2e-4 per step).
#include "beam_scene.hpp"
#include "formulations/displacement_solver.hpp"
#include "run/run.hpp"
#include "io/signal.hpp"
#include "beam.hpp"
#include "time_schemes.hpp"
#include "formulations/velocity_pressure_solver.hpp"
#include <Eigen/Eigenvalues>
#include "catch.hpp"

using namespace unifsi;

namespace {
double spectralRadius(const json& j) {
    Scene s = parseScene(j);
    const Mesh mesh = buildMesh(s.mesh);
    auto form = makeFormulation(s, mesh);
    for (int i = 0; i < 3; ++i) form->advance();  // past BDF2's start
    const CoupledStep* c = nullptr;
    c = form->coupledStep();
    REQUIRE(c);
    Eigen::EigenSolver<Eigen::MatrixXd> es(c->stepMatrix(), false);
    return es.eigenvalues().cwiseAbs().maxCoeff();
}
// The 20x5 beam's dynamic maximum in beam theory: twice the static end
// deflection of Eq. 19 (0.679 m, Table 2); a bounded run stays below twice it.
const double kBeam20x5DynamicMax = 2 * analytic::cantileverEndDeflection(1e6, 20, 5, 4e9, 0.3);

json beam(const char* formulation, double dt) {
    json j = unifsi::test::beamScene(20, 5, "strain", 1.0);
    j["formulation"] = formulation;
    j["time"]["dt"] = dt;
    j["solver"] = {{"strategy", "coupled"}};
    return j;
}
}  // namespace

TEST_CASE("displacement formulation: every mode decays (Euler, dt = 1e-4 and 1e-6 s)", "[stability]") {
    for (double dt : {1e-4, 1e-6}) {
        const double rho = spectralRadius(beam("displacement", dt));
        INFO("dt " << dt << ": spectral radius " << rho);
        CHECK(rho < 1.0);
    }
}

TEST_CASE("velocity-pressure, traction balance: no growing mode down to dt = 1e-6 s", "[stability][vp]") {
    for (double dt : {1e-4, 1e-5, 1e-6}) {
        json j = beam("velocity-pressure", dt);
        j["pressure_bc"] = "traction-balance";
        const double rho = spectralRadius(j);
        INFO("dt " << dt << ": spectral radius - 1 = " << rho - 1);
        CHECK(rho < 1.0 + 1e-8);
    }
}

TEST_CASE("velocity-pressure in a box of fixed walls: no growing mode at dt = 1e-5 s", "[stability][vp]") {
    // The wall pressure is the owner's value (velocity_pressure_solver.cpp):
    // with a linear extrapolation this box had a radius of 1.00017.
    json j = beam("velocity-pressure", 1e-5);
    j["pressure_bc"] = "normal-momentum";
    for (const char* side : {"right", "bottom", "top"}) j["boundaries"][side] = {{"type", "fixed"}};
    j["probes"] = json::array({{{"name", "c"}, {"point", {1.0, 0.0}}}});
    const double rho = spectralRadius(j);
    INFO("spectral radius - 1 = " << rho - 1);
    CHECK(rho < 1.0 + 1e-8);
}

namespace {
// The tip's oscillation of a run: max |tip| and the decay per period of its
// peaks above the mean after the first (a fit of exp(rate t)).
struct TipRun {
    double maxAbs = 0, decayPerPeriod = NAN, frequency = NAN;
    bool diverged = false;
};
TipRun tipRun(const json& j) {
    Scene s = parseScene(j);
    RunResult r = runScene(s, false);
    TipRun out;
    out.diverged = !r.divergence.empty();
    std::vector<double> y;
    for (const Vec2& v : r.probes.at(0).values) y.push_back(v.y());
    for (double v : y) out.maxAbs = std::max(out.maxAbs, std::abs(v));
    SignalStats st = analyseSignal(r.t, y);
    out.frequency = st.frequency;
    Envelope env = envelope(r.t, y, st.mean);
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (size_t k = 1; k < env.peak.size(); ++k) {
        const double a = std::log(env.peak[k] - st.mean);
        sx += env.t[k], sy += a, sxx += env.t[k] * env.t[k], sxy += env.t[k] * a;
        ++n;
    }
    if (n >= 3) out.decayPerPeriod = 1 - std::exp((n * sxy - sx * sy) / (n * sxx - sx * sx) / st.frequency);
    return out;
}
}  // namespace

TEST_CASE("Courant number 10: bounded over 300 steps, decaying at the time scheme's predicted rate", "[stability][courant]") {
    // dt = 10 dx / c (c the dilatational wave speed, 20x5 cells): the implicit
    // steps are unconditionally stable; what the fundamental loses per period
    // is Euler's amplification at omega dt (analytic/time_schemes), within the
    // fit's scatter of a few points (higher modes in the first peaks).
    using namespace unifsi::analytic;
    const double c = dilatationalSpeedPlaneStrain(4e9, 0.3, 1450), dt = 10 * 1.0 / c;
    for (auto [formulation, kind] : {std::pair{"displacement", SchemeKind::displacementEuler},
                                     std::pair{"velocity-pressure", SchemeKind::velocityPressureEuler}}) {
        json j = beam(formulation, dt);
        j["pressure_bc"] = "traction-balance";
        if (std::string(formulation) == "displacement") j.erase("pressure_bc");
        j["time"] = {{"scheme", "euler"}, {"dt", dt}, {"end", 300 * dt}};
        const TipRun r = tipRun(j);
        const double predicted = 1 - std::pow(schemeProperties(kind, 2 * M_PI * r.frequency * dt).amplitudePerStep, 1 / (r.frequency * dt));
        INFO(formulation << ": max |tip| " << r.maxAbs << " m, decay per period " << r.decayPerPeriod << ", theory " << predicted);
        CHECK_FALSE(r.diverged);
        CHECK(r.maxAbs < 2 * kBeam20x5DynamicMax);
        CHECK(r.decayPerPeriod == Approx(predicted).margin(0.05));
    }
    // BDF2 at the same step: bounded too, and far less damped.
    json j = beam("velocity-pressure", dt);
    j["pressure_bc"] = "traction-balance";
    j["time"] = {{"scheme", "bdf2"}, {"dt", dt}, {"end", 300 * dt}};
    const TipRun r = tipRun(j);
    CHECK_FALSE(r.diverged);
    CHECK(r.maxAbs < 2 * kBeam20x5DynamicMax);
    CHECK(std::abs(r.decayPerPeriod) < 0.03);
}

TEST_CASE("nu = 0.5 runs in the velocity-pressure formulation: bounded, no growing mode", "[stability][incompressible]") {
    for (const char* scheme : {"euler", "bdf2"}) {
        json j = beam("velocity-pressure", 1e-4);
        j["pressure_bc"] = "traction-balance";
        j["material"]["nu"] = 0.5;
        j["time"]["scheme"] = scheme;
        const double rho = spectralRadius(j);
        INFO(scheme << ": spectral radius - 1 = " << rho - 1);
        CHECK(rho < 1.0 + 1e-8);
        j["time"]["end"] = 0.02;  // 200 steps
        const TipRun r = tipRun(j);
        CHECK_FALSE(r.diverged);
        CHECK(r.maxAbs > 0);
        CHECK(r.maxAbs < 2 * kBeam20x5DynamicMax);
    }
}

// The cell-pressure closure (solver/README.md, "An energy-stable closure of
// traction faces"): the semi-discrete operator is self-adjoint in the energy
// inner product, so no mode grows at any dt -- only the trapezoidal rule's
// marginal modes (|r| = 1) remain.  1e-10 is the bound, 100 times the
// eigensolver's round-off measured here (radius - 1 <= 1e-14).
TEST_CASE("velocity-pressure, cell pressure: no growing mode from Courant number 1e-4 to 100", "[stability][vp]") {
    const double c = analytic::dilatationalSpeedPlaneStrain(4e9, 0.3, 1450);
    for (const char* scheme : {"euler", "bdf2"})
        for (double courant : {1e-4, 1e-2, 1.0, 100.0}) {
            json j = beam("velocity-pressure", courant * 1.0 / c);  // dx = 1 m
            j["pressure_bc"] = "cell-pressure";
            j["time"]["scheme"] = scheme;
            j["time"]["end"] = 10 * j["time"]["dt"].get<double>();
            const double rho = spectralRadius(j);
            INFO(scheme << " at Courant number " << courant << ": spectral radius - 1 = " << rho - 1);
            CHECK(rho <= 1.0 + 1e-10);
        }
}

namespace {
// The root mean square of the tip deflection's third difference over the
// second and the last tenth of a run, and their ratio: the growth of the high
// modes over the run.  The fundamental's third difference is (omega_1 dt)^3
// ~ 1e-15 of its amplitude, below the high modes' (and the probes' round-off):
// the ratio sees those modes alone; each window spans several periods of them.
double highModeGrowth(const json& j) {
    Scene s = parseScene(j);
    RunResult r = runScene(s, false);
    REQUIRE(r.divergence.empty());
    std::vector<double> y;
    for (const Vec2& v : r.probes.at(0).values) y.push_back(v.y());
    const size_t n = y.size(), tenth = n / 10;
    auto rms = [&](size_t from, size_t to) {
        double m = 0;
        for (size_t k = from; k + 2 < to; ++k) m += std::pow(y[k + 2] - 3 * y[k + 1] + 3 * y[k] - y[k - 1], 2);
        return std::sqrt(m / (to - from));
    };
    return rms(n - tenth, n) / rms(tenth, 2 * tenth);
}
}  // namespace

TEST_CASE("velocity-pressure, cell pressure: 1e5 steps at Courant number 1e-3 bounded", "[stability][vp][long]") {
    // At this dt Euler damps the high modes by less than 1e-5 per step, so a
    // growing pair like the normal-momentum closure's (2.3e-5 per step here,
    // the spectrum) shows over the run: measured 2.5 (the other high modes
    // share the RMS), against 0.995 for the cell-pressure closure.  The second
    // CHECK shows the test can fail.
    const double c = analytic::dilatationalSpeedPlaneStrain(4e9, 0.3, 1450), dt = 1e-3 / c;
    json j = beam("velocity-pressure", dt);
    j["time"] = {{"scheme", "euler"}, {"dt", dt}, {"end", 1e5 * dt}};
    j["output"] = {{"probe_every", 1}};
    j["pressure_bc"] = "cell-pressure";
    const double stable = highModeGrowth(j);
    j["pressure_bc"] = "normal-momentum";
    const double old = highModeGrowth(j);
    INFO("high-mode growth over 1e5 steps: cell pressure " << stable << ", normal momentum " << old);
    CHECK(stable < 1.2);
    CHECK(old > 2.0);
}
