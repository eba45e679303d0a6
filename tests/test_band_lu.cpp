// The band (envelope) LU of the coupled strategy (solver/linalg/band_lu.hpp): its
// solution against a dense pivoted LU of the same matrix, its refusal of a
// matrix that needs pivoting, and the coupled step it serves against the
// sparse LU on the same beam.  Tolerances: round-off of a well-conditioned
// system for the solve (the test matrix is strictly diagonally dominant by
// 20%, so its condition number is at most a few hundred: 1e-13 is ~500 eps);
// for the beam, the difference measured between the two factorisations over
// a run (4e-11 relative, displacement; 1e-12 velocity-pressure) with a margin.
#include "core/allocations.hpp"
#include "linalg/band_lu.hpp"
#include "beam_scene.hpp"
#include "formulations/displacement_solver.hpp"
#include "run/run.hpp"
#include "formulations/velocity_pressure_solver.hpp"
#include <Eigen/Dense>
#include "catch.hpp"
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
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) b[i] = u(gen);
    Eigen::VectorXd x = b;
    lu.solveInPlace(x.data());
    const Eigen::VectorXd ref = dense.partialPivLu().solve(b);
    CHECK((x - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff() < 1e-13);
}

TEST_CASE("band LU: the envelope counted by hand", "[band]") {
    // 5x5, nonzeros (row, column): the diagonal, (1,0), (3,1), (0,2), (2,4).
    // First nonzero column per row 0,0,2,1,4 -> non-decreasing from the end:
    // 0,0,1,1,4; first nonzero row per column 0,1,0,3,2 -> 0,0,0,2,2.
    // Column j holds rows top..bot: top = 0,0,0,2,2; bot (last row whose first
    // column is <= j) = 1,3,3,3,4: 2 + 4 + 4 + 2 + 3 = 15 entries.
    Eigen::SparseMatrix<double> A(5, 5);
    std::vector<Eigen::Triplet<double>> t = {{0, 0, 4}, {1, 1, 4}, {2, 2, 4}, {3, 3, 4}, {4, 4, 4},
                                             {1, 0, 1}, {3, 1, 1}, {0, 2, 1}, {2, 4, 1}};
    A.setFromTriplets(t.begin(), t.end());
    CHECK(BandLU::envelopeEntries(A) == 15);
    BandLU lu;
    REQUIRE(lu.factor(A));
    CHECK(lu.storage() == 15);
    CHECK(lu.lower() == 2);  // column 1 reaches row 3
    CHECK(lu.upper() == 2);  // column 2 starts at row 0
}

TEST_CASE("band LU: a matrix that needs pivoting is refused", "[band]") {
    Eigen::SparseMatrix<double> A(3, 3);
    std::vector<Eigen::Triplet<double>> t = {{0, 1, 1.0}, {1, 0, 1.0}, {1, 1, 1.0}, {2, 2, 1.0}};
    A.setFromTriplets(t.begin(), t.end());
    BandLU lu;
    CHECK_FALSE(lu.factor(A));  // a(0,0) = 0
    CHECK(lu.storage() == 0);
    // A pivot that is not zero but below 1e-10 of its column's largest entry.
    Eigen::SparseMatrix<double> B(2, 2);
    std::vector<Eigen::Triplet<double>> s = {{0, 0, 1e-12}, {0, 1, 1.0}, {1, 0, 1.0}, {1, 1, 1.0}};
    B.setFromTriplets(s.begin(), s.end());
    CHECK_FALSE(lu.factor(B));
    CHECK(lu.factor(B, 1e-13));  // accepted with a looser tolerance
}

namespace {
std::vector<Vec2> tipHistory(const json& scene, const std::string& how, std::string& used) {
    auto r = unifsi::test::coupledTipHistory(scene, how);
    used = r.used;
    return r.tip;
}
}  // namespace

TEST_CASE("coupled step: the band LU and the sparse direct factor give the same run", "[band][coupled]") {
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
        CHECK(usedSparse == "UMFPACK (SuiteSparse)");  // "sparse": the default sparse direct library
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

// The time loop allocates nothing: the coupled step works in storage set up
// with its factorisation, and the segregated loops (direct solves) assemble
// their matrices into storage kept between loops and steps.  Counted by
// solver/core/allocations.cpp over every operator new (and shown by runScene in
// summary.json), after the first two steps.
TEST_CASE("no heap allocation inside the time loop", "[coupled][allocations]") {
    const long before = heapAllocations();
    std::vector<double>* v = new std::vector<double>(100);
    CHECK(heapAllocations() - before == 2);  // the vector object and its storage: the count sees both
    delete v;
    for (const char* form : {"displacement", "velocity-pressure"}) {
        for (const char* scheme : {"euler", "bdf2"}) {
            for (const char* strategy : {"coupled", "segregated"}) {
                json scene = unifsi::test::beamScene(40, 10, "strain", 0.003);
                scene["formulation"] = form;
                scene["time"]["scheme"] = scheme;
                if (std::string(form) == "velocity-pressure") scene["pressure_bc"] = "normal-momentum";
                scene["solver"] = {{"strategy", strategy}};
                const RunResult r = runScene(parseScene(scene), false);
                INFO(form << ", " << scheme << ", " << strategy << ": " << r.steps << " steps");
                REQUIRE(r.steps == 30);
                CHECK(r.laterStepAllocations == 0);
            }
        }
    }
    // ... while the same run's setup (mesh, fields, factorisation) is seen allocating
    json scene = unifsi::test::beamScene(40, 10, "strain", 0.003);
    const long start = heapAllocations();
    runScene(parseScene(scene), false);
    CHECK(heapAllocations() - start > 100);
}
