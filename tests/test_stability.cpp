// Stability of the discretisations as they are solved: the spectral radius of
// the coupled step's homogeneous map y' = S y (CoupledStep::stepMatrix).
// A radius above 1 is a growing mode, however slow; the tolerance 1e-8 is far
// above the probes' round-off (~1e-11) and far below the growth once measured
// with a linearly extrapolated wall pressure (5e-6 to 2e-4 per step).
#include "beam_scene.hpp"
#include "displacement_solver.hpp"
#include "run.hpp"
#include "velocity_pressure_solver.hpp"
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

using namespace unifsi;

namespace {
double spectralRadius(const json& j) {
    Scene s = parseScene(j);
    const Mesh mesh = buildMesh(s.mesh);
    auto form = makeFormulation(s, mesh);
    for (int i = 0; i < 3; ++i) form->advance();  // past BDF2's start
    const CoupledStep* c = nullptr;
    if (auto* d = dynamic_cast<DisplacementSolver*>(form.get())) c = d->coupledStep();
    if (auto* v = dynamic_cast<VelocityPressureSolver*>(form.get())) c = v->coupledStep();
    REQUIRE(c);
    Eigen::EigenSolver<Eigen::MatrixXd> es(c->stepMatrix(), false);
    return es.eigenvalues().cwiseAbs().maxCoeff();
}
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
