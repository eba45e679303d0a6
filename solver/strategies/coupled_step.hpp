// The block-coupled strategy: a time step of a linear solid solved as one
// sparse system instead of by segregated outer loops.
//
// A formulation writes its discrete equations of one step as a residual
//     R(x; y) = J x + K y + c = 0,
// affine in the step's unknowns x (cell and lagged boundary values) and in the
// history y (the old time levels), and the new history as
//     y' = L x + M y + d.
// Both are exactly the equations the segregated loops converge to (the same
// functions evaluate them), so the coupled answer is the segregated answer
// without its splitting error.  The matrices are found by probing the
// residual with unit perturbations, many unknowns at once: unknowns whose
// cells are more than 2*reach cells apart (a distance-2*reach colouring of the
// cell graph) cannot reach a common equation when every equation depends only
// on unknowns within `reach` cells, and the probe then checks that claim (an
// equation that responds to no candidate unknown is an error) and verifies the
// matrices against direct evaluations at random states.
//
// J is factorised once: a dense band LU on small meshes (band_lu.hpp, the
// cells ordered column by column across the short side), a sparse LU on
// larger ones; above kKrylovCells cells (controls.hpp) it is solved by
// BiCGSTAB with an aggregation multigrid (multigrid.hpp), warm-started from
// the last two steps' solutions.  The row and column scalings and the band ordering are folded
// into K and L, so that a step is one sparse product K y + c, the two
// triangular sweeps in place, and L x + M y + d.  With the Krylov solve the
// history's parts are not stored: K y + c and M y + d are one evaluation of
// the residual at x = 0 (K alone held more entries than J: 7.8 against 4.9
// million on the velocity-pressure 640x160 beam), and only J and L are probed.
#pragma once
#include "linalg/band_lu.hpp"
#include "core/controls.hpp"
#include "core/formulation.hpp"
#include "core/mesh.hpp"
#include "linalg/multigrid.hpp"
#include "linalg/sparse_direct.hpp"
#include "core/time_scheme.hpp"
#include <Eigen/SparseCore>
#include <functional>
#include <memory>
#include <string>

namespace unifsi {

// A *= diag(s) from the left (rows) or the right (columns), in place: Eigen's
// diagonal-times-sparse assignment copies per column (82% of the coupled
// setup on 640x160 when it was used).
template <int Options>
void scaleRows(Eigen::SparseMatrix<double, Options>& A, const Eigen::VectorXd& s) {
    for (int k = 0; k < A.outerSize(); ++k)
        for (typename Eigen::SparseMatrix<double, Options>::InnerIterator it(A, k); it; ++it) it.valueRef() *= s[it.row()];
}
template <int Options>
void scaleColumns(Eigen::SparseMatrix<double, Options>& A, const Eigen::VectorXd& s) {
    for (int k = 0; k < A.outerSize(); ++k)
        for (typename Eigen::SparseMatrix<double, Options>::InnerIterator it(A, k); it; ++it) it.valueRef() *= s[it.col()];
}

struct AffineStep {
    // The cell each unknown (x), history value (y) belongs to, and a typical
    // magnitude of each (the probe amplitude, so that round-off in the
    // residual stays small relative to the response).
    std::vector<int> xCell, yCell;
    std::vector<double> xScale, yScale;
    // Whether each unknown is the solid's (for the partitioned coupling; empty: no fluid).
    std::vector<char> xSolid;
    // The field component of each unknown, for the Krylov solve's multigrid:
    // unknowns of one field in neighbouring cells are aggregated (-1: none);
    // empty: the Krylov solve is preconditioned by the diagonal only.
    std::vector<int> xField;
    // r = R(x; y), yNew = the new history; both sized by the callee.
    std::function<void(const Eigen::VectorXd& x, const Eigen::VectorXd& y, Eigen::VectorXd& r,
                       Eigen::VectorXd& yNew)>
        evaluate;
};

class CoupledStep {
public:
    // Probes, verifies and factorises; throws std::runtime_error if the
    // equations reach farther than `reach` cells or the matrix is singular.
    // `how`: the factorisation (band: an error if the band LU is unstable).
    CoupledStep(const Mesh& mesh, AffineStep step, CoupledSolve how = {}, int reach = 3);

