#include "strategies/partitioned_step.hpp"
#include "conditions/boundary_types.hpp"
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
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

double InterfaceSpectrum::factor(double w) const {
    double f = complete ? 0.0 : std::abs(1.0 - w);  // (the modes not computed: between the dominant one and 0)
    for (const auto& l : eigenvalues) f = std::max(f, std::abs(1.0 - w * (1.0 - l)));
    return f;
}

double InterfaceSpectrum::relaxationLimit() const {
    double limit = 2.0;  // (lambda = 0: any w < 2)
    for (const auto& l : eigenvalues) {
        const std::complex<double> mu = 1.0 - l;
        if (mu.real() <= 0) return 0.0;
        limit = std::min(limit, 2.0 * mu.real() / std::norm(mu));
    }
    return limit;
}

std::string InterfaceSpectrum::describe() const {
    if (eigenvalues.empty()) return "the interface operator is empty";
    const std::complex<double> l = eigenvalues.front();
    std::string d = "the interface operator's " + std::string(complete ? "" : "estimated ") + "dominant eigenvalue " +
                    messageNumber(l.real(), 3) + (l.imag() != 0 ? (l.imag() > 0 ? "+" : "") + messageNumber(l.imag(), 3) + "i" : "") +
                    " (" + std::to_string(size) + " interface unknowns; the fluid's added stiffness over a step times "
                    "the solid's compliance at the interface over a step)";
    const double w = relaxationLimit();
    return d + (w > 0 ? ": fixed relaxation converges for solver.relaxation below " + messageNumber(w, 3)
                      : ": no fixed relaxation converges");
}

double PartitionedStep::Result::factor() const {
    const int k = static_cast<int>(residuals.size());
    if (k < 4) return std::nan("");
    const int m = std::min(k - 2, 10);
    if (!(residuals[k - 1 - m] > 0)) return std::nan("");
    return std::pow(residuals[k - 1] / residuals[k - 1 - m], 1.0 / m);
}

// M z_I: the solid's interface answer to the fluid's answer to the interface data z_I.
Eigen::VectorXd PartitionedStep::applyM(const Eigen::VectorXd& zI) const {
    Eigen::VectorXd zS = Eigen::VectorXd::Zero(S_.size());
    for (size_t k = 0; k < iface_.size(); ++k) zS[iface_[k]] = zI[k];
    const Eigen::VectorXd zF = luF_.solve(JFS_ * zS);
    const Eigen::VectorXd s = luS_.solve(JSF_ * zF);
    Eigen::VectorXd out(iface_.size());
    for (size_t k = 0; k < iface_.size(); ++k) out[k] = s[iface_[k]];
    return out;
}

// Every eigenvalue of M (a dense matrix of one column per interface unknown)
// up to 800 of them; beyond, the dominant one by the power iteration.
void PartitionedStep::computeSpectrum() {
    const int m = static_cast<int>(iface_.size());
    spectrum_.size = m;
    if (m == 0) return;
    if (m <= 800) {
        Eigen::MatrixXd M(m, m);
        Eigen::VectorXd e = Eigen::VectorXd::Zero(m);
        for (int k = 0; k < m; ++k) {
            e[k] = 1.0;
            M.col(k) = applyM(e);
            e[k] = 0.0;
        }
        Eigen::EigenSolver<Eigen::MatrixXd> es(M, false);
        if (es.info() == Eigen::Success) {
            spectrum_.eigenvalues.assign(es.eigenvalues().data(), es.eigenvalues().data() + m);
            std::sort(spectrum_.eigenvalues.begin(), spectrum_.eigenvalues.end(),
                      [](const auto& a, const auto& b) { return std::abs(a) > std::abs(b); });
            spectrum_.complete = true;
            return;
        }
    }
    Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(m, 1.0, 2.0);  // deterministic start
    double lambda = 0;
    for (int it = 0; it < 100; ++it) {
        v.normalize();
        const Eigen::VectorXd w = applyM(v);
        lambda = v.dot(w);  // Rayleigh quotient
        if (!(w.norm() > 0)) break;
        v = w;
    }
    spectrum_.eigenvalues = {std::complex<double>(lambda, 0.0)};
}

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
    computeSpectrum();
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
    r.residuals.reserve(controls_.maxIterations);
    Eigen::VectorXd rI, rIold, zI(iface_.size());
    double omega = controls_.relaxation;
    Eigen::VectorXd z(n);
    for (r.iterations = 1; r.iterations <= controls_.maxIterations; ++r.iterations) {
        zF = luF_.solve(bF - JFS_ * zS);                    // the fluid, the interface's motion given
        const Eigen::VectorXd zSnew = luS_.solve(bS - JSF_ * zF);  // the solid, the fluid's traction given
        for (size_t i = 0; i < F_.size(); ++i) z[F_[i]] = zF[i];
        for (size_t j = 0; j < S_.size(); ++j) z[S_[j]] = zSnew[j];
        r.residual = (Jhat_ * z - b).cwiseAbs().maxCoeff() / bNorm;  // with this fluid and solid answer
        r.residuals.push_back(r.residual);
        // Diverged: past 1e12, or (at the last iteration) no smaller than the
        // step's right side, so that the answer has no correct digit
        if (!std::isfinite(r.residual) || r.residual > 1e12 || (r.iterations == controls_.maxIterations && r.residual >= 1)) {
            last_ = r;
            if (!advanced_) firstFactor_ = r.factor(), advanced_ = true;
            throw DivergenceError(diverged(r, omega));
        }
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
    if (!advanced_) firstFactor_ = r.factor(), advanced_ = true;
    last_ = r;
    x.resize(n);
    for (size_t i = 0; i < F_.size(); ++i) x[F_[i]] = scale[F_[i]] * zF[i];
    for (size_t j = 0; j < S_.size(); ++j) x[S_[j]] = scale[S_[j]] * zS[j];
    y = step_.newHistory(x, y);
    return r;
}

std::string PartitionedStep::diverged(const Result& r, double omega) const {
    const double measured = r.factor();
    std::string why = controls_.aitken
                          ? "Aitken's relaxation (last factor " + messageNumber(omega, 3) + ")"
                          : "solver.relaxation " + messageNumber(controls_.relaxation, 3) + " multiplies the interface's error by " +
                                messageNumber(spectrum_.factor(controls_.relaxation), 3) + " per iteration" +
                                (std::isfinite(measured) ? " (measured " + messageNumber(measured, 3) + ")" : "");
    const double limit = spectrum_.relaxationLimit();
    return "the partitioned iteration diverged (iteration " + std::to_string(r.iterations) + ", residual " +
           messageNumber(r.residual, 3) + "): " + why + "; " + spectrum_.describe() + ". Use " +
           (controls_.aitken ? "" : "solver.aitken true, ") +
           (limit > 0 ? "solver.relaxation below " + messageNumber(limit, 3) + ", " : "") + "or solver.strategy \"coupled\"";
}

}  // namespace unifsi
