// The coupled strategy's iterative solve (solver/linalg/multigrid.hpp): BiCGSTAB with
// an aggregation multigrid, the fallback of "auto" when no factor fits; and the
// choice between the factors and it.
//
// References: the direct solves of the same systems (a sparse LU), and for the
// multigrid itself the five-point Poisson problem, whose exact discrete
// solution is known for a manufactured right-hand side and whose Jacobi
// iteration count grows like the mesh's side (a condition number ~ h^-2).
#include "beam_scene.hpp"
#include "strategies/coupled_step.hpp"
#include "linalg/multigrid.hpp"
#include "core/memory.hpp"
#include "run/run.hpp"
#include "scene/scene.hpp"
#include "catch.hpp"
#include <cmath>

using namespace unifsi;

namespace {

// -laplace(u) = f on the unit square, u = 0 outside, m x m cells, the
// unknowns in row-major cell order.
Multigrid::RowMatrix poisson(int m) {
    std::vector<Eigen::Triplet<double>> t;
    auto id = [m](int i, int j) { return j * m + i; };
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i) {
            t.emplace_back(id(i, j), id(i, j), 4.0);
            if (i > 0) t.emplace_back(id(i, j), id(i - 1, j), -1.0);
            if (i + 1 < m) t.emplace_back(id(i, j), id(i + 1, j), -1.0);
            if (j > 0) t.emplace_back(id(i, j), id(i, j - 1), -1.0);
            if (j + 1 < m) t.emplace_back(id(i, j), id(i, j + 1), -1.0);
        }
    Multigrid::RowMatrix A(m * m, m * m);
    A.setFromTriplets(t.begin(), t.end());
    return A;
}

// Iterations to 1e-10 for the discrete solution u = sin(pi x) sin(2 pi y) (b = A u).
int poissonIterations(int m, bool multigrid, double& error) {
    const Multigrid::RowMatrix A = poisson(m);
    std::vector<int> ci(m * m), cj(m * m), field;
    for (int u = 0; u < m * m; ++u) {
        ci[u] = u % m;
        cj[u] = u / m;
    }
    if (multigrid) field.assign(m * m, 0);
    Eigen::VectorXd exact(m * m);
    for (int u = 0; u < m * m; ++u) exact[u] = std::sin(M_PI * (ci[u] + 0.5) / m) * std::sin(2 * M_PI * (cj[u] + 0.5) / m);
    const Eigen::VectorXd b = A * exact;
    Bicgstab solver(Multigrid::RowMatrix(A), ci, cj, field, 1e-10, 100000);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(m * m);
    const int it = solver.solve(b, x);
    error = (x - exact).cwiseAbs().maxCoeff();
    return it;
}

double relativeDifference(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
    double diff = 0, scale = 0;
    for (size_t k = 0; k < a.size(); ++k) {
        diff = std::max(diff, (a[k] - b[k]).norm());
        scale = std::max(scale, b[k].norm());
    }
    REQUIRE(scale > 0);
    return diff / scale;
}

}  // namespace

// Scalability: Jacobi's BiCGSTAB iterations double with the side (sqrt of
// the condition number ~ 1/h); the multigrid's must not.  Measured (32, 64,
// 128 cells a side): see the INFO lines.
TEST_CASE("multigrid: Poisson iterations grow far slower than Jacobi's", "[krylov]") {
    double e64, e256, j64e, j256e;
    const int mg64 = poissonIterations(64, true, e64), mg256 = poissonIterations(256, true, e256);
    const int j64 = poissonIterations(64, false, j64e), j256 = poissonIterations(256, false, j256e);
    INFO("multigrid " << mg64 << " -> " << mg256 << ", Jacobi " << j64 << " -> " << j256);
    CHECK(j256 > 3.5 * j64);      // the reference's growth: ~4x for 4x the side (measured 93 -> 422)
    // Plain (unsmoothed) aggregation is not mesh-independent: its V-cycle
    // weakens with the levels (measured 8 -> 18, about side^0.6); the claim
    // is that it grows well below Jacobi's.
    CHECK(mg256 < 2.5 * mg64);
    CHECK(mg256 * 10 < j256);
    // The solution is the discrete one (b = A u exactly): error ~ the tolerance times the condition.
    CHECK(std::max({e64, e256, j64e, j256e}) < 1e-6);
}

TEST_CASE("multigrid: a solve that does not converge says so", "[krylov]") {
    const Multigrid::RowMatrix A = poisson(32);
    std::vector<int> ci(1024), cj(1024), field;
    Bicgstab solver(Multigrid::RowMatrix(A), ci, cj, field, 1e-12, 3);
    Eigen::VectorXd b = Eigen::VectorXd::Ones(1024), x = Eigen::VectorXd::Zero(1024);
    CHECK_THROWS_WITH(solver.solve(b, x), Contains("did not converge") && Contains("after 3 iterations") &&
                                              Contains("solver.krylov_tolerance"));
}

