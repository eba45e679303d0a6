// The velocity-pressure formulation in time: the 20x5 beam at the paper's
// settings (40x10, Euler, dt = 1e-4 s, 2 PISO correctors, 4 outer loops)
// against the displacement formulation on the same mesh.
#include "beam_scene.hpp"
#include "run/run.hpp"
#include "catch.hpp"
#include <cmath>

using namespace unifsi;

namespace {
json beam(const std::string& formulation, const std::string& pressureBC, int nx = 40, int ny = 10, double end = 0.7) {
    json j = test::beamScene(nx, ny, "strain", end);
    j["formulation"] = formulation;
    if (formulation == "velocity-pressure") j["pressure_bc"] = pressureBC;
    j["solver"] = {{"strategy", "segregated"}};  // the paper's loops (2x4 PISO; displacement to 1e-6)
    return j;
}
double frequency(const json& scene) {
    RunResult r = runScene(parseScene(scene), false);
    return summaryOf(parseScene(scene), r)["probes"]["tip"]["y"]["frequency_hz"].get<double>();
}
}  // namespace

TEST_CASE("20x5 beam, 80x20, the paper's settings: the velocity-pressure frequency is the displacement one within 1%",
          "[vp][transient][beam]") {
    // With the paper's pressure condition (normal momentum) and its 4 outer
    // loops.  Measured over 1.5 s: 3.367 Hz against 3.348 Hz (+0.56%).
    double fDisp = frequency(beam("displacement", "", 80, 20, 0.5));
    double fVP = frequency(beam("velocity-pressure", "normal-momentum", 80, 20, 0.5));
    INFO("velocity-pressure " << fVP << " Hz, displacement " << fDisp << " Hz");
    CHECK(std::abs(fVP / fDisp - 1) < 0.01);
}

TEST_CASE("20x5 beam, 40x10: the velocity-pressure frequency is the displacement one within 2%", "[vp][transient][beam]") {
    // Measured: displacement 3.319 Hz; velocity-pressure 3.285 Hz (traction
    // balance, -1.0%) and 3.381 Hz (normal momentum, +1.9%).  The gap is the
    // spatial discretisation -- the static deflections differ by 2.0% (traction
    // balance) and 4.2% (normal momentum) on 40x10, 0.6% and 1.3% on 80x20, 0.2%
    // and 0.35% on 160x40 -- and, for traction balance, the splitting error of 4
    // outer loops; so 2%, not the 1% the issue hoped for.
    double fDisp = frequency(beam("displacement", ""));
    CHECK(fDisp == Approx(3.319).epsilon(0.002));  // a regression guard on the reference itself
    for (const char* pbc : {"traction-balance", "normal-momentum"}) {
        double fVP = frequency(beam("velocity-pressure", pbc));
        INFO(pbc << ": velocity-pressure " << fVP << " Hz, displacement " << fDisp << " Hz");
        CHECK(std::abs(fVP / fDisp - 1) < 0.02);
    }
}
