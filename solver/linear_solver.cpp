#include "linear_solver.hpp"
#include "types.hpp"
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

namespace unifsi {

struct LinearSolver::Impl {
    LinearMethod method;
    double cgTolerance;
    std::vector<double> diag, off;  // the coefficients last factorised
    SpMat A;
    Eigen::SimplicialLDLT<SpMat> ldlt;
    Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>> cg;
};

LinearSolver::LinearSolver(LinearMethod m, double tol) : impl_(std::make_unique<Impl>()) {
    impl_->method = m;
    impl_->cgTolerance = tol;
}
LinearSolver::~LinearSolver() = default;
LinearSolver::LinearSolver(LinearSolver&&) noexcept = default;
LinearSolver& LinearSolver::operator=(LinearSolver&&) noexcept = default;

void LinearSolver::solve(const std::vector<double>& diag, const std::vector<double>& off,
                         const std::vector<int>& owner, const std::vector<int>& neighbour,
                         const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    Impl& s = *impl_;
    if (diag != s.diag || off != s.off) {
        const int n = static_cast<int>(diag.size());
        std::vector<Eigen::Triplet<double>> t;
        t.reserve(n + 2 * off.size());
        for (int i = 0; i < n; ++i) t.emplace_back(i, i, diag[i]);
        for (size_t f = 0; f < off.size(); ++f) {
            t.emplace_back(owner[f], neighbour[f], off[f]);
            t.emplace_back(neighbour[f], owner[f], off[f]);
        }
        s.A.resize(n, n);
        s.A.setFromTriplets(t.begin(), t.end());
        if (s.method == LinearMethod::direct) {
            s.ldlt.compute(s.A);
            if (s.ldlt.info() != Eigen::Success)
                throw std::runtime_error("linear solver: the factorisation failed (singular matrix: is any boundary fixed?)");
        } else {
            s.cg.setTolerance(s.cgTolerance);
            s.cg.setMaxIterations(10 * n + 100);
            s.cg.compute(s.A);
            if (s.cg.info() != Eigen::Success)
                throw std::runtime_error("linear solver: the incomplete-Cholesky preconditioner failed");
        }
        s.diag = diag;
        s.off = off;
        ++factorisations_;
    }
    if (s.method == LinearMethod::direct) {
        x = s.ldlt.solve(b);
    } else {
        x = s.cg.solveWithGuess(b, x);
        if (s.cg.info() != Eigen::Success)
            throw std::runtime_error("linear solver: conjugate gradients did not converge");
    }
}

}  // namespace unifsi
