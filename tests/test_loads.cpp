// Loads that change in time, a start from the static solution, and gravity:
// each against an independent reference -- the mesh's own eigenfrequency and
// static deflection, the response of an oscillator to a ramp, and beam theory
// for a distributed load.
#include "beam.hpp"
#include "beam_scene.hpp"
#include "run/run.hpp"
#include "catch.hpp"
#include <cmath>

using namespace unifsi;
namespace an = unifsi::analytic;

namespace {
double tipFinal(const RunResult& r) { return r.probes[0].values.back().y(); }
}  // namespace

TEST_CASE("free vibration: released from its static deflection, the beam swings about zero at its eigenfrequency",
          "[loads]") {
    json base = test::beamScene(20, 5, "strain", 3.0);
    base["solver"] = {{"strategy", "coupled"}};
    json st = base;
    st["time"] = {{"scheme", "static"}};
    st["output"] = {{"fundamental_frequency", true}};
    const RunResult s = runScene(parseScene(st), false);
    const double delta = tipFinal(s), f1 = s.fundamentalFrequency;
    json fv = base;
    fv["time"] = {{"scheme", "bdf2"}, {"dt", 1e-4}, {"end", 3.0}};
    fv["initial"] = {{"displacement", "static"}};
    fv["boundaries"]["right"]["history"] = {{"type", "removed"}, {"at", 0}};
    const Scene scene = parseScene(fv);
    const RunResult r = runScene(scene, false);
    const json sum = summaryOf(scene, r)["probes"]["tip"]["y"];
    INFO("static " << delta << " m, f1 " << f1 << " Hz; free vibration max " << sum["max"] << ", min " << sum["min"]
                   << ", mean " << sum["mean"] << ", f " << sum["frequency_hz"]);
    CHECK(r.probes[0].values.front().y() == Approx(delta).epsilon(1e-12));  // it starts from the static shape
    CHECK(sum["max"].get<double>() == Approx(delta).epsilon(1e-3));          // and never exceeds it (BDF2 hardly damps)
    CHECK(std::abs(sum["mean"].get<double>()) < 0.01 * delta);              // about zero: the load is gone
    // A swing to the other side; the higher modes (released too) move the extremes by a few percent.
    CHECK(sum["min"].get<double>() == Approx(-delta).epsilon(0.03));
    // The time domain against the eigen-solve of the same semi-discrete system: BDF2's period error (w dt)^2/12
    // is 3e-7 here; what remains is the up-crossings' estimate over 10 periods with the higher modes in the signal.
    CHECK(sum["frequency_hz"].get<double>() == Approx(f1).epsilon(3e-3));
}

TEST_CASE("a slowly ramped load: no step-load overshoot, the oscillator's residual amplitude", "[loads]") {
    json j = test::beamScene(20, 5, "strain", 2.0);
    j["solver"] = {{"strategy", "coupled"}};
    j["time"] = {{"scheme", "bdf2"}, {"dt", 1e-4}, {"end", 2.0}};
    json st = j;
    st["time"] = {{"scheme", "static"}};
    st["output"] = {{"fundamental_frequency", true}};
    const RunResult s = runScene(parseScene(st), false);
    const double delta = tipFinal(s), wT2 = M_PI * s.fundamentalFrequency * 1.5;
    j["boundaries"]["right"]["history"] = {{"type", "ramp"}, {"duration", 1.5}};
    const Scene scene = parseScene(j);
    const RunResult r = runScene(scene, false);
    const json y = summaryOf(scene, r)["probes"]["tip"]["y"];
    // A ramp of duration T leaves the fundamental oscillating about delta with amplitude
    // delta |sin(w T/2)| / (w T/2) (a held step would swing to 2 delta); w from the mesh's eigen-solve.
    const double amplitude = std::abs(std::sin(wT2)) / wT2;
    INFO("static " << delta << ", ramp max " << y["max"] << ", final " << y["final"] << "; predicted overshoot " << amplitude);
    CHECK(y["max"].get<double>() / delta - 1 == Approx(amplitude).margin(0.005));  // measured 2.72% against 2.79%
    CHECK(std::abs(y["final"].get<double>() / delta - 1) < amplitude + 0.005);
}

TEST_CASE("gravity: a cantilever under its own weight against beam theory with shear", "[loads]") {
    json j = test::beamScene(80, 20, "stress", 1.0);
    j["solver"] = {{"strategy", "coupled"}};
    j["time"] = {{"scheme", "static"}};
    j["boundaries"]["right"]["traction"] = {0, 0};
    j["body_force"] = {0, -9.81};
    const double tip = tipFinal(runScene(parseScene(j), false));
    // Uniform load q = rho g h per unit depth: q L^4/(8 E I) + q L^2/(2 kappa G A) (Timoshenko beam, Cowper's kappa).
    const double E = 4e9, nu = 0.3, rho = 1450, L = 20, h = 5, q = rho * 9.81 * h, I = h * h * h / 12, G = E / (2 * (1 + nu));
    const double theory = q * std::pow(L, 4) / (8 * E * I) + q * L * L / (2 * an::cowperShearCoefficient(nu) * G * h);
    INFO("tip " << tip << " m, beam theory " << -theory << " m");
    // The 2D clamp and the load's distribution through the height are outside beam theory: a few percent at L/h = 4.
    CHECK(-tip == Approx(theory).epsilon(0.03));
}

TEST_CASE("a uniform initial velocity: the displacement grows as v t at the first step", "[loads]") {
    // A free strip on rollers top and bottom, moving sideways at 1 m/s: rigid translation along x.
    json j = test::beamScene(8, 2, "strain", 0.01);
    j["solver"] = {{"strategy", "coupled"}};
    j["boundaries"] = {{"left", {{"type", "traction"}}}, {"right", {{"type", "traction"}}},
                       {"bottom", {{"type", "symmetry"}}}, {"top", {{"type", "symmetry"}}}};
    j["time"] = {{"scheme", "euler"}, {"dt", 1e-3}, {"end", 0.01}};
    j["initial"] = {{"velocity", {1.0, 0.0}}};
    const RunResult r = runScene(parseScene(j), false);
    // No force acts: the body translates, D = v t exactly (a rigid motion is in the null space of div sigma).
    CHECK(r.probes[0].values.back().x() == Approx(0.01).epsilon(1e-9));
    CHECK(std::abs(r.probes[0].values.back().y()) < 1e-12);
}
