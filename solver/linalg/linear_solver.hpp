// Sparse linear solves for the segregated finite-volume equations.
//
// Two methods, selectable in the scene (solver.linear_solver):
//  - "direct": a sparse Cholesky (LDL^T) factorisation, computed once and
//    reused for as long as the matrix does not change -- for a linear solid at
//    constant dt that is the whole run, so each solve is two triangular solves;
//  - "cg": conjugate gradients with an incomplete-Cholesky preconditioner,
//    warm-started from the current iterate.
// A matrix that is not symmetric (lower coefficients given apart: convection,
// a one-sided closure) takes the general path: a sparse LU (COLAMD ordering)
// for "direct", BiCGSTAB with an incomplete LU (ILUT) for "cg".
// The benchmark in tests/ and the README give the measured comparison.
#pragma once
#include "core/controls.hpp"
#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

namespace unifsi {

using SpMat = Eigen::SparseMatrix<double>;


class LinearSolver {
public:
    explicit LinearSolver(LinearMethod m = LinearMethod::direct, double cgTolerance = 1e-12);
    ~LinearSolver();
    LinearSolver(LinearSolver&&) noexcept;
    LinearSolver& operator=(LinearSolver&&) noexcept;

    // Solve with the matrix given by (diag, off, owner, neighbour); the
    // matrix is refactorised only if its coefficients differ from the last.
    // lower: the coefficient of phi_P in row N per face (nullptr: off, symmetric).
    void solve(const std::vector<double>& diag, const std::vector<double>& off,
               const std::vector<int>& owner, const std::vector<int>& neighbour,
               const Eigen::VectorXd& b, Eigen::VectorXd& x, const std::vector<double>* lower = nullptr);
    int factorisations() const { return factorisations_; }

private:
    struct Impl;
    static void solveLDLT(Impl& s, const Eigen::VectorXd& b, Eigen::VectorXd& x);
    std::unique_ptr<Impl> impl_;
    int factorisations_ = 0;
};

}  // namespace unifsi
