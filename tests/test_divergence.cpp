// A run that diverges stops with a clear message, keeps what it recorded up to
// there, and the program exits with status 1.  The case: the paper's
// normal-momentum velocity-pressure beam with a single PISO loop of a single
// correction, whose splitting error grows (measured: past 1000 domain sizes at
// t = 0.28 s on 20x5 cells, dt = 1e-4 s).
#include "beam_scene.hpp"
#include "run/run.hpp"
#include "../studies/study.hpp"
#include "catch.hpp"
#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace unifsi;

TEST_CASE("a diverging run stops with the reason and keeps its records", "[divergence]") {
    json j = unifsi::test::beamScene(20, 5, "strain", 1.0);
    j["formulation"] = "velocity-pressure";
    j["pressure_bc"] = "normal-momentum";
    j["piso"] = {{"outer", 1}, {"correctors", 1}};
    j["solver"] = {{"strategy", "segregated"}, {"allow_unconverged", true}};
    Scene s = parseScene(j);
    RunResult r = runScene(s, false);
    INFO(r.divergence);
    CHECK_THAT(r.divergence, Contains("diverged"));
    CHECK(r.steps < s.time.steps);
    CHECK(r.steps > 100);
    CHECK(r.t.size() == r.probes[0].values.size());
    CHECK(r.t.size() > 100);
    CHECK(summaryOf(s, r).contains("diverged"));
    // The program: exit status 1, and the partial results written.
    const int rc = std::system("./unifsi run ../studies/scenes/beam20x5.json --quiet --set formulation=velocity-pressure "
                               "--set pressure_bc=normal-momentum --set piso.outer=1 --set piso.correctors=1 "
                               "--set solver.strategy=segregated --set solver.allow_unconverged=true "
                               "--set mesh.nx=20 --set mesh.ny=5 --set time.end=1 --out test-diverged 2>/dev/null");
    CHECK(WEXITSTATUS(rc) == 1);
    std::ifstream sum("test-diverged/summary.json");
    REQUIRE(sum.good());
    CHECK(json::parse(sum).contains("diverged"));
}

namespace {
// `unifsi run` of the 20x5 beam with extra --set options; its exit status, and
// the summary.json it left (null if none).
json runWith(const std::string& sets, const std::string& out, int& status) {
    const int rc = std::system(("./unifsi run ../studies/scenes/beam20x5.json --quiet --set solver.strategy=coupled " + sets +
                                " --out " + out + " 2>" + out + ".err").c_str());
    status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    std::ifstream sum(out + "/summary.json");
    return sum.good() ? json::parse(sum) : json();
}
}  // namespace

// Issue 35: any solver failure -- here a Krylov solve forced to stop after one
// iteration (80x20: the multigrid has a coarse level, so one iteration does not
// solve it), static and transient -- writes summary.json with "verdict":
// "failed", the reason naming the key to change, probes.csv up to the last
// good step, and exits 1.
TEST_CASE("a failed solve keeps its records and names the key", "[divergence][direct]") {
    int status = 0;
    const std::string krylov = "--set solver.factorisation=krylov --set solver.krylov_max_iterations=1 --set mesh.nx=80 --set mesh.ny=20 ";
    json s = runWith(krylov + "--set 'time={\"scheme\":\"static\"}'", "test-failed-static", status);
    CHECK(status == 1);
    REQUIRE(s.is_object());
    CHECK(s["verdict"] == "failed");
    CHECK_THAT(s["diverged"].get<std::string>(), Contains("static solve failed") &&
                                                     Contains("solver.krylov_max_iterations"));
    CHECK(std::ifstream("test-failed-static/probes.csv").good());
    s = runWith(krylov + "--set time.end=0.01", "test-failed-transient", status);
    CHECK(status == 1);
    REQUIRE(s.is_object());
    CHECK(s["verdict"] == "failed");
    CHECK_THAT(s["diverged"].get<std::string>(), Contains("failed at step 1"));
    // probes.csv: its header and t = 0, the last good state.
    std::ifstream p("test-failed-transient/probes.csv");
    std::string header, row, extra;
    std::getline(p, header);
    std::getline(p, row);
    CHECK(row.rfind("0,", 0) == 0);
    CHECK_FALSE(std::getline(p, extra));
    // (A factor refused by the memory limit: tests/test_krylov.cpp, in-process.)
}

// A study that meets a failed run goes on with the others, keeps the failed
// one's records, and fails at the end naming it (issue 35).
TEST_CASE("a study's runner goes on past a failed run and names it", "[divergence][study]") {
    json good = unifsi::test::beamScene(8, 2, "stress", 0.001);
    good["time"] = {{"scheme", "static"}};
    json bad = unifsi::test::beamScene(80, 20, "stress", 0.001);
    bad["time"] = {{"scheme", "static"}};
    bad["solver"] = {{"strategy", "coupled"}, {"factorisation", "krylov"}, {"krylov_max_iterations", 1}};
    std::filesystem::remove_all("test-runner");
    study::Runner runner("test-runner");
    std::string message;
    try {
        runner.runAll({{"first-fails", bad}, {"second-runs", good}});
    } catch (const std::exception& e) {
        message = e.what();
    }
    CHECK_THAT(message, Contains("1 of 2 runs failed: first-fails"));
    CHECK(runner.summary("second-runs")["verdict"] == "ok");
    CHECK(runner.summary("first-fails")["verdict"] == "failed");
}

// One reader of probes.csv (solver/plot/plot.hpp), strict for the studies as for
// `unifsi plot` (issue 39): a torn last row or a cell that is not a number is
// refused with the file's line, not read as a shorter or a zero series.
TEST_CASE("the studies read probes.csv with the program's strict reader", "[study][hostile]") {
    std::filesystem::create_directories("probes-read");
    auto write = [](const std::string& text) {
        std::ofstream("probes-read/probes.csv") << text;
        return std::string("probes-read/probes.csv");
    };
    using study::readProbes;
    const study::Series s = readProbes(write("t,a_x,a_y\n0,1,2\n0.5,3,4\n"));
    REQUIRE(s.t.size() == 2);
    CHECK(s.column("a_y")[1] == 4);
    CHECK_THROWS_WITH(readProbes(write("t,a_x,a_y\n0,1,2\n0.5,3\n")), Contains("line 3") && Contains("2 values for 3 columns"));
    CHECK_THROWS_WITH(readProbes(write("t,a_x,a_y\nabc,1,2\n")), Contains("line 2") && Contains("\"abc\" is not a number"));
    CHECK_THROWS_WITH(readProbes(write("t,a_x,a_y\n1,1,2\n0.5,3,4\n")), Contains("runs back in time"));
}
