#include "linalg/linear_solver.hpp"
#include "core/types.hpp"
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

namespace unifsi {

struct LinearSolver::Impl {
    LinearMethod method;
    double cgTolerance;
    std::vector<double> diag, off;  // the coefficients last factorised
    SpMat A;
    Eigen::SimplicialLDLT<SpMat> ldlt;
    Eigen::VectorXd work;  // the permuted right-hand side of the LDL^T solve
    Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>> cg;
    // The general (non-symmetric) path
    std::vector<double> lower;  // the lower coefficients last factorised (empty: symmetric)
    Eigen::SparseLU<SpMat, Eigen::COLAMDOrdering<int>> lu;
    Eigen::BiCGSTAB<SpMat, Eigen::IncompleteLUT<double>> bicgstab;
};

LinearSolver::LinearSolver(LinearMethod m, double tol) : impl_(std::make_unique<Impl>()) {
    impl_->method = m;
    impl_->cgTolerance = tol;
}
LinearSolver::~LinearSolver() = default;
LinearSolver::LinearSolver(LinearSolver&&) noexcept = default;
LinearSolver& LinearSolver::operator=(LinearSolver&&) noexcept = default;

// x = P^T L^-T D^-1 L^-1 P b with the factors of Eigen's SimplicialLDLT, in the
// order of operations of its own solve (Eigen 3.4: SimplicialCholeskyBase::
// _solve_impl and the sparse triangular solvers), so that the result is the
// same to the last bit, without its temporaries and its generic iterators
// (which took half the time of a 400-cell solve).
void LinearSolver::solveLDLT(Impl& s, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    const SpMat& L = s.ldlt.matrixL().nestedExpression();  // strictly lower, unit diagonal implied
    const Eigen::VectorXd& d = s.ldlt.vectorD();
    const int n = static_cast<int>(b.size());
    const int* perm = s.ldlt.permutationP().indices().data();
    const int* Lp = L.outerIndexPtr();
    const int* Li = L.innerIndexPtr();
    const double* Lx = L.valuePtr();
    s.work.resize(n);
    double* w = s.work.data();
    for (int i = 0; i < n; ++i) w[perm[i]] = b[i];
    for (int i = 0; i < n; ++i) {  // L w = w
        const double t = w[i];
        if (t == 0.0) continue;
        for (int k = Lp[i]; k < Lp[i + 1]; ++k)
            if (Li[k] > i) w[Li[k]] -= t * Lx[k];
    }
    for (int i = 0; i < n; ++i) w[i] = (1.0 / d[i]) * w[i];
    for (int i = n - 1; i >= 0; --i) {  // L^T w = w
        double t = w[i];
        for (int k = Lp[i]; k < Lp[i + 1]; ++k)
            if (Li[k] > i) t -= Lx[k] * w[Li[k]];
        w[i] = t;
    }
    x.resize(n);
    for (int i = 0; i < n; ++i) x[i] = w[perm[i]];
}

void LinearSolver::solve(const std::vector<double>& diag, const std::vector<double>& off,
                         const std::vector<int>& owner, const std::vector<int>& neighbour,
                         const Eigen::VectorXd& b, Eigen::VectorXd& x, const std::vector<double>* lower) {
    Impl& s = *impl_;
    const bool general = lower != nullptr;
    if (diag != s.diag || off != s.off || general != !s.lower.empty() || (general && *lower != s.lower)) {
        const int n = static_cast<int>(diag.size());
        std::vector<Eigen::Triplet<double>> t;
        t.reserve(n + 2 * off.size());
        for (int i = 0; i < n; ++i) t.emplace_back(i, i, diag[i]);
        for (size_t f = 0; f < off.size(); ++f) {
            t.emplace_back(owner[f], neighbour[f], off[f]);
            t.emplace_back(neighbour[f], owner[f], general ? (*lower)[f] : off[f]);
        }
        s.A.resize(n, n);
        s.A.setFromTriplets(t.begin(), t.end());
        if (general && s.method == LinearMethod::direct) {
            s.lu.compute(s.A);
            if (s.lu.info() != Eigen::Success)
                throw std::runtime_error("linear solver: the LU factorisation failed (" + s.lu.lastErrorMessage() + ")");
        } else if (general) {
            s.bicgstab.setTolerance(s.cgTolerance);
            s.bicgstab.setMaxIterations(10 * n + 100);
            s.bicgstab.compute(s.A);
            if (s.bicgstab.info() != Eigen::Success)
                throw std::runtime_error("linear solver: the incomplete-LU preconditioner failed");
        } else if (s.method == LinearMethod::direct) {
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
        if (general) s.lower = *lower;
        else s.lower.clear();
        ++factorisations_;
    }
    if (general && s.method == LinearMethod::direct) {
        x = s.lu.solve(b);
    } else if (general) {
        x = s.bicgstab.solveWithGuess(b, x);
        if (s.bicgstab.info() != Eigen::Success)
            throw std::runtime_error("linear solver: BiCGSTAB did not converge");
    } else if (s.method == LinearMethod::direct) {
        solveLDLT(s, b, x);
    } else {
        x = s.cg.solveWithGuess(b, x);
        if (s.cg.info() != Eigen::Success)
            throw std::runtime_error("linear solver: conjugate gradients did not converge");
    }
}

}  // namespace unifsi
