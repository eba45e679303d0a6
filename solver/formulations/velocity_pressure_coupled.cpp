// The velocity-pressure formulation under the coupled strategy: its step's
// unknowns and history as blocks (CoupledLayout), the step's equations as the
// affine residual the strategy probes (the fixed point of the segregated
// loop, velocity_pressure_solver.cpp), and the fields packed and unpacked.
#include "formulations/velocity_pressure_solver.hpp"
#include <cassert>
#include <cmath>
#include <string>

namespace unifsi {

// The coupled step's blocks (CoupledLayout, velocity_pressure_solver.hpp).
VelocityPressureSolver::CoupledLayout VelocityPressureSolver::coupledLayout(bool inertia) const {
    const int n = mesh_.nCells(), nb = mesh_.nBoundaryFaces(), nI = static_cast<int>(devSigma_.interfaces().size());
    const bool rate = rateActive_ && inertia;
    CoupledLayout L;
    BlockPacking x;
    L.U = x.add<2>(n);
    L.p = x.add<1>(n);
    L.pb = x.add<1>(nb);
    L.Db = x.add<2>(nb);
    L.Df = x.add<2>(nI);
    L.Ub = x.add<2>(rate ? nb : 0);
    L.ifCorr = x.add<2>(interfaceGivenPressure() ? nI : 0);
    L.xSize = x.size();
    BlockPacking y;
    const int hn = inertia ? n : 0, hb = inertia ? nb : 0;
    for (VectorBlock* cells : {&L.D, &L.Uold, &L.UoldOld}) *cells = y.add<2>(hn);
    for (ScalarBlock* faces : {&L.PhiB, &L.phiB}) *faces = y.add<1>(hb);
    L.DstarF = y.add<2>(rate ? nI : 0);
    L.ySize = y.size();
    return L;
}

// The step's equations as an affine residual for the coupled strategy: the
// fixed point of outerLoop, over the unknowns and history of coupledLayout;
// without inertia y is empty and D* comes from the solver's state.
AffineStep VelocityPressureSolver::affineStep(bool inertia) {
    const int n = mesh_.nCells(), nb = mesh_.nBoundaryFaces(), ni = mesh_.nInternalFaces();
    const CoupledLayout L = coupledLayout(inertia);
    AffineStep s;
    const double pScale = 1e-3 * mat_.maxE();  // a typical stress: the probes' amplitude
    // Each unknown's cell, block by block.
    for (int i = 0; i < n; ++i) s.xCell.insert(s.xCell.end(), {i, i});
    for (int i = 0; i < n; ++i) s.xCell.push_back(i);
    for (int b = 0; b < nb; ++b) s.xCell.push_back(mesh_.owner[ni + b]);
    for (int b = 0; b < nb; ++b) s.xCell.insert(s.xCell.end(), {mesh_.owner[ni + b], mesh_.owner[ni + b]});
    for (int f : devSigma_.interfaces()) s.xCell.insert(s.xCell.end(), {mesh_.owner[f], mesh_.owner[f]});
    for (int b = 0; b < L.Ub.count; ++b) s.xCell.insert(s.xCell.end(), {mesh_.owner[ni + b], mesh_.owner[ni + b]});
    if (L.ifCorr.count > 0)
        for (int f : devSigma_.interfaces()) s.xCell.insert(s.xCell.end(), {mesh_.owner[f], mesh_.neighbour[f]});
    assert(static_cast<int>(s.xCell.size()) == L.xSize);
    s.xScale.assign(s.xCell.size(), 1.0);
    std::fill(s.xScale.begin() + L.p.offset, s.xScale.begin() + L.p.end(), pScale);
    std::fill(s.xScale.begin() + L.pb.offset, s.xScale.begin() + L.pb.end(), pScale);
    std::fill(s.xScale.begin() + L.ifCorr.offset, s.xScale.begin() + L.ifCorr.end(), pScale);
    // The multigrid aggregates the cells' velocity only: with the pressure
    // and the boundary values aggregated too its coarse correction diverged
    // (measured on the 20x5 beam's 320x80 step system).
    s.xField.assign(s.xCell.size(), -1);
    for (int u = 0; u < L.U.size(); ++u) s.xField[L.U.offset + u] = u % 2;
    // Each unknown on its cell's side; the interfaces' D_f the solid's (the
    // partitioned coupling gives the fluid the solid's interface motion).
    if (mat_.anyFluid()) {
        s.xSolid.resize(s.xCell.size());
        for (size_t i = 0; i < s.xCell.size(); ++i) s.xSolid[i] = !mat_.isFluid(s.xCell[i]);
        std::fill(s.xSolid.begin() + L.Df.offset, s.xSolid.begin() + L.Df.end(), 1);
    }
    if (inertia) {
        for (int k = 0; k < 3; ++k)  // D^n, U^n, U^{n-1}
            for (int i = 0; i < n; ++i) s.yCell.insert(s.yCell.end(), {i, i});
        for (int k = 0; k < 2; ++k)  // Phi_b, phi_b
            for (int b = 0; b < nb; ++b) s.yCell.push_back(mesh_.owner[ni + b]);
        if (L.DstarF.count > 0)  // D* on the interfaces
            for (int f : devSigma_.interfaces()) s.yCell.insert(s.yCell.end(), {mesh_.owner[f], mesh_.owner[f]});
    }
    assert(static_cast<int>(s.yCell.size()) == L.ySize);
    s.yScale.assign(s.yCell.size(), 1.0);
    s.evaluate = [this, inertia, n, nb, layout = L](const Eigen::VectorXd& x, const Eigen::VectorXd& y, Eigen::VectorXd& r,
                                           Eigen::VectorXd& yNew) {
        const CoupledLayout L = layout;  // a local copy (see unpackUnknowns)
        assembledFor_ = AssemblyKey();  // assembled whole here, and so at the next loop
        unpackUnknowns(L, x);
        if (inertia) {
            for (int i = 0; i < n; ++i) {
                Uhist_.old[i] = y.segment<2>(L.Uold.at(i));
                Uhist_.oldOld[i] = y.segment<2>(L.UoldOld.at(i));
                Dstar_.cells[i] = y.segment<2>(L.D.at(i)) + half_ * Uhist_.old[i];
            }
            for (int b = 0; b < nb; ++b) PhiStarB_[b] = y[L.PhiB.at(b)] + half_ * y[L.phiB.at(b)];
            for (int k = 0; k < L.DstarF.count; ++k) DstarF_[k] = y.segment<2>(L.DstarF.at(k));
            updateDisplacementFluxStar();
        }
        const std::vector<double> pb = p_.boundary;
        const std::vector<Vec2> Db = D_.boundary, Df = devSigma_.interfaceD(), Ub = U_.boundary;
        const std::vector<double> corrP = ifCorrP_, corrN = ifCorrN_;
        std::vector<Vec2> gradp;
        updateD();
        pressureGradient(gradp);
        momentumEquation(inertia, Assemble::whole, UEqn_);
        const std::vector<Vec2> rU = (UEqn_ + gradp).residual(U_.cells);  // b - A U
        pressureEquation(UEqn_, inertia, gradp, Assemble::whole, work_, pEqn_);
        const std::vector<double> rp = pEqn_.residual(p_.cells);
        updateBoundaryVelocityFlux(work_);
        updateBoundaryPressure();
        r.resize(L.xSize);
        for (int i = 0; i < n; ++i) {
            r.segment<2>(L.U.at(i)) = -rU[i];
            r[L.p.at(i)] = -rp[i];
        }
        for (int b = 0; b < nb; ++b) {
            r[L.pb.at(b)] = pb[b] - p_.boundary[b];
            r.segment<2>(L.Db.at(b)) = Db[b] - D_.boundary[b];
        }
        // (In the Dirichlet-Neumann form the closure leaves D_f as given and
        // returns the solid side's answer apart.)
        const std::vector<Vec2>& DfNew = devSigma_.dirichletNeumann() ? devSigma_.interfaceDFromSolid() : devSigma_.interfaceD();
        for (int k = 0; k < L.Df.count; ++k) r.segment<2>(L.Df.at(k)) = Df[k] - DfNew[k];
        for (int b = 0; b < L.Ub.count; ++b) r.segment<2>(L.Ub.at(b)) = Ub[b] - U_.boundary[b];
        for (int k = 0; k < L.ifCorr.count; ++k) {
            r[L.ifCorr.at(k)] = corrP[k] - ifCorrP_[k];
            r[L.ifCorr.at(k) + 1] = corrN[k] - ifCorrN_[k];
        }
        yNew.resize(y.size());
        if (!inertia) return;
        for (int i = 0; i < n; ++i) {
            yNew.segment<2>(L.D.at(i)) = D_.cells[i];  // D* + h U^{n+1} (Eq. 8)
            yNew.segment<2>(L.Uold.at(i)) = U_.cells[i];
            yNew.segment<2>(L.UoldOld.at(i)) = Uhist_.old[i];
        }
        for (int b = 0; b < nb; ++b) {
            yNew[L.PhiB.at(b)] = PhiStarB_[b] + half_ * phiB_[b];
            yNew[L.phiB.at(b)] = phiB_[b];
        }
        // the next step's D* = D_f + h U_f = 2 D_f - D* (Eq. 8 on the face)
        for (int k = 0; k < L.DstarF.count; ++k)
            yNew.segment<2>(L.DstarF.at(k)) = 2.0 * devSigma_.interfaceD()[k] - DstarF_[k];
    };
    return s;
}

// One step (or the static solve) of the coupled strategy; the probes disturb
// the state, which is set from the solution afterwards.
StepInfo VelocityPressureSolver::solveCoupled(bool inertia) {
    const int n = mesh_.nCells();
    const int k = CoupledSteps::index(inertia, scheme_);
    const CoupledLayout L = coupledLayout(inertia);
    Eigen::VectorXd& x = coupledX_;
    Eigen::VectorXd& y = coupledY_;
    // Zero when new: the partitioned iteration starts from x (its solid's
    // interface values); left uninitialised, the first step's start was
    // whatever the heap held (found by valgrind: a test that diverged or not
    // with the tests run before it).
    if (x.size() != L.xSize) x = Eigen::VectorXd::Zero(L.xSize);
    packHistory(L);
    // The probes disturb the fields; all of them are set from x and y below.
    CoupledStep& step = coupled_.at(k, mesh_, [&] { return affineStep(inertia); }, controls_.coupledSolve,
                                    bodyForce_ || loadsVary(), inertia && convection_.active());
    PartitionedStep::Result part;
    if (controls_.partitioned.on && inertia) {
        if (partitionedFor_ != &step || !partitioned_ || convection_.active()) {  // a new system: the BDF2 start's, convection's
            partitioned_ = std::make_unique<PartitionedStep>(step, step.unknownSides(), controls_.partitioned);
            partitionedFor_ = &step;
        }
        part = partitioned_->advance(y, x);
    } else {
        step.advance(y, x);
    }
    unpackUnknowns(L, x);
    if (inertia) {
        unpackHistory(L);
    } else {
        for (int i = 0; i < n; ++i) D_.cells[i] = Dstar_.cells[i] + half_ * U_.cells[i];
    }
    stale_ = true;
    if (!std::isfinite(x.sum()) || !std::isfinite(y.sum()))
        throw DivergenceError("velocity-pressure formulation (coupled): the solution is not finite at t = " +
                              std::to_string(time_) + " s");
    checkBounded(controls_.partitioned.on ? "partitioned" : "coupled");
    StepInfo info;
    info.outer = 1;
    info.converged = true;  // a direct solve of the step's equations (verified when probed)
    if (controls_.partitioned.on && inertia) {  // the Dirichlet-Neumann iterations
        info.outer = part.iterations;
        info.converged = part.converged;
        info.residual = part.residual;
    }
    return info;
}

// The coupled step's unknowns x into the fields.
void VelocityPressureSolver::unpackUnknowns(const CoupledLayout& layout, const Eigen::VectorXd& x) {
    const CoupledLayout L = layout;  // a local copy: no store through the fields can alias it
    for (int i = 0; i < L.U.count; ++i) {
        U_.cells[i] = x.segment<2>(L.U.at(i));
        p_.cells[i] = x[L.p.at(i)];
    }
    for (int b = 0; b < L.pb.count; ++b) {
        p_.boundary[b] = x[L.pb.at(b)];
        D_.boundary[b] = x.segment<2>(L.Db.at(b));
    }
    std::vector<Vec2>& Df = devSigma_.interfaceD();
    for (int k = 0; k < L.Df.count; ++k) Df[k] = x.segment<2>(L.Df.at(k));
    for (int b = 0; b < L.Ub.count; ++b) U_.boundary[b] = x.segment<2>(L.Ub.at(b));
    for (int k = 0; k < L.ifCorr.count; ++k) {
        ifCorrP_[k] = x[L.ifCorr.at(k)];
        ifCorrN_[k] = x[L.ifCorr.at(k) + 1];
    }
}

// The fields into the coupled step's history y (empty without inertia).
void VelocityPressureSolver::packHistory(const CoupledLayout& layout) {
    const CoupledLayout L = layout;  // a local copy: no store through the fields can alias it
    Eigen::VectorXd& y = coupledY_;
    y.resize(L.ySize);
    for (int k = 0; k < L.DstarF.count; ++k) y.segment<2>(L.DstarF.at(k)) = DstarNextF_[k];  // D* of the step about to be taken
    for (int i = 0; i < L.D.count; ++i) {
        y.segment<2>(L.D.at(i)) = D_.cells[i];
        y.segment<2>(L.Uold.at(i)) = Uhist_.old[i];
        y.segment<2>(L.UoldOld.at(i)) = Uhist_.oldOld[i];
    }
    for (int b = 0; b < L.PhiB.count; ++b) {
        y[L.PhiB.at(b)] = PhiB_[b];
        y[L.phiB.at(b)] = phiB_[b];
    }
}

void VelocityPressureSolver::unpackHistory(const CoupledLayout& layout) {
    const CoupledLayout L = layout;  // a local copy: no store through the fields can alias it
    const Eigen::VectorXd& y = coupledY_;
    for (int k = 0; k < L.DstarF.count; ++k) DstarNextF_[k] = y.segment<2>(L.DstarF.at(k));
    for (int i = 0; i < L.D.count; ++i) {
        D_.cells[i] = y.segment<2>(L.D.at(i));
        Uhist_.old[i] = y.segment<2>(L.Uold.at(i));
        Uhist_.oldOld[i] = y.segment<2>(L.UoldOld.at(i));
    }
    for (int b = 0; b < L.PhiB.count; ++b) {
        PhiB_[b] = y[L.PhiB.at(b)];
        phiB_[b] = y[L.phiB.at(b)];
    }
}

// Steps whose fields nobody reads, at once with the coupled step's power
// (constant step only: after the start, without a time-dependent load).
void VelocityPressureSolver::advanceMany(long steps) {
    if (!coupled_.canPropagate(controls_.strategy, bodyForce_ || loadsVary() || convection_.active(), time_))
        return Formulation::advanceMany(steps);
    const CoupledLayout L = coupledLayout(true);
    packHistory(L);
    coupled_[2].advanceMany(coupledY_, steps);
    unpackHistory(L);
    U_.cells = Uhist_.old;  // p and the boundary values follow at the next advance()
    time_ += steps * scheme_.dt;
    stale_ = true;
}

}  // namespace unifsi
