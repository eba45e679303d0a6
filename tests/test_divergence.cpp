// A run that diverges stops with a clear message, keeps what it recorded up to
// there, and the program exits with status 1.  The case: the paper's
// normal-momentum velocity-pressure beam with a single PISO loop of a single
// correction, whose splitting error grows (measured: past 1000 domain sizes at
// t = 0.28 s on 20x5 cells, dt = 1e-4 s).
#include "beam_scene.hpp"
#include "run.hpp"
#include <catch2/catch.hpp>
#include <cstdlib>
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
    CHECK_THAT(r.divergence, Catch::Matchers::Contains("diverged"));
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
