// An aggregation multigrid for the coupled step's system, and the
// preconditioned BiCGSTAB that uses it: the coupled strategy's solve on
// meshes where a sparse LU's fill outgrows the memory (coupled_step.hpp).
//
// The coarse spaces are geometric: on a structured block the unknowns of one
// field component in 2 x 2 cells form one coarse unknown (piecewise-constant
// prolongation P), and the coarse matrix is the Galerkin product P^T A P, so
// nothing beyond the fine matrix is needed (no coarse mesh, no re-probing).
// Unknowns given no field (field -1) stay on the fine level and are left to
// the smoother.  One Gauss-Seidel sweep before (forward) and after (backward)
// each coarse correction; a sparse LU on the coarsest level.
//
// Measured on the 20x5 beam's equilibrated systems, 320x80, relative residual
// 1e-10 from a zero guess (BiCGSTAB iterations): displacement step 11 (Jacobi
// 58, ILUT(1e-3, 5) 5), static 55 (Jacobi 1988, ILUT 119); velocity-pressure
// step 13 with only the velocity aggregated (Jacobi 42; aggregating the
// pressure and boundary unknowns too made the coarse correction diverge).
#pragma once
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <memory>
#include <string>
#include <vector>

namespace unifsi {

class Multigrid {
public:
    using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
    // A: the fine system (kept by reference: it must outlive the multigrid);
    // per unknown its cell's column i and row j in the block, and its field
    // component (-1: none).  Coarsens until at most `coarsest` unknowns
    // remain or aggregation stops reducing them.
    Multigrid(const RowMatrix& A, std::vector<int> i, std::vector<int> j, std::vector<int> field, int coarsest = 1500);
    Multigrid(const Multigrid&) = delete;  // it points at its fine matrix
    Multigrid& operator=(const Multigrid&) = delete;
    // x = one V-cycle applied to b (x's input is ignored).
    void apply(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
    int levels() const { return static_cast<int>(level_.size()); }
    long storedEntries() const;  // the coarse matrices' and prolongations' entries

private:
    struct Level {
        RowMatrix A, P, R;  // R = P^T; A empty on the finest level (fine_)
        mutable Eigen::VectorXd x, b, r;
    };
    const RowMatrix* fine_;
    std::vector<Level> level_;
    const RowMatrix& matrix(size_t l) const { return l ? level_[l].A : *fine_; }
    Eigen::SparseLU<Eigen::SparseMatrix<double>> coarse_;
    void cycle(size_t l) const;
};

// Solves A x = b by BiCGSTAB preconditioned (on the right) with the
// multigrid, or with A's diagonal (Jacobi) when no multigrid is given, from
// the guess in x, to ||b - A x|| <= tolerance ||b||.  Returns the iterations;
// throws std::runtime_error naming the residual reached when it does not
// converge within maxIterations or breaks down.
class Bicgstab {
public:
    // The multigrid's cells and fields as Multigrid's; field empty: Jacobi.
    // A is taken over (swapped out of the caller's matrix: Eigen 3.4's sparse
    // matrices have no move constructor, and the system is the largest object).
    Bicgstab(Multigrid::RowMatrix&& A, const std::vector<int>& i, const std::vector<int>& j, const std::vector<int>& field,
             double tolerance, int maxIterations);
    Bicgstab(const Bicgstab&) = delete;  // its multigrid points at A_
    Bicgstab& operator=(const Bicgstab&) = delete;
    int solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
    std::string describe() const;
    long storedEntries() const { return mg_ ? mg_->storedEntries() : 0; }
    const Multigrid::RowMatrix& matrix() const { return A_; }

private:
    Multigrid::RowMatrix A_;
    std::unique_ptr<Multigrid> mg_;
    Eigen::VectorXd invDiag_;
    double tolerance_;
    int maxIterations_;
    mutable Eigen::VectorXd r_, rhat_, p_, v_, y_, s_, z_, t_;
    void precondition(const Eigen::VectorXd& in, Eigen::VectorXd& out) const;
};

}  // namespace unifsi
