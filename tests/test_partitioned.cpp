// The partitioned coupling (solver.strategy "partitioned", partitioned_step.hpp):
// the Dirichlet-Neumann iteration on the coupled step's own equations must
// reach the coupled solve's answer, to its tolerance, with either relaxation;
// and its scene keys are checked in one place.
#include "strategies/partitioned_step.hpp"
#include "run/run.hpp"
#include "scene/scene.hpp"
#include "scene_message.hpp"
#include "catch.hpp"
#include <cmath>
#include <fstream>

using namespace unifsi;

namespace {
json channel() {
    std::ifstream in("../studies/scenes/waves_channel.json");
    REQUIRE(in);
    json j = json::parse(in);
    // 0.3 m of channel, 60 x 6 cells, 120 steps of 3.375 us: the pulse's front
    j["mesh"]["length"] = 0.3, j["mesh"]["nx"] = 60, j["mesh"]["ny"] = 6;
    j["regions"][0]["cells"]["box"] = {{0, 0}, {0.3, 0.01}};
    j["time"]["dt"] = 3.375e-6, j["time"]["end"] = 120 * 3.375e-6;
    j["probes"] = json::array({{{"name", "a"}, {"point", {0.1, 0.001}}, {"quantity", {"p"}}}});
    return j;
}
// The pressure of every cell after the run, and the steps' iterations
std::vector<double> pressures(const json& j, double* meanIterations = nullptr) {
    Scene s = parseScene(j);
    const Mesh mesh = buildMesh(s.mesh);
    auto f = makeFormulation(s, mesh);
    double iterations = 0;
    for (long n = 0; n < s.time.steps; ++n) {
        const StepInfo info = f->advance();
        REQUIRE(info.converged);
        iterations += info.outer;
    }
    if (meanIterations) *meanIterations = iterations / s.time.steps;
    return f->pressure();
}
}  // namespace

// Measured: the largest difference from the coupled answer 3.2e-8 of the
// largest pressure with the iteration's tolerance 1e-10 on the scaled residual
// (1.2e-9 with 1e-13: it is the iteration's error, the equations the same),
// 19 and 33 iterations a step (Aitken, fixed 0.5); bound 1e-7.
TEST_CASE("partitioned coupling: the Dirichlet-Neumann iteration reaches the coupled answer", "[partitioned][fsi]") {
    const json base = channel();
    const std::vector<double> coupled = pressures(base);
    double scale = 0;
    for (double p : coupled) scale = std::max(scale, std::abs(p));
    REQUIRE(scale > 1e3);  // the pulse has entered
    // The third on the Krylov solve's step, whose right side and new history
    // are evaluations of the residual, not stored matrices (coupled_step.hpp).
    for (const auto& [aitken, how] : {std::pair<bool, const char*>{true, "auto"}, {false, "auto"}, {true, "krylov"}}) {
        CAPTURE(aitken, how);
        json j = base;
        j["solver"] = {{"strategy", "partitioned"}, {"aitken", aitken}, {"factorisation", how}};
        double iterations = 0;
        const std::vector<double> part = pressures(j, &iterations);
        CAPTURE(iterations);
        double d = 0;
        for (size_t i = 0; i < part.size(); ++i) d = std::max(d, std::abs(part[i] - coupled[i]));
        CHECK(d / scale < 1e-7);
        CHECK(iterations > 1);  // it iterates: the fluid and the solid are apart
    }
    // The coupled step itself by the Krylov solve on this fluid-solid system
    // (the multigrid aggregates the cells' velocity of both media): measured
    // 1.9e-9 of the largest pressure from the direct solve's (tolerance 1e-10).
    json j = base;
    j["solver"] = {{"strategy", "coupled"}, {"factorisation", "krylov"}};
    const std::vector<double> krylov = pressures(j);
    double d = 0;
    for (size_t i = 0; i < krylov.size(); ++i) d = std::max(d, std::abs(krylov[i] - coupled[i]));
    CAPTURE(d / scale);
    CHECK(d / scale < 1e-7);
}

