// The sparse direct libraries (solver/linalg/sparse_direct.hpp) against a dense LU
// of the same matrix, and their failures: a singular matrix is an error that
// names the library, never a solution.
#include "linalg/sparse_direct.hpp"
#include "strategies/coupled_step.hpp"
#include "run/run.hpp"
#include "scene/scene.hpp"
#include <fstream>
#include <Eigen/Dense>
#include "catch.hpp"
#include <random>

using namespace unifsi;

namespace {

// A non-symmetric sparse matrix with the coupled step's kind of structure: a
// 2D nine-point stencil of two unknowns per cell on m x m cells, diagonally
// dominant except for a few rows (so that pivoting matters), plus a
// convection-like skew part.
Eigen::SparseMatrix<double> stencil(int m) {
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int n = 2 * m * m;
    std::vector<Eigen::Triplet<double>> t;
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i)
            for (int c = 0; c < 2; ++c) {
                const int row = 2 * (j * m + i) + c;
                for (int dj = -1; dj <= 1; ++dj)
                    for (int di = -1; di <= 1; ++di) {
                        if (i + di < 0 || i + di >= m || j + dj < 0 || j + dj >= m) continue;
                        for (int d = 0; d < 2; ++d) {
                            const int col = 2 * ((j + dj) * m + i + di) + d;
                            t.emplace_back(row, col, row == col ? (row % 17 == 0 ? 0.01 : 12.0) : u(gen));
                        }
                    }
            }
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    A.makeCompressed();
    return A;
}

}  // namespace

TEST_CASE("sparse direct: each library solves as a dense LU does", "[direct]") {
    const Eigen::SparseMatrix<double> A = stencil(12);
    const int n = static_cast<int>(A.rows());
    const Eigen::MatrixXd dense = Eigen::MatrixXd(A);
    Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
    const Eigen::VectorXd reference = dense.partialPivLu().solve(b);
    for (DirectLibrary lib : {DirectLibrary::umfpack, DirectLibrary::eigen, DirectLibrary::mumps}) {
        if (!directLibraryAvailable(lib)) continue;
        INFO(directLibraryName(lib));
        SparseDirect s(lib);
        s.analyse(A);
        s.factorise();
        Eigen::VectorXd x = b;
        s.solveInPlace(x);
        // Both solves are backward stable; the condition number is modest
        // (the 0.01 diagonals), so 1e-10 relative leaves a margin of 10^4.
        CHECK((x - reference).cwiseAbs().maxCoeff() < 1e-10 * reference.cwiseAbs().maxCoeff());
        CHECK(s.factorEntries() >= A.nonZeros() / 2);
        // Several right sides at once (the step map's use).
        Eigen::MatrixXd B(n, 2);
        B.col(0) = b;
        B.col(1) = 2 * b;
        s.solveInPlace(B);
        CHECK((B.col(1) - 2 * reference).cwiseAbs().maxCoeff() < 2e-10 * reference.cwiseAbs().maxCoeff());
    }
}

TEST_CASE("sparse direct: UMFPACK's analysed size predicts its factor", "[direct]") {
    const Eigen::SparseMatrix<double> A = stencil(40);
    SparseDirect s(DirectLibrary::umfpack);
    s.analyse(A);
    const double estimated = double(s.estimatedEntries());
    s.factorise();
    const double actual = double(s.factorEntries());
    INFO("estimated " << estimated << ", factorised " << actual);
    // The estimate is the Cholesky fill of A + A^T in UMFPACK's order: exact
    // when every pivot is on the diagonal, low by the entries off-diagonal
    // pivots add (the 0.01 diagonals); the memory check's margin is 1.25.
    CHECK(estimated > 0.8 * actual);
    CHECK(estimated < 1.25 * actual);
    CHECK(s.estimatedBytes() >= 8.0 * estimated);
}

TEST_CASE("sparse direct: a singular matrix is an error naming the library", "[direct]") {
    Eigen::SparseMatrix<double> A = stencil(6);
    // An unknown no equation depends on (a zero column: structurally singular,
    // so that every library sees it whatever its rounding).
    Eigen::MatrixXd D = Eigen::MatrixXd(A);
    D.col(5).setZero();
    A = D.sparseView();
    A.makeCompressed();
    for (DirectLibrary lib : {DirectLibrary::umfpack, DirectLibrary::eigen}) {
        INFO(directLibraryName(lib));
        SparseDirect s(lib);
        s.analyse(A);
        bool threw = false;
        try {
            s.factorise();
        } catch (const std::runtime_error& e) {
            threw = true;
            CHECK_THAT(std::string(e.what()), Contains("singular") || Contains("failed"));
        }
        CHECK(threw);
    }
}

// The run that broke make study-beam (issue 35): the slender 40x5 beam, static,
// on 640x80 cells (51 200), plane stress.  "auto" factorises it (the Krylov
// solve stalled at 1.45e-10 here) and the tip is within 0.1% of the Richardson
// value of study-beam's four meshes (2.585246 m, reports/beam/table2_extended:
// 640x80 is 0.05% above it at an observed order of 1.83).
TEST_CASE("coupled step: the 640x80 static slender beam is factorised and converged", "[direct][coupled]") {
    std::ifstream in("../studies/scenes/beam40x5.json");
    REQUIRE(in);
    json scene = json::parse(in);
    scene["mesh"]["nx"] = 640;
    scene["mesh"]["ny"] = 80;
    scene["plane"] = "stress";
    scene["time"] = {{"scheme", "static"}};
    scene["solver"] = {{"strategy", "coupled"}};
    Scene s = parseScene(scene);
    const Mesh mesh = buildMesh(s.mesh);
    auto form = makeFormulation(s, mesh);
    const StepInfo info = form->solveSteady();
    CHECK(info.converged);
    CHECK_THAT(form->coupledStep()->factorisation(), Contains("UMFPACK"));
    form->prepareOutput();
    const double tip = form->displacementAt(mesh.findCell(Vec2(40, 0)), Vec2(40, 0)).y();
    INFO("tip " << tip << " m");
    CHECK(std::abs(tip / 2.585246 - 1) < 1e-3);
}