    // One step: solve R(x; y) = 0 and replace y by the new history.
    void advance(Eigen::VectorXd& y, Eigen::VectorXd& x);
    // `steps` steps at once for a step that does not change (constant dt and
    // loads): y <- S^steps y + s_steps, the power of the step's affine map
    //   S = M - L J^{-1} K,  s = d - L J^{-1} c,
    // formed densely (size of y squared: for small meshes only) and cached for
    // the last `steps`.  The same discrete solution as stepping, to round-off.
    void advanceMany(Eigen::VectorXd& y, long steps);
    // The homogeneous part S = M - L J^{-1} K of the step's map y' = S y + s
    // (dense): its spectral radius decides stability.
    Eigen::MatrixXd stepMatrix() const;
    // x = J^{-1} b (for eigen-analyses with the factorised step matrix).
    void solveJacobian(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
    // The triangular solves alone, in place, on the equilibrated (and, for the
    // band, reordered) system: the least a step of this system can cost (the
    // benchmark's floor).
    void solveFactorised(Eigen::VectorXd& b) const { solveHat(b); }
    // Re-evaluate the constant parts c, d (loads that change in time).
    void updateConstants();

    int unknowns() const { return nx_; }
    long factorNonZeros() const;  // entries of the factors (the band's, zeros included; the multigrid's)
    // Which factorisation a step uses: "band LU (lower 68, upper 68)", "MUMPS (METIS)",
    // "BiCGSTAB + aggregation multigrid (5 levels)".
    std::string factorisation() const;
    bool iterative() const { return static_cast<bool>(krylov_); }
    // The Krylov iterations per solve so far (0 for the direct solves).
    double meanIterations() const { return krylovSolves_ ? double(krylovIterations_) / krylovSolves_ : 0.0; }
    // Why the solve differs from the one asked for ("auto": the factor did not
    // fit in memory); empty otherwise.
    const std::string& note() const { return note_; }
    double conditionBound() const { return conditionBound_; }
    int probes() const { return probes_; }
    // The sparse direct factor's symbolic analysis and numeric factorisation, s
    // (0 for the band and the Krylov solve), and its analysed size (-1: none).
    double analysisSeconds() const { return analysisSeconds_; }
    double factorSeconds() const { return factorSeconds_; }
    double estimatedFactorBytes() const { return direct_ ? direct_->estimatedBytes() : -1.0; }
    // R of the equilibrated system R J X (the row scaling).
    const Eigen::VectorXd& rowScales() const { return rowScale_; }
    int reach() const { return reach_; }
    using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
    const std::vector<int>& unknownCells() const { return step_.xCell; }
    // For a solve done elsewhere (partitioned_step.hpp), in the unknowns'
    // order and scaled as the coupled solve's, z = X^-1 x: the matrix R J X,
    // the right side -R (K y + c), and the new history y' = L x + M y + d.
    const RowMatrix& equilibratedJacobian() const { return krylov_ ? krylov_->matrix() : Jhat_; }
    Eigen::VectorXd rightSide(const Eigen::VectorXd& y) const;
    Eigen::VectorXd newHistory(const Eigen::VectorXd& x, const Eigen::VectorXd& y) const;
    const std::vector<double>& unknownScales() const { return step_.xScale; }
    const std::vector<char>& unknownSides() const { return step_.xSolid; }

private:
    AffineStep step_;
    int nx_ = 0, ny_ = 0;
    Eigen::VectorXd c_, d_, rowScale_;
    // The system as solved ("hat"), with R the row scaling, X the unknowns'
    // scales and P the band ordering (identity for the sparse LU, which
    // orders itself, and for the Krylov solve): the factorised matrix is
    // P R J X P^T, and Jhat_ holds R J X in the unknowns' order (handed to
    // the Krylov solve when there is one); K^ = -P R K, c^ = -P R c,
    // L^ = L X P^T, and N = [L^ M] (by rows: a step's products are row-wise
    // dot products).  With the Krylov solve K^, c^, M and N are not formed.
    RowMatrix Jhat_, Khat_, Lhat_, M_, N_;
    Eigen::VectorXd chat_;
    // The history's parts by evaluation (the Krylov solve): the residual and
    // new history at x = 0.
    bool matrixFree_ = false;
    Eigen::VectorXd zeroX_, r0_, y0_;
    std::vector<int> hatOf_;  // position of each unknown in the solved system
    BandLU band_;
    std::unique_ptr<SparseDirect> direct_;  // when the band is not used
    Eigen::VectorXd sweep_;                  // the direct solve's right side
    double conditionBound_ = 0;             // the test solve's lower bound of the condition number (checkCondition)
    std::string note_;                      // why the solve is not the one asked for (empty: it is)
    Eigen::VectorXd z_;  // [x^; y] of the step being taken
    CoupledSolve how_;
    std::unique_ptr<Bicgstab> krylov_;  // instead of a factor, above kKrylovCells
    mutable long krylovIterations_ = 0, krylovSolves_ = 0;
    Eigen::VectorXd last_, beforeLast_, krylovRhs_;  // the last steps' solutions (the Krylov guess)
    int lastCount_ = 0;
    void krylovSolve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
    // Chooses and computes the factor right after J is probed and equilibrated
    // (before the history's matrices, which the Krylov solve does not store).
    void factorise(const Mesh& mesh);
    void equilibrate(RowMatrix& J);
    bool tryBand(const Eigen::SparseMatrix<double>& A);
    void startKrylov(const Mesh& mesh);
    DirectLibrary directLibrary() const;
    static double backwardError(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& x, const Eigen::VectorXd& b);
    void checkCondition(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& x, const Eigen::VectorXd& b,
                        const std::string& solve);
    void setHat();
    void solveHat(Eigen::VectorXd& b) const;
    void solveHat(Eigen::MatrixXd& B) const;
    int probes_ = 0;
    int reach_ = 0;
    double analysisSeconds_ = 0, factorSeconds_ = 0;
    void build(const Mesh& mesh, int reach);
    long powerSteps_ = 0;
    Eigen::MatrixXd power_;  // the augmented [S s; 0 1]^powerSteps_
};

// The coupled strategy's systems of one formulation: [0] the static solve,
// [1] a BDF2 start step (its coefficients differ), [2] every other step.
// Used by both formulations: each only says how its step's equations read
// (its AffineStep) and how its fields pack into x and y.
class CoupledSteps {
public:
    static int index(bool transient, const TimeScheme& s) {
        return !transient ? 0 : (s.start && s.scheme == Scheme::bdf2) ? 1 : 2;
    }
    // System k, probed from make() the first time it is needed (and every
    // time when its matrix changes from step to step: a fluid's convection);
    // otherwise its constant part is re-evaluated when the loads vary in time.
    template <class Make>
    CoupledStep& at(int k, const Mesh& mesh, Make make, const CoupledSolve& how, bool constantsVary, bool matrixVaries = false) {
        if (!step_[k] || matrixVaries) step_[k] = std::make_unique<CoupledStep>(mesh, make(), how);
        else if (constantsVary) step_[k]->updateConstants();
        return *step_[k];
    }
    bool has(int k) const { return static_cast<bool>(step_[k]); }
    // Whether steps can be taken at once by the power of the step's map: the
    // coupled strategy, a step system that exists and does not change (past
    // the start, no force or load varying in time).  (The scene refuses
    // solver.propagate with the Krylov solve, which stores no step map.)
    bool canPropagate(Strategy s, bool constantsVary, double time) const {
        return s == Strategy::coupled && has(2) && !constantsVary && time != 0.0;
    }
    CoupledStep& operator[](int k) { return *step_[k]; }
    // The one a caller inspects (its matrix, factor, spectrum): the steps', else the static one's.
    const CoupledStep* current() const { return step_[2] ? step_[2].get() : step_[0].get(); }

private:
    std::unique_ptr<CoupledStep> step_[3];
};

}  // namespace unifsi
