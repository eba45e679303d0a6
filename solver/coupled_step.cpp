#include "coupled_step.hpp"
#include <algorithm>
#include <cmath>
#include <queue>
#include <random>
#include <stdexcept>
#include <string>

namespace unifsi {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// Cells within `depth` face-neighbour steps of each cell (itself included).
std::vector<std::vector<int>> cellsWithin(const Mesh& mesh, int depth) {
    const int n = mesh.nCells();
    std::vector<std::vector<int>> adj(n);
    for (int f = 0; f < mesh.nInternalFaces(); ++f) {
        adj[mesh.owner[f]].push_back(mesh.neighbour[f]);
        adj[mesh.neighbour[f]].push_back(mesh.owner[f]);
    }
    std::vector<std::vector<int>> near(n);
    std::vector<int> dist(n, -1);
    for (int s = 0; s < n; ++s) {
        std::queue<int> q;
        q.push(s);
        dist[s] = 0;
        while (!q.empty()) {
            int c = q.front();
            q.pop();
            near[s].push_back(c);
            if (dist[c] == depth) continue;
            for (int nb : adj[c])
                if (dist[nb] < 0) {
                    dist[nb] = dist[c] + 1;
                    q.push(nb);
                }
        }
        for (int c : near[s]) dist[c] = -1;
    }
    return near;
}

// A probing plan for one set of unknowns: groups of unknowns perturbed
// together, and for each (cell, group) the unknown of that group near the cell.
struct ProbePlan {
    std::vector<std::vector<int>> groups;  // unknown indices
    std::vector<int> slotOf, colourOf;     // per unknown; per cell
    std::vector<std::vector<int>> unknownsOfCell;