TEST_CASE("partitioned coupling: its keys only with it, a fluid and a solid, a transient run", "[partitioned][input]") {
    const auto message = sceneMessage;
    json j = channel();
    j["solver"] = {{"strategy", "partitioned"}};
    REQUIRE(message(j) == "accepted");
    j["solver"]["relaxation"] = 1.5;
    CHECK_THAT(message(j), Contains("solver.relaxation") && Contains("(0, 1]"));
    j["solver"] = {{"strategy", "coupled"}, {"aitken", false}};
    CHECK_THAT(message(j), Contains("solver.aitken") && Contains("needs solver.strategy = \"partitioned\""));
    j["solver"] = {{"strategy", "partitioned"}, {"propagate", true}};
    j["output"] = {{"probe_every", 2}};
    CHECK_THAT(message(j), Contains("solver.propagate"));
    j = channel();
    j["solver"] = {{"strategy", "partitioned"}};
    j.erase("regions");
    j["boundaries"]["left"] = {{"type", "traction"}, {"pressure", 1e5}};
    j.erase("interface_pressure_bc");
    CHECK_THAT(message(j), Contains("solver.strategy") && Contains("no fluid region"));
    j = channel();
    j["solver"] = {{"strategy", "partitioned"}};
    j["time"] = {{"scheme", "static"}};
    j["boundaries"]["left"].erase("history");
    CHECK_THAT(message(j), Contains("solver.strategy") && Contains("static"));
}

// One row of reports/waves' added-mass test (a channel 0.2 m long, 40 x 6
// cells, incompressible liquid, rho_f/rho_s = 10, dt = 1e-5 s, 20 steps):
// measured, the segregated PISO (loops to 1e-8, at most 200) diverges in the
// first step, and so does the Dirichlet-Neumann iteration (Aitken: unconverged
// after 200 iterations in 3 steps, then diverged; fixed 0.5: diverged at once)
// -- the added-mass instability; the coupled solve runs.
TEST_CASE("added mass: at rho_f/rho_s = 10 the segregated PISO and the Dirichlet-Neumann iteration fail, the coupled solve runs",
          "[partitioned][fsi][waves]") {
    json j = channel();
    j["mesh"]["length"] = 0.2, j["mesh"]["nx"] = 40;
    j["regions"][0]["cells"]["box"] = {{0, 0}, {0.2, 0.01}};
    for (int r = 0; r < 2; ++r) j["regions"][r]["fluid"]["bulk_modulus"] = "incompressible";
    j["material"]["rho"] = 100.0;  // rho_f/rho_s = 10
    j["interface_pressure_bc"] = "cell-pressure";
    j["time"]["dt"] = 1e-5, j["time"]["end"] = 20 * 1e-5;
    // Whether a strategy fails within the 20 steps: an unconverged step or a divergence
    auto fails = [](const json& scene) {
        Scene s = parseScene(scene);
        const Mesh mesh = buildMesh(s.mesh);
        auto f = makeFormulation(s, mesh);
        try {
            for (long n = 0; n < s.time.steps; ++n)
                if (!f->advance().converged) return true;
        } catch (const DivergenceError&) {
            return true;
        }
        return false;
    };
    json seg = j;
    seg["solver"] = {{"strategy", "segregated"}};
    seg["piso"] = {{"outer", 200}, {"tolerance", 1e-8}};
    CHECK(fails(seg));
    for (bool aitken : {true, false}) {
        json part = j;
        part["solver"] = {{"strategy", "partitioned"}, {"aitken", aitken}, {"partitioned_max_iterations", 200}};
        CHECK(fails(part));
    }
    CHECK_FALSE(fails(j));  // coupled
}

namespace {
// The added-mass channel of reports/waves (40 x 6 cells, incompressible liquid,
// interface cell-pressure) with a wall of density rho_s, one step of dt, fixed
// relaxation w.
json addedMassStep(double rhoS, double dt, double w, int maxIterations = 200) {
    json j = channel();
    j["mesh"]["length"] = 0.2, j["mesh"]["nx"] = 40;
    j["regions"][0]["cells"]["box"] = {{0, 0}, {0.2, 0.01}};
    for (int r = 0; r < 2; ++r) j["regions"][r]["fluid"]["bulk_modulus"] = "incompressible";
    j["material"]["rho"] = rhoS;
    j["interface_pressure_bc"] = "cell-pressure";
    j["time"]["dt"] = dt, j["time"]["end"] = dt;
    j["solver"] = {{"strategy", "partitioned"}, {"aitken", false}, {"relaxation", w}, {"partitioned_max_iterations", maxIterations}};
    return j;
}
struct OneStep {
    InterfaceSpectrum spectrum;
    PartitionedStep::Result result;
    std::string divergence;  // the DivergenceError's message (empty: none)
};
OneStep oneStep(const json& j) {
    Scene s = parseScene(j);
    const Mesh mesh = buildMesh(s.mesh);
    auto f = makeFormulation(s, mesh);
    OneStep o;
    try {
        f->advance();
    } catch (const DivergenceError& e) {
        o.divergence = e.what();
    }
    REQUIRE(f->partitionedStep());
    o.spectrum = f->partitionedStep()->spectrum();
    o.result = f->partitionedStep()->lastResult();
    REQUIRE(o.spectrum.complete);
    return o;
}
}  // namespace

