// Defaults that give the right answer, and runs that say loudly when they do
// not.  The case is the one a lecturer tried: a steel cantilever 2 m x 0.1 m
// (E = 210 GPa, nu = 0.3, rho = 7850 kg/m3, plane stress) under an end shear
// of 1e4 Pa, written without any solver key.  Before solver.strategy "auto"
// its segregated loops stopped unconverged (6% off, exit status 0) and damped
// the vibration within one period.
#include "beam.hpp"
#include "scene/resources.hpp"
#include "run/run.hpp"
#include "io/signal.hpp"
#include "time_schemes.hpp"
#include "catch.hpp"
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace unifsi;

namespace {

// The lecturer's scene, static, on nx x ny cells: no solver key at all.
json teacherBeam(int nx, int ny) {
    json j = json::parse(R"({
      "title": "Steel cantilever 2 m x 0.1 m",
      "formulation": "displacement",
      "mesh": {"type": "rectangle", "origin": [0, -0.05], "length": 2, "height": 0.1},
      "material": {"E": 210e9, "nu": 0.3, "rho": 7850},
      "plane": "stress",
      "boundaries": {"left": {"type": "fixed"}, "right": {"type": "traction", "traction": [0, 1e4]},
                     "bottom": {"type": "traction"}, "top": {"type": "traction"}},
      "time": {"scheme": "static"},
      "probes": [{"name": "tip", "point": [2, 0]}]
    })");
    j["mesh"]["nx"] = nx;
    j["mesh"]["ny"] = ny;
    return j;
}

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Runs ./unifsi with stderr kept; returns the exit status.
int program(const std::string& args, std::string& err) {
    const int rc = std::system(("./unifsi " + args + " > /dev/null 2> defaults.err").c_str());
    err = slurp("defaults.err");
    return WEXITSTATUS(rc);
}

void writeScene(const std::string& path, const json& j) { std::ofstream(path) << j.dump(2); }

}  // namespace

TEST_CASE("the teacher's static beam with defaults: coupled, within 1% of Timoshenko on 400x20", "[defaults]") {
    const json j = teacherBeam(400, 20);
    const Scene s = parseScene(j);
    CHECK(s.strategyChoice == "auto");
    CHECK(s.solver.strategy == Strategy::coupled);
    const RunResult r = runScene(s, false);
    const double tip = r.probes[0].values.back().y();
    // Eq. 19 (Timoshenko & Goodier, plane stress): 1.5275e-4 m.
    const double exact = analytic::cantileverEndDeflection(1e4, 2.0, 0.1, 210e9, 0.3);
    INFO("tip " << tip << " m, Timoshenko " << exact << " m");
    CHECK(std::abs(tip / exact - 1) < 0.01);
    CHECK(r.unconvergedSteps == 0);
    CHECK(!verdictOf(s, r).failed);
    const json sum = summaryOf(s, r);
    CHECK(sum["strategy"]["used"] == "coupled");
    CHECK(sum["strategy"]["requested"] == "auto");
}

TEST_CASE("the teacher's transient beam with defaults keeps its vibration: damping per period as the scheme's theory", "[defaults]") {
    // dt = 2.5e-4 s, 2000 steps (10 periods of the 20.6 Hz fundamental), 200x10 cells.
    const json base = teacherBeam(200, 10);
    // The level the step response oscillates about: the same mesh's static deflection.
    const double level = runScene(parseScene(base), false).probes[0].values.back().y();
    for (const char* scheme : {"euler", "bdf2"}) {
        json j = base;
        j["time"] = {{"scheme", scheme}, {"dt", 2.5e-4}, {"end", 0.5}};
        const Scene s = parseScene(j);
        const RunResult r = runScene(s, false);
        REQUIRE(r.divergence.empty());
        CHECK(r.unconvergedSteps == 0);
        std::vector<double> y;
        for (const auto& v : r.probes[0].values) y.push_back(v.y());
        const SignalStats st = analyseSignal(r.t, y);
        const Envelope e = envelope(r.t, y, level);
        REQUIRE(e.peak.size() >= 8);
        const double periods = std::round((e.t.back() - e.t.front()) * st.frequency);
        const double measured = 1 - std::pow((e.peak.back() - level) / (e.peak.front() - level), 1 / periods);
        const auto kind = std::string(scheme) == "euler" ? analytic::SchemeKind::displacementEuler : analytic::SchemeKind::displacementBDF2;
        const double omega = 2 * M_PI * st.frequency;
        const double theory = analytic::amplitudeLoss(kind, omega, 2.5e-4, 1 / st.frequency);
        INFO(scheme << ": f = " << st.frequency << " Hz, loss per period " << 100 * measured << "% against " << 100 * theory << "%");
        CHECK(std::abs(measured - theory) < 0.01);  // within 1 point
        CHECK(measured < (std::string(scheme) == "euler" ? 0.12 : 0.01));  // the vibration is kept
    }
}

