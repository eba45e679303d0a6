// The band (envelope) LU of the coupled strategy (solver/band_lu.hpp): its
// solution against a dense pivoted LU of the same matrix, its refusal of a
// matrix that needs pivoting, and the coupled step it serves against the
// sparse LU on the same beam.  Tolerances: round-off of a well-conditioned
// system (the test matrix is diagonally dominant, cond ~ 10) for the solve;
// for the beam, the difference measured between the two factorisations over
// a run (4e-11 relative, displacement; 1e-12 velocity-pressure) with a margin.
#include "band_lu.hpp"
#include "beam_scene.hpp"
#include "displacement_solver.hpp"
#include "run.hpp"
#include "velocity_pressure_solver.hpp"
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <random>

using namespace unifsi;

TEST_CASE("band LU: the solution of a banded system equals a dense pivoted LU's", "[band]") {
    // An irregular envelope: row i reaches back w(i) columns and forward w'(i).
    const int n = 300;
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_int_distribution<int> width(0, 12);
    std::vector<Eigen::Triplet<double>> t;
    Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) {
        const int lo = std::max(0, i - width(gen)), hi = std::min(n - 1, i + width(gen));
        double off = 0.0;
        for (int j = lo; j <= hi; ++j)
            if (j != i) {
                const double v = u(gen);
                dense(i, j) = v;
                off += std::abs(v);
            }
        dense(i, i) = 1.2 * off + 1.0;  // diagonally dominant: no pivoting needed
    }
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            if (dense(i, j) != 0.0) t.emplace_back(i, j, dense(i, j));
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    BandLU lu;
    REQUIRE(lu.factor(A));
    CHECK(lu.storage() == BandLU::envelopeEntries(A));
    CHECK(lu.storage() < long(n) * (lu.lower() + lu.upper() + 1));  // the envelope is narrower than the band
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) b[i] = u(gen);
    Eigen::VectorXd x = b;
    lu.solveInPlace(x.data());
    const Eigen::VectorXd ref = dense.partialPivLu().solve(b);
    CHECK((x - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff() < 1e-13);
}

TEST_CASE("band LU: a matrix that needs pivoting is refused", "[band]") {
    Eigen::SparseMatrix<double> A(3, 3);
    std::vector<Eigen::Triplet<double>> t = {{0, 1, 1.0}, {1, 0, 1.0}, {1, 1, 1.0}, {2, 2, 1.0}};
    A.setFromTriplets(t.begin(), t.end());
    BandLU lu;
    CHECK_FALSE(lu.factor(A));  // a(0,0) = 0
    CHECK(lu.storage() == 0);
}

namespace {
// The tip history of a coupled run with the given factorisation, and what the run used.
std::vector<Vec2> tipHistory(json scene, const std::string& how, std::string& used) {
    scene["solver"] = {{"strategy", "coupled"}, {"factorisation", how}};
    Scene s = parseScene(scene);
    const Mesh mesh = buildMesh(s.mesh);
    auto form = makeFormulation(s, mesh);
    const int cell = mesh.findCell(Vec2(20, 0));
    std::vector<Vec2> tip;
    for (long k = 0; k < s.time.steps; ++k) {
        form->advance();
        form->prepareOutput();
        tip.push_back(form->displacementAt(cell, Vec2(20, 0)));
    }
    const CoupledStep* c = nullptr;
    if (auto* d = dynamic_cast<DisplacementSolver*>(form.get())) c = d->coupledStep();
    if (auto* v = dynamic_cast<VelocityPressureSolver*>(form.get())) c = v->coupledStep();
    used = c->factorisation();
    return tip;
}
}  // namespace

TEST_CASE("coupled step: the band LU and the sparse LU give the same run", "[band][coupled]") {
    for (const char* form : {"displacement", "velocity-pressure"}) {
        json scene = unifsi::test::beamScene(40, 10, "strain", 0.03);
        scene["formulation"] = form;
        if (std::string(form) == "velocity-pressure") scene["pressure_bc"] = "normal-momentum";
        std::string usedAuto, usedBand, usedSparse;
        const auto a = tipHistory(scene, "auto", usedAuto);
        const auto b = tipHistory(scene, "band", usedBand);
        const auto s = tipHistory(scene, "sparse", usedSparse);
        INFO(form << ": auto used " << usedAuto);
        CHECK(usedAuto.rfind("band LU", 0) == 0);  // 40x10 is small: the band
        CHECK(usedSparse == "sparse LU (COLAMD)");
        double diff = 0, scale = 0, same = 0;
        for (size_t k = 0; k < s.size(); ++k) {
            diff = std::max(diff, (b[k] - s[k]).norm());
            same = std::max(same, (a[k] - b[k]).norm());
            scale = std::max(scale, s[k].norm());
        }
        REQUIRE(scale > 1e-3);  // the tip has moved
        INFO("band - sparse, relative: " << diff / scale);
        CHECK(diff / scale < 1e-9);
        CHECK(same == 0.0);  // auto is the band here, bit for bit
    }
}
