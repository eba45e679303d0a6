// The Lame cylinder on a coarse quarter annulus (h = r_i = 1 m, nr x 2nr
// cells, orthogonal): u_r and s_tt against Eq. 17, and the observed order of
// u_r between two refinements.  Tolerances: 1.5 times the errors measured on
// these meshes (study_cylinder; 8x16: L2 of u_r 2.8e-3, of s_tt 5.0e-3 for the
// displacement formulation and 2.8e-3, 4.7e-3 for velocity-pressure with
// traction balance), so that a regression of half the error fails.
#include "lame.hpp"
#include "run/run.hpp"
#include "catch.hpp"
#include <cmath>
#include <algorithm>
#include <fstream>
#include <map>
#include "observed_order.hpp"

using namespace unifsi;
using unifsi::analytic::observedOrder;

namespace {
struct Errors { double ur, stt; };

Errors solve(const std::string& formulation, int nr, double grading = 1.0) {
    std::ifstream in("../studies/scenes/cylinder.json");
    REQUIRE(in.good());
    json j = json::parse(in);
    j["formulation"] = formulation;
    if (formulation == "velocity-pressure") j["pressure_bc"] = "traction-balance";
    j["mesh"]["nx"] = nr;
    j["mesh"]["ny"] = 2 * nr;
    j["mesh"]["grading"] = grading;
    Scene s = parseScene(j);
    const Mesh mesh = buildMesh(s.mesh);
    auto form = makeFormulation(s, mesh);
    REQUIRE(form->solveSteady().converged);
    form->prepareOutput();
    const analytic::LameCylinder lame(1.0, 1.0, 1e6, s.material.E, s.material.nu);
    const std::vector<Tensor2> sig = form->stress();
    double eu = 0, et = 0, V = 0, mu = lame.radialDisplacement(1.0), mt = lame.sigmaTT(1.0);
    for (int i = 0; i < mesh.nCells(); ++i) {
        const Vec2 x = mesh.C[i];
        const double r = x.norm();
        const Vec2 er = x / r, et_(-er.y(), er.x());
        const double ur = form->displacement().cells[i].dot(er), stt = et_.dot(sig[i] * et_);
        eu += mesh.V[i] * std::pow((ur - lame.radialDisplacement(r)) / mu, 2);
        et += mesh.V[i] * std::pow((stt - lame.sigmaTT(r)) / mt, 2);
        V += mesh.V[i];
    }
    return {std::sqrt(eu / V), std::sqrt(et / V)};
}
}  // namespace

TEST_CASE("Lame cylinder on a quarter annulus: u_r, s_tt and second order", "[cylinder]") {
    for (const char* f : {"displacement", "velocity-pressure"}) {
        const Errors a = solve(f, 8), b = solve(f, 16);
        const double order = observedOrder(a.ur, b.ur);
        INFO(f << ": L2 u_r " << a.ur << " -> " << b.ur << " (order " << order << "), L2 s_tt " << a.stt << " -> " << b.stt);
        CHECK(a.ur < 1.5 * 2.8e-3);
        CHECK(a.stt < 1.5 * 5.0e-3);
        CHECK(order >= 1.8);
    }
}

TEST_CASE("Lame cylinder on a radially graded annulus", "[cylinder][grading]") {
    // Cells growing outward (ratio 3 outermost/innermost) put resolution where
    // the stresses vary most (1/r^2): on 8x16 the L2 error of s_tt must not
    // exceed the uniform mesh's, and u_r must stay within the uniform bound.
    const Errors uniform = solve("displacement", 8), graded = solve("displacement", 8, 3.0);
    INFO("uniform: u_r " << uniform.ur << " s_tt " << uniform.stt << "; graded: u_r " << graded.ur << " s_tt " << graded.stt);
    CHECK(graded.stt < uniform.stt);
    CHECK(graded.ur < 1.5 * 2.8e-3);
    // The generator itself: the first radial cell a third of the last.
    const Mesh m = annulusMesh(1.0, 1.0, 8, 4, 1.0, 3.0);
    const double first = (m.node(1, 0) - m.node(0, 0)).norm(), last = (m.node(8, 0) - m.node(7, 0)).norm();
    CHECK(last / first == Approx(3.0).epsilon(1e-12));
    CHECK(m.node(8, 0).x() == Approx(2.0));
}

// Probe stresses on the loaded bore and the free outer side: sigma n is the
// traction there (exact), the hoop stress comes from the side's own
// displacements (interpolation.hpp), so both converge at second order.  The
// cells' stresses extrapolated to the bore (before) converged at first order
// (srr at 45 degrees: errors 9.9e4, 4.8e4, 2.4e4 Pa on 8x16, 16x32, 32x64;
// this test failed).  Probes at nodes of every mesh (22.5 and 45 degrees),
// so that the error's sequence is that of one point (between nodes the
// interpolation's share of the error depends on where the point falls).
TEST_CASE("Lame cylinder: probe stresses on the bore and the outer side converge at second order", "[cylinder][probes]") {
    const analytic::LameCylinder lame(1.0, 1.0, 1e6, 4e9, 0.3);
    struct Probe { const char* name; double r, theta; };
    const Probe probes[] = {{"bore45", 1.0, M_PI / 4}, {"bore22", 1.0, M_PI / 8}, {"outer45", 2.0, M_PI / 4}};
    for (const char* f : {"displacement", "velocity-pressure"}) {
        std::map<std::string, std::vector<double>> err;  // per probe and component, per mesh
        for (int nr : {8, 16, 32}) {
            std::ifstream in("../studies/scenes/cylinder.json");
            REQUIRE(in.good());
            json j = json::parse(in);
            j["formulation"] = f;
            if (std::string(f) == "velocity-pressure") j["pressure_bc"] = "traction-balance";
            j["mesh"]["nx"] = nr;
            j["mesh"]["ny"] = 2 * nr;
            j["probes"] = json::array();
            for (const Probe& p : probes)
                j["probes"].push_back({{"name", p.name}, {"point", {p.r * std::cos(p.theta), p.r * std::sin(p.theta)}}, {"quantity", {"sigma"}}});
            const Scene s = parseScene(j);
            const RunResult r = runScene(s, false);
            REQUIRE(r.probes.size() == 3);
            for (size_t k = 0; k < 3; ++k) {
                const ProbeSeries& ps = r.probes[k];
                for (const char* c : {"srr", "stt"}) {
                    const size_t i = std::find(ps.columns.begin(), ps.columns.end(), c) - ps.columns.begin();
                    REQUIRE(i < ps.columns.size());
                    const double exact = std::string(c) == "srr" ? lame.sigmaRR(probes[k].r) : lame.sigmaTT(probes[k].r);
                    err[std::string(ps.name) + " " + c].push_back(std::abs(ps.series[i].back() - exact));
                }
            }
        }
        for (const auto& [what, e] : err) {
            const double o1 = observedOrder(e[0], e[1]), o2 = observedOrder(e[1], e[2]);
            INFO(f << " " << what << ": errors " << e[0] << ", " << e[1] << ", " << e[2] << " Pa (orders " << o1 << ", " << o2 << ")");
            CHECK(o1 >= 1.8);
            CHECK(o2 >= 1.8);
            CHECK(e[2] < 2e-3 * 1e6);  // and small: 0.2 % of the pressure on 32x64
        }
    }
}
