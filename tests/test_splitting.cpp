// The segregated loops' splitting check (solver/run/splitting_check.hpp, issue 40):
//  - its splitting error is the difference between the segregated run and a
//    separate coupled run of the same scene, at the step it names;
//  - on the viscous shear layer where the loops' error dominates (eta 4 Pa s,
//    the gel at 31% of the wall speed) it warns on the mesh where the final
//    periodic answer shows the loops' error above the coupled solve's (against
//    the exact solution), and not on the coarser mesh where it does not;
//  - the shipped velocity-pressure beam is checked and not warned.
#include "oscillating_shear.hpp"
#include "run/run.hpp"
#include "scene/scene.hpp"
#include "catch.hpp"
#include <cmath>
#include <fstream>

using namespace unifsi;
namespace an = unifsi::analytic;

namespace {

json shearLayer(int ny, double eta, const std::string& strategy, long steps = 0) {
    std::ifstream in("../studies/scenes/fsi_shear.json");
    REQUIRE(in);
    json j = json::parse(in);
    const double T = 0.1, H = 0.03, dt = T / (200.0 * ny / 30);
    j["mesh"]["ny"] = ny;
    j["time"]["dt"] = dt;
    if (steps > 0) j["time"]["end"] = steps * dt;
    j["regions"][0]["fluid"]["viscosity"] = eta;
    j["solver"]["strategy"] = strategy;
    j["pressure_bc"] = "cell-pressure";
    json probes = json::array();
    for (int i = 0; i < ny; ++i)
        probes.push_back({{"name", "c" + std::to_string(i)}, {"point", {0.0005, (i + 0.5) * H / ny}}, {"quantity", {"U"}}});
    j["probes"] = probes;
    j["output"] = {{"probe_every", steps > 0 ? 1 : 50 * ny / 30}};
    return j;
}

// The probes' Ux at recorded time index k, per cell.
std::vector<double> ux(const RunResult& r, size_t k) {
    std::vector<double> u;
    for (const auto& p : r.probes) u.push_back(p.series[0][k]);  // columns Ux, Uy
    return u;
}

bool warnsOfSplitting(const RunResult& r) {
    for (const auto& w : r.warnings)
        if (w.find("splitting error") != std::string::npos) return true;
    return false;
}

}  // namespace

TEST_CASE("splitting check: its splitting error is the difference from a separate coupled run", "[splitting]") {
    const int ny = 60;
    const long K = 100;  // a run of 100 steps is checked at its last
    const Scene seg = parseScene(shearLayer(ny, 4, "segregated", K)), cpl = parseScene(shearLayer(ny, 4, "coupled", K));
    const RunResult rs = runScene(seg, false), rc = runScene(cpl, false);
    REQUIRE(rs.splitting.compared);
    REQUIRE(rs.splitting.steps == K);
    REQUIRE(rs.splitting.media.size() == 2);  // the gel ("material") and the fluid region
    const double Hs = 0.01;
    for (int m = 0; m < 2; ++m) {
        CAPTURE(m);
        double amp = 0, diff = 0;
        for (size_t k = 0; k < rc.t.size(); ++k)
            for (int i = 0; i < ny; ++i)
                if (((i + 0.5) * 0.03 / ny < Hs) == (m == 0)) amp = std::max(amp, std::abs(ux(rc, k)[i]));
        const std::vector<double> us = ux(rs, rs.t.size() - 1), uc = ux(rc, rc.t.size() - 1);
        for (int i = 0; i < ny; ++i)
            if (((i + 0.5) * 0.03 / ny < Hs) == (m == 0)) diff = std::max(diff, std::abs(us[i] - uc[i]));
        // The run compares cell values; the probes sit on the cell centres
        // (their interpolation is the cell value there): equal to round-off.
        CHECK(rs.splitting.media[m].amplitude == Approx(amp).epsilon(1e-6));
        CHECK(rs.splitting.media[m].splitting == Approx(diff / amp).epsilon(1e-6));
        CHECK(rs.splitting.media[m].discretisation > 0);
    }
}

TEST_CASE("splitting check: warned where the loops' error dominates the answer, not where the mesh's does", "[splitting][fsi]") {
    const double eta = 4, T = 0.1, H = 0.03;
    const an::OscillatingShear ex{1000, eta, 0.02, 1000, 290 / (2 * 1.45), 0.01, 0.1, 2 * M_PI / T};
    double gelAmp = 0;
    for (int i = 0; i <= 1000; ++i) gelAmp = std::max(gelAmp, std::abs(ex.amplitude(ex.Hs * i / 1000)));
    // The gel's error over its own amplitude: the largest of the last period's four phases.
    auto gelError = [&](const RunResult& r, int ny) {
        double worst = 0;
        for (size_t k = r.t.size() - 4; k < r.t.size(); ++k) {
            const std::vector<double> u = ux(r, k);
            double e2 = 0;
            int n = 0;
            for (int i = 0; i < ny; ++i) {
                const double y = (i + 0.5) * H / ny;
                if (y < ex.Hs) e2 += std::pow(u[i] - ex.velocity(y, r.t[k]), 2), ++n;
            }
            worst = std::max(worst, std::sqrt(e2 / n) / gelAmp);
        }
        return worst;
    };
    for (int ny : {60, 120}) {
        CAPTURE(ny);
        const RunResult seg = runScene(parseScene(shearLayer(ny, eta, "segregated")), false);
        const RunResult cpl = runScene(parseScene(shearLayer(ny, eta, "coupled")), false);
        const double eSeg = gelError(seg, ny), eCpl = gelError(cpl, ny);
        CAPTURE(eSeg, eCpl);
        // The exact answer's verdict (reports/fsi/shear_gels.md): 60 cells, the
        // loops' answer no worse than the coupled one (0.037% against 0.060%);
        // 120 cells, 5.5 times worse (0.082% against 0.015%).
        const bool loopsDominate = eSeg > 2 * eCpl;
        CHECK(loopsDominate == (ny == 120));
        CHECK(warnsOfSplitting(seg) == loopsDominate);
        CHECK_FALSE(warnsOfSplitting(cpl));
        CHECK_FALSE(cpl.splitting.applies);
    }
}

TEST_CASE("splitting check: the shipped velocity-pressure beam is checked and not warned", "[splitting][shipped]") {
    std::ifstream in("../studies/scenes/beam10x5_vp.json");
    REQUIRE(in);
    json j = json::parse(in);
    j["time"]["end"] = 0.1;  // 1000 steps: K = 100
    const RunResult r = runScene(parseScene(j), false);
    REQUIRE(r.splitting.compared);
    CHECK(r.splitting.steps == 100);
    CHECK(r.splitting.coarser == "the cells halved in x and y and the step doubled");
    REQUIRE(r.splitting.media.size() == 1);
    // The paper's 4 x 2 loops leave 0.3% of the beam's velocity there, under
    // the mesh's error (2%): not warned.
    CHECK(r.splitting.media[0].splitting < r.splitting.media[0].discretisation);
    CHECK_FALSE(warnsOfSplitting(r));
}

TEST_CASE("splitting check: off with solver.splitting_check false, said in summary.json", "[splitting][input]") {
    json j = shearLayer(60, 4, "segregated", 100);
    j["solver"]["splitting_check"] = false;
    const Scene s = parseScene(j);
    const RunResult r = runScene(s, false);
    CHECK(r.splitting.applies);
    CHECK_FALSE(r.splitting.compared);
    const json sum = summaryOf(s, r);
    CHECK(sum["strategy"]["splitting_check"]["skipped"] == "solver.splitting_check is false");
}
