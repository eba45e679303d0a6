#include "partitioned_step.hpp"
#include <cmath>
#include <stdexcept>

namespace unifsi {

namespace {
// The block of A with rows `rows` and columns `cols` (positions into A).
Eigen::SparseMatrix<double> block(const Eigen::SparseMatrix<double>& A, const std::vector<int>& rows, const std::vector<int>& cols) {
    std::vector<int> rowAt(A.rows(), -1), colAt(A.cols(), -1);
    for (size_t i = 0; i < rows.size(); ++i) rowAt[rows[i]] = static_cast<int>(i);
    for (size_t j = 0; j < cols.size(); ++j) colAt[cols[j]] = static_cast<int>(j);
    std::vector<Eigen::Triplet<double>> t;
    for (int k = 0; k < A.outerSize(); ++k)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it)
            if (rowAt[it.row()] >= 0 && colAt[it.col()] >= 0) t.emplace_back(rowAt[it.row()], colAt[it.col()], it.value());
    Eigen::SparseMatrix<double> B(static_cast<int>(rows.size()), static_cast<int>(cols.size()));
    B.setFromTriplets(t.begin(), t.end());
    return B;
}
}  // namespace

PartitionedStep::PartitionedStep(const CoupledStep& step, std::vector<char> solid, PartitionedControls controls)
    : step_(step), controls_(controls) {
    const int n = step.unknowns();
    if (static_cast<int>(solid.size()) != n) throw std::logic_error("partitioned: a side for every unknown");
    for (int i = 0; i < n; ++i) (solid[i] ? S_ : F_).push_back(i);
    if (F_.empty() || S_.empty()) throw InputError("solver.strategy \"partitioned\": the scene needs a fluid and a solid");
    // Equilibrated as the coupled step's: columns by the unknowns' scales, rows by their largest entry
    Jhat_ = step.equilibratedJacobian();
    luF_.compute(block(Jhat_, F_, F_));
    luS_.compute(block(Jhat_, S_, S_));
    if (luF_.info() != Eigen::Success || luS_.info() != Eigen::Success)
        throw std::runtime_error("partitioned strategy: a subdomain's matrix could not be factorised");
    JFS_ = block(Jhat_, F_, S_);
    JSF_ = block(Jhat_, S_, F_);
    // The interface data: the solid unknowns the fluid's equations see
    std::vector<char> seen(S_.size(), 0);
    for (int k = 0; k < JFS_.outerSize(); ++k)
        for (Eigen::SparseMatrix<double>::InnerIterator it(JFS_, k); it; ++it)
            if (it.value() != 0.0) seen[it.col()] = 1;
    for (size_t j = 0; j < S_.size(); ++j)
        if (seen[j]) iface_.push_back(static_cast<int>(j));
}

PartitionedStep::Result PartitionedStep::advance(Eigen::VectorXd& y, Eigen::VectorXd& x) {
    const int n = step_.unknowns();
    const std::vector<double>& scale = step_.unknownScales();
    // b^ = -R (K y + c), in the scaled unknowns z = X^{-1} x
    const Eigen::VectorXd b = step_.rightSide(y);
    Eigen::VectorXd bF(F_.size()), bS(S_.size()), zS(S_.size()), zF(F_.size());
    for (size_t i = 0; i < F_.size(); ++i) bF[i] = b[F_[i]];
    for (size_t j = 0; j < S_.size(); ++j) {
        bS[j] = b[S_[j]];
        zS[j] = x.size() == n ? x[S_[j]] / scale[S_[j]] : 0.0;
    }
    const double bNorm = std::max(b.cwiseAbs().maxCoeff(), 1e-300);
    Result r;
    Eigen::VectorXd rI, rIold, zI(iface_.size());
    double omega = controls_.relaxation;
    Eigen::VectorXd z(n);
    for (r.iterations = 1; r.iterations <= controls_.maxIterations; ++r.iterations) {
        zF = luF_.solve(bF - JFS_ * zS);                    // the fluid, the interface's motion given
        const Eigen::VectorXd zSnew = luS_.solve(bS - JSF_ * zF);  // the solid, the fluid's traction given
        for (size_t i = 0; i < F_.size(); ++i) z[F_[i]] = zF[i];
        for (size_t j = 0; j < S_.size(); ++j) z[S_[j]] = zSnew[j];
        r.residual = (Jhat_ * z - b).cwiseAbs().maxCoeff() / bNorm;  // with this fluid and solid answer
        if (!std::isfinite(r.residual) || r.residual > 1e12) break;   // diverged
        if (r.residual <= controls_.tolerance) {
            r.converged = true;
            zS = zSnew;
            break;
        }
        // The interface data relaxed; the solid's other unknowns follow its solve
        rI.resize(iface_.size());
        for (size_t k = 0; k < iface_.size(); ++k) rI[k] = zSnew[iface_[k]] - zS[iface_[k]];
        if (controls_.aitken && r.iterations > 1) {
            const Eigen::VectorXd d = rI - rIold;
            const double dd = d.squaredNorm();
            if (dd > 0) omega = -omega * rIold.dot(d) / dd;
        }
        for (size_t k = 0; k < iface_.size(); ++k) zI[k] = zS[iface_[k]] + omega * rI[k];
        zS = zSnew;
        for (size_t k = 0; k < iface_.size(); ++k) zS[iface_[k]] = zI[k];
        rIold = rI;
    }
    r.iterations = std::min(r.iterations, controls_.maxIterations);
    x.resize(n);
    for (size_t i = 0; i < F_.size(); ++i) x[F_[i]] = scale[F_[i]] * zF[i];
    for (size_t j = 0; j < S_.size(); ++j) x[S_[j]] = scale[S_[j]] * zS[j];
    y = step_.newHistory(x, y);
    return r;
}

}  // namespace unifsi