// The iterative solve gives the direct solve's run: the tip history of the
// 80x20 beam (20 Euler steps, and the static deflection) within 1e-8 of the
// sparse LU's (the tolerance 1e-10 on the equilibrated residual; measured
// differences in the INFO lines).
TEST_CASE("coupled step: the Krylov solve gives the sparse LU's run", "[krylov][coupled]") {
    for (const char* form : {"displacement", "velocity-pressure"})
        for (bool steady : {false, true}) {
            if (steady && std::string(form) == "velocity-pressure") continue;  // its static solve is the displacement one's (below)
            json scene = unifsi::test::beamScene(80, 20, "strain", 0.002);
            scene["formulation"] = form;
            if (std::string(form) == "velocity-pressure") scene["pressure_bc"] = "normal-momentum";
            if (steady) scene["time"] = {{"scheme", "static"}};
            const auto kr = unifsi::test::coupledTipHistory(scene, "krylov"), sp = unifsi::test::coupledTipHistory(scene, "sparse");
            const auto &k = kr.tip, &s = sp.tip;
            const std::string& usedK = kr.used;
            const double itK = kr.iterations, itS = sp.iterations;
            INFO(form << (steady ? " static" : " Euler") << ": " << usedK << ", " << itK << " iterations per solve; relative difference "
                      << relativeDifference(k, s));
            CHECK(usedK.rfind("BiCGSTAB + aggregation multigrid", 0) == 0);
            CHECK(itK >= 1);
            CHECK(itS == 0);
            CHECK(relativeDifference(k, s) < 1e-8);
        }
}

// solver.factorisation "auto": the band LU on small meshes, the sparse direct
// factor above; the Krylov solve only when the factor's analysed size does
// not fit the memory limit; an explicit library refused there, naming the key.
TEST_CASE("coupled step: auto factorises, and falls back to the Krylov solve only when the factor does not fit",
          "[krylov][coupled][direct]") {
    json scene = unifsi::test::beamScene(160, 40, "strain", 0.0002);
    scene["solver"] = {{"strategy", "coupled"}};
    auto stepOf = [&](const std::string& how, double limitBytes, std::string& error) -> std::string {
        json j = scene;
        j["solver"]["factorisation"] = how;
        Scene s = parseScene(j);
        s.maxMemoryBytes = limitBytes;
        const Mesh mesh = buildMesh(s.mesh);
        auto form = makeFormulation(s, mesh);
        try {
            form->advance();
        } catch (const std::runtime_error& e) {
            error = e.what();
            return "";
        }
        return form->coupledStep()->factorisation();
    };
    std::string error;
    // 6400 cells: the band's envelope is above its small limit and more than
    // 1.5 times the sparse factor's entries.
    CHECK_THAT(stepOf("auto", 0, error), Contains("UMFPACK"));
    CHECK(error.empty());
#ifdef __SANITIZE_ADDRESS__
    // Under AddressSanitizer the resident size holds its shadow memory and
    // quarantine, which come and go between the measurement and the solve: the
    // limits below do not mean what they say (make asan; the normal build checks them).
    return;
#endif
    // A limit just above what the run holds: the factor (about 20 MB) cannot fit.
    const double held = residentBytes();
    const std::string fallback = stepOf("auto", held + 4 * 1048576.0, error);
    CHECK_THAT(fallback, Contains("BiCGSTAB") && Contains("--max-memory") && Contains("UMFPACK"));
    CHECK(error.empty());
    CHECK(stepOf("umfpack", held + 4 * 1048576.0, error).empty());
    CHECK_THAT(error, Contains("solver.factorisation = \"umfpack\"") && Contains("--max-memory"));
}

TEST_CASE("scene: the Krylov keys are checked", "[krylov][scene]") {
    auto errorOf = [](std::vector<std::string> sets) {
        try {
            loadScene("../studies/scenes/beam20x5.json", sets);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    CHECK_THAT(errorOf({"solver.strategy=\"coupled\"", "solver.krylov_tolerance=0"}), Contains("solver.krylov_tolerance: must be in"));
    CHECK_THAT(errorOf({"solver.strategy=\"coupled\"", "solver.krylov_max_iterations=0"}), Contains("solver.krylov_max_iterations"));
    CHECK_THAT(errorOf({"solver.strategy=\"segregated\"", "solver.krylov_tolerance=1e-8"}),
               Contains("solver.krylov_tolerance: needs solver.strategy"));
    CHECK(errorOf({"solver.strategy=\"coupled\"", "solver.factorisation=\"krylov\"", "solver.krylov_tolerance=1e-8"}).empty());
    // The Krylov solve keeps no history matrices: no steps at once.
    CHECK_THAT(errorOf({"solver.strategy=\"coupled\"", "solver.factorisation=\"krylov\"", "solver.propagate=true",
                        "output.probe_every=10"}),
               Contains("solver.propagate: takes steps at once") && Contains("Krylov"));
}
