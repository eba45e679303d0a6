#include "displacement_solver.hpp"
#include <cmath>

namespace unifsi {

DisplacementSolver::DisplacementSolver(const Mesh& mesh, const Elasticity& mat, DisplacementBCs bcs,
                                       TimeScheme scheme, SolverControls controls, BodyForce bodyForce)
    : mesh_(mesh), mat_(mat), bcs_(std::move(bcs)), scheme_(scheme), controls_(controls),
      bodyForce_(std::move(bodyForce)), divSigma_(mesh, mat.hooke(), bcs_) {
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

StepInfo DisplacementSolver::iterate(bool transient, int maxOuter) {
    StepInfo info;
    for (info.outer = 1; info.outer <= maxOuter; ++info.outer) {
        // rho d2D/dt2 = div(sigma(D)) + f
        FvMatrix<Vec2> DEqn = transient ? (fvm::d2dt2(mesh_, mat_.rho, scheme_, Dhist_, Vhist_) == divSigma_.divSigma(D_) + f_)
                                        : (FvMatrix<Vec2>(mesh_) == divSigma_.divSigma(D_) + f_);
        info.residual = DEqn.solve(D_.cells, solvers_);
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

void DisplacementSolver::updateBodyForce() {
    if (bodyForce_)
        for (int i = 0; i < mesh_.nCells(); ++i) f_[i] = bodyForce_(mesh_.C[i], time_);
}

StepInfo DisplacementSolver::advance() {
    scheme_.start = time_ == 0.0;
    time_ += scheme_.dt;
    updateBodyForce();  // implicit: the force at t^{n+1}
    StepInfo info = iterate(true, controls_.maxOuter);
    // dD/dt at t^{n+1}, with the same scheme as the second derivative.
    const SecondDerivative k = SecondDerivative::of(scheme_);
    std::vector<Vec2> V(mesh_.nCells());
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

Vec2 DisplacementSolver::displacementAt(int cell, const Vec2& x) const {
    return D_.cells[cell] + gradD()[cell] * (x - mesh_.C[cell]);
}

std::vector<Tensor2> DisplacementSolver::stress() const {
    std::vector<Tensor2> s(mesh_.nCells());
    for (int i = 0; i < mesh_.nCells(); ++i) s[i] = mat_.stress(gradD()[i]);
    return s;
}

std::vector<double> DisplacementSolver::pressure() const {
    // Out of plane: plane strain sigma_zz = lambda tr(eps) = nu (sxx + syy); plane stress 0.
    std::vector<double> p(mesh_.nCells());
    std::vector<Tensor2> s = stress();
    for (int i = 0; i < mesh_.nCells(); ++i) {
        double tr = s[i].trace();
        double szz = mat_.plane == Plane::strain ? mat_.nu * tr : 0.0;
        p[i] = -(tr + szz) / 3.0;
    }
    return p;
}

}  // namespace unifsi
