// The partitioned coupling (solver.strategy "partitioned", partitioned_step.hpp):
// the Dirichlet-Neumann iteration on the coupled step's own equations must
// reach the coupled solve's answer, to its tolerance, with either relaxation;
// and its scene keys are checked in one place.
#include "run.hpp"
#include "scene.hpp"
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
