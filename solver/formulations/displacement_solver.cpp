#include "formulations/displacement_solver.hpp"
#include <cmath>

namespace unifsi {


DisplacementSolver::DisplacementSolver(const Mesh& mesh, const Materials& mat, DisplacementBCs bcs,
                                       TimeScheme scheme, SolverControls controls, BodyForce bodyForce)
    : mesh_(mesh), mat_(mat), rho_(mat.perCell([](const Elasticity& e) { return e.rho; })), bcs_(std::move(bcs)),
      scheme_(scheme), controls_(controls), bodyForce_(std::move(bodyForce)),
      divSigma_(mesh, mat.laws(false), mat.ofCell, bcs_), inertia_(mesh), divSigmaEqn_(mesh), DEqn_(mesh) {
    const int n = mesh.nCells(), nb = mesh.nBoundaryFaces();
    D_.cells.assign(n, Vec2::Zero());
    D_.boundary.assign(nb, Vec2::Zero());
    Dhist_.old = Dhist_.oldOld = D_.cells;  // at rest before t = 0
    Vhist_.old = Vhist_.oldOld = D_.cells;
    f_.assign(n, Vec2::Zero());
    updateBodyForce();
    solvers_.clear();
    for (int c = 0; c < 2; ++c) solvers_.emplace_back(controls.linear);
    divSigma_.correctBoundary(D_);
}

// The inertia term rho d2D/dt2 into inertia_, once per step: it depends on the
// history only, not on the outer loop's iterate (zero for the static solve).
// The matrices' coefficients depend on the scheme's coefficient (and whether
// inertia enters) besides the mesh and the material: assembled whole once for
// them, later steps and loops recompute the sources alone.  Returns which of
// the two this step's loops assemble.
Assemble DisplacementSolver::assembleInertia(bool transient) {
    const SecondDerivative k = SecondDerivative::of(scheme_);
    const AssemblyKey key{transient ? scheme_.dt : 0.0, transient ? k.accelCoeff * k.rateCoeff : 0.0, transient};
    const Assemble what = key == assembledFor_ ? Assemble::sourcesOnly : Assemble::whole;
    assembledFor_ = key;
    if (transient) fvm::d2dt2(mesh_, rho_, scheme_, Dhist_, Vhist_, inertia_, what);
    else inertia_.clear(what);
    return what;
}

// rho d2D/dt2 = div(sigma(D)) + f into DEqn_, for the boundary values and
// gradients of the last correctBoundary and the inertia_ of this step.
void DisplacementSolver::assembleEquation(Assemble what) {
    divSigma_.divSigma(D_, divSigmaEqn_, what);
    divSigmaEqn_ += f_;
    DEqn_.assign(inertia_, what);
    DEqn_.add(divSigmaEqn_, -1.0, what);
}

StepInfo DisplacementSolver::iterate(bool transient, int maxOuter) {
    if (controls_.strategy == Strategy::coupled) return solveCoupled(transient);
    StepInfo info;
    const Assemble what = assembleInertia(transient);
    for (info.outer = 1; info.outer <= maxOuter; ++info.outer) {
        assembleEquation(what);
        info.residual = DEqn_.solve(D_.cells, solvers_);
        if (!std::isfinite(info.residual))
            throw DivergenceError("displacement formulation: the residual is not finite at t = " +
                                  std::to_string(time_) + " s");
        divSigma_.correctBoundary(D_);
        if (info.residual < controls_.tolerance) {
            info.converged = true;
            break;
        }
    }
    info.outer = std::min(info.outer, maxOuter);
    for (const Vec2& d : D_.cells)
        if (!std::isfinite(d.x()) || !std::isfinite(d.y()))
            throw DivergenceError("displacement formulation: the displacement is not finite at t = " +
                                  std::to_string(time_) + " s");
    return info;
}

double DisplacementSolver::fundamentalFrequency() {
    const int n = mesh_.nCells();
    const VectorField D0 = D_;
    CoupledStep& statics = coupled_.at(0, mesh_, [&] { return affineStep(false); }, controls_.coupledSolve, false);
    D_ = D0;  // the probes disturbed it
    // Start from a smooth transverse shape; the boundary unknowns carry no mass.
    const int nx = statics.unknowns();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(nx), b(nx), z;
    const VectorBlock cells = coupledLayout(false).D;
    for (int i = 0; i < n; ++i) x[cells.at(i) + 1] = 1.0 + 1e-3 * (i % 7);
    double omega2 = 0, previous = -1;
    for (int it = 0; it < 200; ++it) {
        b.setZero();
        for (int i = 0; i < n; ++i) b.segment<2>(cells.at(i)) = rho_[i] * mesh_.V[i] * x.segment<2>(cells.at(i));
        statics.solveJacobian(b, z);
        // At convergence z = x / omega^2 on the cells.
        omega2 = x.segment(cells.offset, cells.size()).norm() / z.segment(cells.offset, cells.size()).norm();
        x = z / z.segment(cells.offset, cells.size()).norm();
        if (it > 3 && std::abs(omega2 - previous) < 1e-13 * omega2) break;
        previous = omega2;
    }
    if (!(omega2 > 0) || !std::isfinite(omega2))
        throw DivergenceError("displacement formulation: the fundamental mode did not converge");
    return std::sqrt(omega2) / (2 * M_PI);
}

void DisplacementSolver::prepareOutput() {
    if (!stale_) return;
    divSigma_.correctBoundary(D_);
    stale_ = false;
}

void DisplacementSolver::updateBodyForce() {
    if (bodyForce_)
        for (int i = 0; i < mesh_.nCells(); ++i) f_[i] = bodyForce_(i, time_);
}

StepInfo DisplacementSolver::advance() {
    scheme_.start = time_ == 0.0;
    time_ += scheme_.dt;
    for (auto& bc : bcs_) bc->setTime(time_);  // implicit: the loads at t^{n+1}
    updateBodyForce();  // implicit: the force at t^{n+1}
    if (controls_.strategy == Strategy::coupled) return solveCoupled(true);  // the history is its output
    StepInfo info = iterate(true, controls_.maxOuter);
    // dD/dt at t^{n+1}, with the same scheme as the second derivative.
    const SecondDerivative k = SecondDerivative::of(scheme_);
    std::vector<Vec2>& V = rate_;
    V.resize(mesh_.nCells());
    for (int i = 0; i < mesh_.nCells(); ++i)
        V[i] = k.rateCoeff * D_.cells[i] + SecondDerivative::rateExplicit(scheme_, Dhist_, Vhist_, i);
    Dhist_.push(D_.cells);
    Vhist_.push(V);
    return info;
}

// The static problem: the same segregated loop without inertia.  (Anderson
// acceleration, which the velocity-pressure static solve needs, stagnates
// on this loop: measured on the 40x10 beam, no convergence in 300 loops
// where the plain loop converges steadily in ~5000.)
StepInfo DisplacementSolver::solveSteady() { return iterate(false, controls_.maxOuter); }

// D^0 and V^0: the history the first step reads (its one-step start needs
// no older level).
void DisplacementSolver::setInitialState(const VectorField& D, const std::vector<Vec2>& V) {
    D_ = D;
    Dhist_.old = Dhist_.oldOld = D.cells;
    Vhist_.old = Vhist_.oldOld = V;
    historyInY_ = false;
    divSigma_.correctBoundary(D_);
    stale_ = false;
}

Vec2 DisplacementSolver::displacementAt(int cell, const Vec2& x) const {
    return D_.cells[cell] + gradD()[cell] * (x - mesh_.C[cell]);
}

std::vector<Tensor2> DisplacementSolver::stress() const {
    std::vector<Tensor2> s(mesh_.nCells());
    const std::vector<double> hoop = fvc::hoopStrain(mesh_, D_);
    for (int i = 0; i < mesh_.nCells(); ++i) s[i] = mat_.cell(i).hooke().stress(gradD()[i], hoop[i]);
    return s;
}

std::vector<double> DisplacementSolver::pressure() const {
    // p = -(sxx + syy + szz)/3 with szz of Hooke's law in the plane (axisymmetric: the hoop stress)
    std::vector<double> p(mesh_.nCells());
    const std::vector<double> hoop = fvc::hoopStrain(mesh_, D_);
    for (int i = 0; i < mesh_.nCells(); ++i) {
        const Hooke law = mat_.cell(i).hooke();
        const Tensor2 s = law.stress(gradD()[i], hoop[i]);
        const double szz = mesh_.axisymmetric() ? law.hoopStress(gradD()[i], hoop[i]) : mat_.cell(i).outOfPlaneStress(s);
        p[i] = -(s.trace() + szz) / 3.0;
    }
    return p;
}

}  // namespace unifsi