TEST_CASE("an unconverged segregated solve fails loudly: stderr, exit status 1, the results kept", "[defaults][unconverged]") {
    // The teacher's beam on 40x2 cells with the loops capped at 200 iterations.
    json j = teacherBeam(40, 2);
    j["solver"] = {{"strategy", "segregated"}, {"max_outer", 200}};
    writeScene("unconverged.json", j);
    std::string err;
    CHECK(program("run unconverged.json --quiet --out unconverged-run", err) == 1);
    CHECK_THAT(err, Contains("the static solve did not converge"));
    CHECK_THAT(err, Contains("solver.allow_unconverged"));
    const json sum = json::parse(slurp("unconverged-run/summary.json"));
    CHECK(sum["verdict"] == "failed");
    CHECK(sum["outer_iterations"]["unconverged"] == 1);
    CHECK(sum["outer_iterations"]["first_unconverged_step"] == 0);
    CHECK(std::filesystem::exists("unconverged-run/probes.csv"));
    // Allowed: the same warning, exit status 0.
    CHECK(program("run unconverged.json --quiet --out unconverged-run --set solver.allow_unconverged=true", err) == 0);
    CHECK_THAT(err, Contains("warning: the static solve did not converge"));
    CHECK(json::parse(slurp("unconverged-run/summary.json"))["verdict"] == "ok");
}

TEST_CASE("one PISO outer loop with cell pressure and BDF2: the stability map's warning, none with two", "[defaults][stability]") {
    // Measured diverging at Courant numbers 0.1 and 1 (reports/stability/README.md).
    json j = json::parse(slurp("../studies/scenes/beam20x5_vp.json"));
    j["pressure_bc"] = "cell-pressure";
    j["piso"] = {{"correctors", 1}, {"outer", 1}};
    const Scene s = parseScene(j);
    REQUIRE(s.warnings.size() == 1);
    CHECK_THAT(s.warnings[0], Contains("one PISO outer loop a step (1x1) with cell pressure and BDF2"));
    j["piso"]["outer"] = 2;
    CHECK(parseScene(j).warnings.empty());  // two outer loops: no finding of the map
    j["piso"]["outer"] = 1;
    j["time"]["scheme"] = "euler";
    CHECK(parseScene(j).warnings.empty());  // Euler held at 1x1
}

TEST_CASE("the paper's 2x4 PISO at Courant number 11.6: unconverged steps and the stability map's warning", "[defaults][unconverged]") {
    // The 20x5 beam on 40x10 cells, normal momentum, dt = 3e-3 s (c dt / dx = 11.6), 5 steps.
    json j = json::parse(slurp("../studies/scenes/beam20x5.json"));
    j["formulation"] = "velocity-pressure";
    j["pressure_bc"] = "normal-momentum";
    j["piso"] = {{"correctors", 2}, {"outer", 4}};
    j["solver"] = {{"strategy", "segregated"}};
    j["time"] = {{"scheme", "euler"}, {"dt", 3e-3}, {"end", 0.015}};
    const Scene s = parseScene(j);
    REQUIRE(s.warnings.size() == 1);
    CHECK_THAT(s.warnings[0], Contains("every fixed PISO loop count"));
    writeScene("piso-courant.json", j);
    std::string err;
    CHECK(program("run piso-courant.json --quiet --out piso-courant", err) == 1);
    CHECK_THAT(err, Contains("warning: Courant number 12"));
    CHECK_THAT(err, Contains("piso.residual_limit 0.1"));
    const json sum = json::parse(slurp("piso-courant/summary.json"));
    CHECK(sum["outer_iterations"]["unconverged"].get<long>() >= 1);
    CHECK(sum["outer_iterations"]["worst_unconverged_residual"].get<double>() > 0.1);
    // The scene's warning, and the run's splitting check (splitting_check.hpp):
    // after 4 steps the loops are 112% of the velocity off the coupled solve.
    REQUIRE(sum["warnings"].size() == 2);
    CHECK_THAT(sum["warnings"][1].get<std::string>(), Contains("the loops' splitting error after the first 4 steps"));
    CHECK(sum["strategy"]["splitting_check"]["media"][0]["splitting"].get<double>() > 1.0);
    // The coupled solve of the same equations: no warning of the loops.
    j["solver"] = {{"strategy", "coupled"}};
    j.erase("piso");
    CHECK(parseScene(j).warnings.empty());
}

