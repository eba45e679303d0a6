#include "linalg/multigrid.hpp"
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace unifsi {

namespace {

using RowMatrix = Multigrid::RowMatrix;

std::string show(double v) {
    std::ostringstream o;
    o.precision(3);
    o << v;
    return o.str();
}

// One Gauss-Seidel sweep of A x = b, forward or backward.
void gaussSeidel(const RowMatrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& x, bool forward) {
    const int n = static_cast<int>(A.rows());
    const int* start = A.outerIndexPtr();
    const int* col = A.innerIndexPtr();
    const double* val = A.valuePtr();
    for (int s = 0; s < n; ++s) {
        const int i = forward ? s : n - 1 - s;
        double sum = b[i], diag = 0.0;
        for (int k = start[i]; k < start[i + 1]; ++k) {
            if (col[k] == i) diag = val[k];
            else sum -= val[k] * x[col[k]];
        }
        x[i] = sum / diag;
    }
}

void requireDiagonal(const RowMatrix& A, int level) {
    for (int i = 0; i < A.rows(); ++i)
        if (A.coeff(i, i) == 0.0)
            throw std::runtime_error("multigrid: row " + std::to_string(i) + " of level " + std::to_string(level) +
                                     " has a zero diagonal (Gauss-Seidel cannot smooth it)");
}

}  // namespace

Multigrid::Multigrid(const RowMatrix& A0, std::vector<int> ci, std::vector<int> cj, std::vector<int> field, int coarsest)
    : fine_(&A0) {
    // Levels are built in place: Eigen 3.4's sparse matrices have no move
    // constructor, so moving a Level (or growing the vector) copies them.
    level_.reserve(128);
    RowMatrix coarser;
    for (int l = 0;; ++l) {
        const RowMatrix& A = l ? coarser : A0;
        const int n = static_cast<int>(A.rows());
        requireDiagonal(A, l);
        // Aggregates: (i/2, j/2, field); unknowns without a field join none.
        std::vector<long> key(n, -1);
        for (int u = 0; u < n; ++u)
            if (field[u] >= 0) key[u] = ((static_cast<long>(ci[u] / 2) << 24) + cj[u] / 2) * 64 + field[u];
        std::vector<long> keys;
        for (long k : key)
            if (k >= 0) keys.push_back(k);
        std::sort(keys.begin(), keys.end());
        keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
        const int nc = static_cast<int>(keys.size());
        level_.emplace_back();
        Level& L = level_.back();
        if (l) L.A.swap(coarser);  // (A, which referred to it, is not used past here)
        const RowMatrix& Al = l ? L.A : A0;
        if (n <= coarsest || nc == 0 || nc > 0.9 * n) {
            coarse_.compute(Eigen::SparseMatrix<double>(Al));
            if (coarse_.info() != Eigen::Success)
                throw std::runtime_error("multigrid: the coarsest system could not be factorised (" + coarse_.lastErrorMessage() + ")");
            break;
        }
        std::vector<int> ni(nc), nj(nc), nf(nc);
        std::vector<Eigen::Triplet<double>> t;
        for (int u = 0; u < n; ++u) {
            if (key[u] < 0) continue;
            const int a = static_cast<int>(std::lower_bound(keys.begin(), keys.end(), key[u]) - keys.begin());
            t.emplace_back(u, a, 1.0);
            ni[a] = ci[u] / 2;
            nj[a] = cj[u] / 2;
            nf[a] = field[u];
        }
        L.P.resize(n, nc);
        L.P.setFromTriplets(t.begin(), t.end());
        L.R = L.P.transpose();
        {
            const RowMatrix AP = Al * L.P;
            RowMatrix Ac = L.R * AP;
            coarser.swap(Ac);
        }
        ci = std::move(ni);
        cj = std::move(nj);
        field = std::move(nf);
    }
    for (size_t l = 0; l < level_.size(); ++l) {
        const long n = matrix(l).rows();
        level_[l].x.resize(n);
        level_[l].b.resize(n);
        level_[l].r.resize(n);
    }
}

void Multigrid::cycle(size_t l) const {
    const Level& L = level_[l];
    const RowMatrix& A = matrix(l);
    if (l + 1 == level_.size()) {
        L.x = coarse_.solve(L.b);
        return;
    }
    L.x.setZero();
    gaussSeidel(A, L.b, L.x, true);
    L.r = L.b;
    L.r.noalias() -= A * L.x;
    level_[l + 1].b.noalias() = L.R * L.r;
    cycle(l + 1);
    L.x.noalias() += L.P * level_[l + 1].x;
    gaussSeidel(A, L.b, L.x, false);
}

void Multigrid::apply(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
    level_[0].b = b;
    cycle(0);
    x = level_[0].x;
}

long Multigrid::storedEntries() const {
    long n = 0;
    for (size_t l = 0; l < level_.size(); ++l) n += (l ? level_[l].A.nonZeros() : 0) + 2 * level_[l].P.nonZeros();
    return n;
}

Bicgstab::Bicgstab(RowMatrix&& A, const std::vector<int>& i, const std::vector<int>& j, const std::vector<int>& field,
                   double tolerance, int maxIterations)
    : tolerance_(tolerance), maxIterations_(maxIterations) {
    A_.swap(A);
    if (!field.empty()) mg_ = std::make_unique<Multigrid>(A_, i, j, field);
    const long n = A_.rows();
    invDiag_.resize(n);
    for (long i = 0; i < n; ++i) {
        const double d = A_.coeff(i, i);
        if (d == 0.0 && !mg_) throw std::runtime_error("BiCGSTAB: row " + std::to_string(i) + " has a zero diagonal (no Jacobi preconditioner)");
        invDiag_[i] = d != 0.0 ? 1.0 / d : 0.0;
    }
    for (auto* v : {&r_, &rhat_, &p_, &v_, &y_, &s_, &z_, &t_}) v->resize(n);
}

void Bicgstab::precondition(const Eigen::VectorXd& in, Eigen::VectorXd& out) const {
    if (mg_) mg_->apply(in, out);
    else out = invDiag_.cwiseProduct(in);
}

std::string Bicgstab::describe() const {
    return mg_ ? "BiCGSTAB + aggregation multigrid (" + std::to_string(mg_->levels()) + " levels)" : "BiCGSTAB + Jacobi";
}

// The textbook right-preconditioned BiCGSTAB (van der Vorst 1992), restarted
// from the true residual when it breaks down or its recursive residual has
// drifted from the true one.
int Bicgstab::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
    const double bnorm = b.norm();
    if (bnorm == 0.0) {
        x.setZero();
        return 0;
    }
    const double goal = tolerance_ * bnorm;
    int it = 0;
    double rnorm = 0.0;
    while (true) {  // one restart per pass
        r_ = b;
        r_.noalias() -= A_ * x;
        rnorm = r_.norm();
        if (rnorm <= goal || it >= maxIterations_) break;
        rhat_ = r_;
        double rho = 1.0, alpha = 1.0, omega = 1.0;
        v_.setZero();
        p_.setZero();
        while (it < maxIterations_) {
            ++it;
            const double rhoNew = rhat_.dot(r_);
            if (rhoNew == 0.0 || omega == 0.0) break;  // breakdown: restart
            const double beta = (rhoNew / rho) * (alpha / omega);
            rho = rhoNew;
            p_ = r_ + beta * (p_ - omega * v_);
            precondition(p_, y_);
            v_.noalias() = A_ * y_;
            const double rv = rhat_.dot(v_);
            if (rv == 0.0) break;  // breakdown: restart
            alpha = rho / rv;
            x += alpha * y_;
            s_ = r_ - alpha * v_;
            if (s_.norm() <= goal) break;
            precondition(s_, z_);
            t_.noalias() = A_ * z_;
            const double tt = t_.squaredNorm();
            omega = tt > 0.0 ? t_.dot(s_) / tt : 0.0;
            x += omega * z_;
            r_ = s_ - omega * t_;
            if (r_.norm() <= goal) break;
        }
        if (!std::isfinite(x.squaredNorm()))
            throw std::runtime_error(describe() + ": the iterate is not finite after " + std::to_string(it) + " iterations");
    }
    if (rnorm > goal)
        throw std::runtime_error(describe() + " did not converge: relative residual " + show(rnorm / bnorm) +
                                 " after " + std::to_string(it) + " iterations (tolerance " + show(tolerance_) +
                                 ", solver.krylov_tolerance; at most " + std::to_string(maxIterations_) +
                                 ", solver.krylov_max_iterations)");
    return it;
}

}  // namespace unifsi
