// The displacement formulation under the coupled strategy: its step's
// unknowns and history as blocks (CoupledLayout), the step's equations as the
// affine residual the strategy probes (the fixed point of the segregated
// loop, displacement_solver.cpp), and the fields packed and unpacked.
#include "formulations/displacement_solver.hpp"
#include <cmath>
#include <string>

namespace unifsi {

// The coupled step's blocks (CoupledLayout, displacement_solver.hpp).
DisplacementSolver::CoupledLayout DisplacementSolver::coupledLayout(bool transient) const {
    const int n = mesh_.nCells();
    CoupledLayout L;
    BlockPacking x;
    L.D = x.add<2>(n);
    L.Db = x.add<2>(mesh_.nBoundaryFaces());
    L.Df = x.add<2>(static_cast<int>(divSigma_.interfaces().size()));
    L.xSize = x.size();
    BlockPacking y;
    for (VectorBlock& h : L.history) h = y.add<2>(transient ? n : 0);
    L.ySize = y.size();
    return L;
}

// The step's equations as an affine residual for the coupled strategy, over
// the unknowns and history of coupledLayout; the residual is the momentum
// equation and, per boundary face and material interface, the difference
// between D_b and the value its condition (or the interface closure) gives --
// the fixed point of the segregated loop.
AffineStep DisplacementSolver::affineStep(bool transient) {
    const int n = mesh_.nCells(), nb = mesh_.nBoundaryFaces();
    const CoupledLayout L = coupledLayout(transient);
    AffineStep s;
    for (int i = 0; i < n; ++i) s.xCell.insert(s.xCell.end(), {i, i});
    for (int b = 0; b < nb; ++b) {
        int P = mesh_.owner[mesh_.nInternalFaces() + b];
        s.xCell.insert(s.xCell.end(), {P, P});
    }
    for (int f : divSigma_.interfaces()) s.xCell.insert(s.xCell.end(), {mesh_.owner[f], mesh_.owner[f]});
    for (const VectorBlock& h : L.history)
        for (int i = 0; i < h.count; ++i) s.yCell.insert(s.yCell.end(), {i, i});
    s.xScale.assign(s.xCell.size(), 1.0);  // metres
    // Every unknown is a displacement component (x, y alternating): the
    // multigrid aggregates the boundary values with their cells' (measured
    // on 320x80: static 55 BiCGSTAB iterations, 69 with them left out).
    s.xField.resize(s.xCell.size());
    for (size_t u = 0; u < s.xField.size(); ++u) s.xField[u] = static_cast<int>(u % 2);
    s.yScale.assign(s.yCell.size(), 1.0);  // metres, metres per second
    const std::array<std::vector<Vec2>*, 4> hist = historyFields();
    s.evaluate = [this, transient, n, layout = L, hist](const Eigen::VectorXd& x, const Eigen::VectorXd& y, Eigen::VectorXd& r,
                                               Eigen::VectorXd& yNew) {
        const CoupledLayout L = layout;  // a local copy (see unpackUnknowns)
        unpackUnknowns(L, x);
        for (int k = 0; k < 4; ++k)
            for (int i = 0; i < L.history[k].count; ++i)
                (*hist[k])[i] = Vec2(y[L.history[k].at(i)], y[L.history[k].at(i) + 1]);
        const std::vector<Vec2> Db = D_.boundary, Df = divSigma_.interfaceD();
        divSigma_.correctBoundary(D_);
        assembledFor_ = AssemblyKey();  // the probes assemble whole
        assembleEquation(assembleInertia(transient));
        const std::vector<Vec2> res = DEqn_.residual(D_.cells);  // b - A D
        r.resize(L.xSize);
        for (int i = 0; i < n; ++i) r.segment<2>(L.D.at(i)) = -res[i];
        for (int b = 0; b < L.Db.count; ++b) r.segment<2>(L.Db.at(b)) = Db[b] - D_.boundary[b];
        for (int k = 0; k < L.Df.count; ++k) r.segment<2>(L.Df.at(k)) = Df[k] - divSigma_.interfaceD()[k];
        yNew.resize(y.size());
        if (!transient) return;
        const SecondDerivative k = SecondDerivative::of(scheme_);
        for (int i = 0; i < n; ++i) {
            Vec2 V = k.rateCoeff * D_.cells[i] + SecondDerivative::rateExplicit(scheme_, Dhist_, Vhist_, i);
            yNew.segment<2>(L.history[0].at(i)) = D_.cells[i];
            yNew.segment<2>(L.history[1].at(i)) = Dhist_.old[i];
            yNew.segment<2>(L.history[2].at(i)) = V;
            yNew.segment<2>(L.history[3].at(i)) = Vhist_.old[i];
        }
    };
    return s;
}

// One step (or the static solve) of the coupled strategy.  The probes
// disturb D and the history; both are set from the solution afterwards.
StepInfo DisplacementSolver::solveCoupled(bool transient) {
    const int k = CoupledSteps::index(transient, scheme_);
    const CoupledLayout L = coupledLayout(transient);
    Eigen::VectorXd& x = coupledX_;
    Eigen::VectorXd& y = coupledY_;
    x.resize(L.xSize);
    // After the first transient step the history lives in y alone (only this
    // strategy reads it, and unpacking it every step costs a tenth of the step).
    if (!transient && historyInY_) {  // a static solve uses y for nothing: keep the history in the fields
        unpackHistory(coupledLayout(true));
        historyInY_ = false;
    }
    if (!(transient && historyInY_)) packHistory(L);
    coupled_.at(k, mesh_, [&] { return affineStep(transient); }, controls_.coupledSolve, bodyForce_ || loadsVary())
        .advance(y, x);
    unpackUnknowns(L, x);
    historyInY_ = transient;
    stale_ = true;
    StepInfo info;
    info.outer = 1;
    info.converged = true;  // a direct solve of the step's equations (verified when probed)
    if (!D_.cells.empty() && !std::isfinite(x.sum()))
        throw DivergenceError("displacement formulation (coupled): the displacement is not finite at t = " +
                              std::to_string(time_) + " s");
    return info;
}

// The coupled step's unknowns x into the fields.
void DisplacementSolver::unpackUnknowns(const CoupledLayout& layout, const Eigen::VectorXd& x) {
    const CoupledLayout L = layout;  // a local copy: no store through the fields can alias it
    for (int i = 0; i < L.D.count; ++i) D_.cells[i] = x.segment<2>(L.D.at(i));
    for (int b = 0; b < L.Db.count; ++b) D_.boundary[b] = x.segment<2>(L.Db.at(b));
    std::vector<Vec2>& Df = divSigma_.interfaceD();
    for (int k = 0; k < L.Df.count; ++k) Df[k] = x.segment<2>(L.Df.at(k));
}

// The history fields into the coupled step's y (empty for a static solve).
void DisplacementSolver::packHistory(const CoupledLayout& layout) {
    const CoupledLayout L = layout;  // a local copy: no store through the fields can alias it
    const std::array<std::vector<Vec2>*, 4> hist = historyFields();
    coupledY_.resize(L.ySize);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < L.history[j].count; ++i) coupledY_.segment<2>(L.history[j].at(i)) = (*hist[j])[i];
}

void DisplacementSolver::unpackHistory(const CoupledLayout& layout) {
    const CoupledLayout L = layout;  // a local copy: no store through the fields can alias it
    const std::array<std::vector<Vec2>*, 4> hist = historyFields();
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < L.history[j].count; ++i) (*hist[j])[i] = coupledY_.segment<2>(L.history[j].at(i));
}

// Steps whose fields nobody reads, at once with the coupled step's power
// (constant step only: after the start, without a time-dependent load).
void DisplacementSolver::advanceMany(long steps) {
    if (!coupled_.canPropagate(controls_.strategy, bodyForce_ || loadsVary(), time_)) return Formulation::advanceMany(steps);
    const CoupledLayout L = coupledLayout(true);
    if (!historyInY_) packHistory(L);
    coupled_[2].advanceMany(coupledY_, steps);
    historyInY_ = true;
    for (int i = 0; i < L.history[0].count; ++i) D_.cells[i] = coupledY_.segment<2>(L.history[0].at(i));  // D^n; D_b follows at the next advance()
    time_ += steps * scheme_.dt;
    stale_ = true;
}

}  // namespace unifsi