TEST_CASE("auto falls back to the segregated loops above solver.coupled_memory_mb, and says why", "[defaults]") {
    json j = json::parse(slurp("../studies/scenes/beam20x5.json"));
    j["solver"] = {{"coupled_memory_mb", 5}};
    const Scene s = parseScene(j);
    CHECK(s.solver.strategy == Strategy::segregated);
    CHECK_THAT(s.strategyReason, Contains("over 5.0 MB (solver.coupled_memory_mb)"));
    // --max-memory below the coupled run with a factor (about 12 MB here) but
    // above it with the Krylov solve (9.5 MB): the Krylov solve, said.
    j["solver"] = json::object();
    Limits small;
    small.maxMemoryBytes = 11.0 * 1048576;
    const Scene k = parseScene(j, small);
    CHECK(k.solver.strategy == Strategy::coupled);
    CHECK(k.solver.coupledSolve.how == Factorisation::krylov);
    CHECK_THAT(k.strategyReason, Contains("with the Krylov solve"));
    // Below that too, but above the segregated run: the loops (on 200x50,
    // where the Krylov solve's 3 kB a cell and the loops' 2 differ by 12 MB).
    j["mesh"]["nx"] = 200;
    j["mesh"]["ny"] = 50;
    const Scene big = parseScene(j);
    const double loops = estimateMemoryBytes(big, Strategy::segregated),
                 krylov = estimateMemoryBytes(big, Strategy::coupled, true, true);
    REQUIRE(krylov > loops + 4 * 1048576);
    small.maxMemoryBytes = 0.5 * (loops + krylov);
    const Scene m = parseScene(j, small);
    CHECK(m.solver.strategy == Strategy::segregated);
    CHECK_THAT(m.strategyReason, Contains("(--max-memory)") && Contains("over"));
    CHECK(m.memoryEstimateBytes <= small.maxMemoryBytes);
    j["mesh"]["nx"] = 40;
    j["mesh"]["ny"] = 10;
    // The estimate is above the measured peak of the same run (README, "Memory"):
    // 40x10 coupled Euler, displacement, measured 7.8 MB; segregated 5.8 MB.
    j["solver"] = json::object();
    const Scene c = parseScene(j);
    CHECK(c.solver.strategy == Strategy::coupled);
    CHECK(c.memoryEstimateBytes > 7.8 * 1048576);
    CHECK(c.memoryEstimateBytes < 4 * 7.8 * 1048576);
}

TEST_CASE("the same scene run twice gives byte-identical results (wall times and peak memory aside)", "[defaults][reproducible]") {
    json j = json::parse(slurp("../studies/scenes/beam20x5.json"));
    j["mesh"]["nx"] = 20;
    j["mesh"]["ny"] = 5;
    j["time"]["end"] = 0.05;
    for (const char* strategy : {"coupled", "segregated"}) {
        j["solver"] = {{"strategy", strategy}};
        writeScene("twice.json", j);
        std::string err;
        REQUIRE(program("run twice.json --quiet --out twice-a", err) == 0);
        REQUIRE(program("run twice.json --quiet --out twice-b", err) == 0);
        for (const char* f : {"probes.csv", "fields.csv"}) {
            INFO(strategy << " " << f);
            CHECK(slurp(std::string("twice-a/") + f) == slurp(std::string("twice-b/") + f));
        }
        json a = json::parse(slurp("twice-a/summary.json")), b = json::parse(slurp("twice-b/summary.json"));
        for (json* s : {&a, &b})
            for (const char* k : {"wall_time_s", "wall_time_per_step_us", "wall_time_first_two_steps_s", "wall_time_per_later_step_us",
                                  "peak_memory_mb", "checksum"})  // the summary's own checksum covers its wall times
                s->erase(k);
        CHECK(a == b);
    }
}