    ProbePlan(const std::vector<int>& cellOf, const std::vector<int>& colour, int nColours, int nCells)
        : slotOf(cellOf.size()), colourOf(colour), unknownsOfCell(nCells) {
        int slots = 0;
        for (size_t j = 0; j < cellOf.size(); ++j) {
            auto& u = unknownsOfCell[cellOf[j]];
            slotOf[j] = static_cast<int>(u.size());
            u.push_back(static_cast<int>(j));
            slots = std::max(slots, slotOf[j] + 1);
        }
        groups.assign(static_cast<size_t>(nColours) * slots, {});
        for (size_t j = 0; j < cellOf.size(); ++j)
            groups[static_cast<size_t>(colour[cellOf[j]]) * slots + slotOf[j]].push_back(static_cast<int>(j));
        groups.erase(std::remove_if(groups.begin(), groups.end(), [](const auto& g) { return g.empty(); }),
                     groups.end());
    }
};

double maxAbs(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

struct ReachExceeded : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace

// The stencil's reach is not known beforehand (it grows with the boundary
// conditions' gradients, the Rhie-Chow interpolation, ...): start small, widen
// when an equation turns out to see farther.
CoupledStep::CoupledStep(const Mesh& mesh, AffineStep step, int reach) : step_(std::move(step)) {
    for (int r = reach;; ++r) {
        try {
            build(mesh, r);
            return;
        } catch (const ReachExceeded& e) {
            probes_ = 0;
            if (r >= 8) throw std::runtime_error(e.what());
        }
    }
}

void CoupledStep::build(const Mesh& mesh, int reach) {
    reach_ = reach;
    const int nx = static_cast<int>(step_.xCell.size()), ny = static_cast<int>(step_.yCell.size());
    const int nc = mesh.nCells();
    // Distance-2*reach colouring, greedy in cell order.
    const auto conflict = cellsWithin(mesh, 2 * reach);
    const auto nearRow = cellsWithin(mesh, reach);
    std::vector<int> colour(nc, -1);
    int nColours = 0;
    for (int c = 0; c < nc; ++c) {
        std::vector<char> used(conflict[c].size() + 1, 0);
        for (int o : conflict[c])
            if (colour[o] >= 0 && colour[o] < static_cast<int>(used.size())) used[colour[o]] = 1;
        int k = 0;
        while (used[k]) ++k;
        colour[c] = k;
        nColours = std::max(nColours, k + 1);
    }

    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(nx), y0 = Eigen::VectorXd::Zero(ny);
    Eigen::VectorXd r0, yn0;
    step_.evaluate(x0, y0, r0, yn0);
    c_ = r0;
    d_ = yn0;
    const int nr = static_cast<int>(r0.size()), nyOut = static_cast<int>(yn0.size());
    if (nr != nx || nyOut != ny)
        throw std::runtime_error("coupled strategy: the residual has " + std::to_string(nr) + " equations for " +
                                 std::to_string(nx) + " unknowns");
    // Which cell an equation belongs to: its unknown's (the residual is ordered as x, the new history as y).
    auto probe = [&](const std::vector<int>& cellOf, const std::vector<double>& scale, bool isX,
                     Triplets& tR, Triplets& tY) {
        ProbePlan plan(cellOf, colour, nColours, nc);
        Eigen::VectorXd x = x0, y = y0, r, yn;
        for (const auto& g : plan.groups) {
            const int slot = plan.slotOf[g.front()];
            const int col = colour[cellOf[g.front()]];
            for (int j : g) (isX ? x : y)[j] = scale[j];
            step_.evaluate(x, y, r, yn);
            ++probes_;
            for (int j : g) (isX ? x : y)[j] = 0.0;
            auto attribute = [&](const Eigen::VectorXd& v, const Eigen::VectorXd& v0, const std::vector<int>& rowCell,
                                 Triplets& t) {
                for (int i = 0; i < v.size(); ++i) {
                    const double delta = v[i] - v0[i];
                    if (delta == 0.0) continue;
                    const double noise = 1e-11 * std::max(std::abs(v[i]), std::abs(v0[i]));
                    int found = -1;
                    for (int cell : nearRow[rowCell[i]])
                        if (colour[cell] == col) {
                            const auto& u = plan.unknownsOfCell[cell];
                            if (slot < static_cast<int>(u.size())) found = u[slot];
                            break;
                        }
                    if (found < 0) {
                        if (std::abs(delta) <= noise) continue;
                        throw ReachExceeded("coupled strategy: equation " + std::to_string(i) +
                                                 " depends on an unknown more than " + std::to_string(reach) +
                                                 " cells away");
                    }
                    if (std::abs(delta) > noise) t.emplace_back(i, found, delta / scale[found]);
                }
            };
            attribute(r, r0, step_.xCell, tR);
            attribute(yn, yn0, step_.yCell, tY);
        }
    };
    Triplets tJ, tK, tL, tM;
    probe(step_.xCell, step_.xScale, true, tJ, tL);
    probe(step_.yCell, step_.yScale, false, tK, tM);
    J_.resize(nx, nx);
    J_.setFromTriplets(tJ.begin(), tJ.end());
    K_.resize(nx, ny);
    K_.setFromTriplets(tK.begin(), tK.end());
    L_.resize(ny, nx);
    L_.setFromTriplets(tL.begin(), tL.end());
    M_.resize(ny, ny);
    M_.setFromTriplets(tM.begin(), tM.end());

    // Verify the affine model at two random states against direct evaluation.
    std::mt19937 gen(12345);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 2; ++trial) {
        Eigen::VectorXd x(nx), y(ny), r, yn;
        for (int j = 0; j < nx; ++j) x[j] = step_.xScale[j] * u(gen);
        for (int j = 0; j < ny; ++j) y[j] = step_.yScale[j] * u(gen);
        step_.evaluate(x, y, r, yn);
        Eigen::VectorXd rm = J_ * x + K_ * y + c_, ym = L_ * x + M_ * y + d_;
        const double er = maxAbs(rm - r) / std::max(maxAbs(r), 1e-300);
        const double ey = maxAbs(ym - yn) / std::max(maxAbs(yn), 1e-300);
        if (!(er < 1e-8 && ey < 1e-8))
            throw std::runtime_error("coupled strategy: the probed matrices do not reproduce the residual (relative error " +
                                     std::to_string(std::max(er, ey)) + "): the equations are not affine");
    }

    // Equilibrate: columns by the unknowns' scales, rows by their largest entry.
    Eigen::SparseMatrix<double> Js = J_;
    for (int k = 0; k < Js.outerSize(); ++k)
        for (Eigen::SparseMatrix<double>::InnerIterator it(Js, k); it; ++it) it.valueRef() *= step_.xScale[it.col()];
    rowScale_ = Eigen::VectorXd::Zero(nx);
    for (int k = 0; k < Js.outerSize(); ++k)
        for (Eigen::SparseMatrix<double>::InnerIterator it(Js, k); it; ++it)
            rowScale_[it.row()] = std::max(rowScale_[it.row()], std::abs(it.value()));
    for (int i = 0; i < nx; ++i) {
        if (rowScale_[i] == 0.0)
            throw std::runtime_error("coupled strategy: equation " + std::to_string(i) + " depends on no unknown");
        rowScale_[i] = 1.0 / rowScale_[i];
    }
    Js = rowScale_.asDiagonal() * Js;
    lu_.compute(Js);
    if (lu_.info() != Eigen::Success)
        throw std::runtime_error("coupled strategy: the coupled matrix could not be factorised (" + lu_.lastErrorMessage() + ")");
    rhs_.resize(nx);
}

void CoupledStep::updateConstants() {
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(J_.cols()), y0 = Eigen::VectorXd::Zero(K_.cols());
    step_.evaluate(x0, y0, c_, d_);
}

void CoupledStep::advance(Eigen::VectorXd& y, Eigen::VectorXd& x) {
    rhs_.noalias() = K_ * y;
    rhs_ += c_;
    rhs_ = -rowScale_.cwiseProduct(rhs_);
    x = lu_.solve(rhs_);
    for (int j = 0; j < x.size(); ++j) x[j] *= step_.xScale[j];
    yNew_ = d_;
    yNew_.noalias() += L_ * x;
    yNew_.noalias() += M_ * y;
    y.swap(yNew_);
}

Eigen::MatrixXd CoupledStep::stepMatrix() const {
    Eigen::MatrixXd B = rowScale_.asDiagonal() * Eigen::MatrixXd(K_);
    Eigen::MatrixXd X = lu_.solve(B);
    for (long j = 0; j < X.rows(); ++j) X.row(j) *= -step_.xScale[j];
    Eigen::MatrixXd S = L_ * X;
    S += Eigen::MatrixXd(M_);
    return S;
}

void CoupledStep::advanceMany(Eigen::VectorXd& y, long steps) {
    const long ny = K_.cols();
    if (steps <= 0) return;
    if (ny > 12000)
        throw std::runtime_error("coupled strategy: propagating " + std::to_string(steps) + " steps at once needs a dense " +
                                 std::to_string(ny) + "^2 matrix; refine less or step directly (solver.propagate = false)");
    if (powerSteps_ != steps) {
        // One step as an augmented matrix A = [S s; 0 1].
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(ny + 1, ny + 1);
        Eigen::MatrixXd B(J_.rows(), ny + 1);
        B.leftCols(ny) = Eigen::MatrixXd(K_);
        B.col(ny) = c_;
        B = rowScale_.asDiagonal() * B;
        Eigen::MatrixXd X = lu_.solve(B);  // J~^{-1} R [K c]
        for (long j = 0; j < X.rows(); ++j) X.row(j) *= -step_.xScale[j];
        A.topRows(ny) = L_ * X;
        A.topLeftCorner(ny, ny) += Eigen::MatrixXd(M_);
        A.block(0, ny, ny, 1) += d_;
        A(ny, ny) = 1.0;
        // A^steps by repeated squaring.
        Eigen::MatrixXd P = Eigen::MatrixXd::Identity(ny + 1, ny + 1), T(ny + 1, ny + 1);
        for (long m = steps; m > 0; m >>= 1) {
            if (m & 1) {
                T.noalias() = P * A;
                P.swap(T);
            }
            if (m > 1) {
                T.noalias() = A * A;
                A.swap(T);
            }
        }
        power_.swap(P);
        powerSteps_ = steps;
    }
    Eigen::VectorXd ya(ny + 1);
    ya.head(ny) = y;
    ya[ny] = 1.0;
    y.noalias() = power_.topRows(ny) * ya;
}

void CoupledStep::solveJacobian(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
    Eigen::VectorXd r = rowScale_.cwiseProduct(b);
    x = lu_.solve(r);
    for (int j = 0; j < x.size(); ++j) x[j] *= step_.xScale[j];
}

long CoupledStep::factorNonZeros() const { return static_cast<long>(lu_.nnzL() + lu_.nnzU()); }

}  // namespace unifsi