// Why the Dirichlet-Neumann iteration with fixed relaxation diverges at low
// density ratio (issue 40; solver/README.md, "Why the partitioned iteration
// diverges"): the error is multiplied per iteration by (1 - w) I + w M, M the
// interface operator.  Checked: the measured factor per iteration against
// max |1 - w (1 - lambda)| over M's eigenvalues, on both sides of the limit
// w < 2 Re(1 - lambda)/|1 - lambda|^2; and the mechanism's predictions: with the
// solid's one-step compliance at the interface its half cell's elastic h/(2M)
// (the wave crosses less than half a cell in a step), lambda does not fall with
// the solid's density and grows as 1/dt^2.  Measured (rho_s 1e5, dt 1e-5 s):
// lambda = -361.1, limit 0.0055, w = 0.5: factor 180.1 predicted, 180.8
// measured (the last 10 iterations); dt 1e-4 s: lambda = -5.91, limit 0.290,
// w = 0.25: 0.75 predicted (the modes near lambda = 0: 1 - w), 0.726 measured.
TEST_CASE("partitioned coupling: fixed relaxation's factor per iteration is its interface operator's", "[partitioned][fsi]") {
    // rho_f/rho_s = 0.01, dt = 1e-5 s: the study's diverging setting
    const OneStep a = oneStep(addedMassStep(1e5, 1e-5, 0.5));
    const std::complex<double> l = a.spectrum.eigenvalues.front();
    CAPTURE(l, a.spectrum.relaxationLimit(), a.result.factor());
    CHECK(l.real() < -100);
    CHECK(std::abs(l.imag()) < 1e-6 * std::abs(l));
    CHECK_THAT(a.divergence, Contains("solver.relaxation below") && Contains("solver.aitken") && Contains("eigenvalue"));
    CHECK_FALSE(Contains("piso").match(a.divergence));
    CHECK(a.result.factor() == Approx(a.spectrum.factor(0.5)).epsilon(0.02));
    CHECK(a.spectrum.relaxationLimit() < 0.01);

    // dt = 1e-4 s: a limit near 0.3; below it the iteration converges at the
    // predicted factor, above it the error grows at the predicted factor.
    const double limit = oneStep(addedMassStep(1e5, 1e-4, 0.1)).spectrum.relaxationLimit();
    CAPTURE(limit);
    REQUIRE(limit > 0.1);
    REQUIRE(limit < 1);
    for (const double w : {0.5 * limit, 0.9 * limit, 1.1 * limit}) {
        const OneStep b = oneStep(addedMassStep(1e5, 1e-4, w, 100));
        CAPTURE(w, b.result.iterations, b.result.factor(), b.spectrum.factor(w));
        CHECK(b.result.converged == (w < limit));
        CHECK(b.divergence.empty() == (w < limit));  // above it: grown past the right side in 100 iterations
        CHECK(b.result.factor() == Approx(b.spectrum.factor(w)).epsilon(0.05));
    }

    // The mechanism: a solid ten times heavier leaves lambda within 2%
    // (measured -357.5 against -361.1; were it the added mass over the
    // wall's mass, a tenth); a step ten times shorter multiplies it by 100
    // within 3% (measured 98.9).
    const double l1 = oneStep(addedMassStep(1e6, 1e-5, 0.5)).spectrum.eigenvalues.front().real();
    const double l2 = oneStep(addedMassStep(1e5, 1e-6, 0.5)).spectrum.eigenvalues.front().real();
    CAPTURE(l1, l2);
    CHECK(l1 / l.real() == Approx(1.0).epsilon(0.02));
    CHECK(l2 / l.real() == Approx(100.0).epsilon(0.03));
}

// An iteration left unconverged says so with its own keys and its spectrum.
TEST_CASE("partitioned coupling: an unconverged step names the partitioned keys", "[partitioned][fsi][input]") {
    json j = addedMassStep(1e5, 1e-4, 0.31, 30);  // above the limit 0.289: grows, slowly
    j["solver"]["allow_unconverged"] = false;
    Scene s = parseScene(j);
    const RunResult r = runScene(s, false);
    REQUIRE(r.unconvergedSteps == 1);
    REQUIRE(r.partitioned.on);
    CHECK(r.partitioned.relaxationLimit == Approx(0.289).epsilon(0.02));
    const Verdict v = verdictOf(s, r);
    CHECK(v.failed);
    std::string all;
    for (const auto& line : v.lines) all += line + "\n";
    CHECK_THAT(all, Contains("solver.partitioned_tolerance") && Contains("solver.partitioned_max_iterations") &&
                        Contains("solver.relaxation below 0.29") && Contains("interface iteration's error"));
    CHECK_FALSE(Contains("piso").match(all));
}
