#include "displacement_solver.hpp"
#include <cmath>

namespace unifsi {

DisplacementSolver::DisplacementSolver(const Mesh& mesh, const Elasticity& mat, DisplacementBCs bcs,
                                       TimeScheme scheme, SolverControls controls, BodyForce bodyForce)
    : mesh_(mesh), mat_(mat), bcs_(std::move(bcs)), scheme_(scheme), controls_(controls),
      bodyForce_(std::move(bodyForce)) {
    const int n = mesh.nCells(), nb = mesh.nBoundaryFaces();
    D_.cells.assign(n, Vec2::Zero());
    D_.boundary.assign(nb, Vec2::Zero());
    gradD_.assign(n, Tensor2::Zero());
    gradDb_.assign(nb, Tensor2::Zero());
    Dhist_.old = Dhist_.oldOld = D_.cells;  // at rest before t = 0
    Vhist_.old = Vhist_.oldOld = D_.cells;
    f_.assign(n, Vec2::Zero());
    updateBodyForce();
    implicitStiffness_.assign(mesh.nFaces(), 2.0 * mat.mu() + mat.lambda());
    solvers_.clear();
    for (int c = 0; c < 2; ++c) solvers_.emplace_back(controls.linear);
    updateGradientAndBoundary();
}

// grad(D) from the current boundary values, then the boundary values and
// boundary gradients from the conditions (lagged by one outer iteration).
void DisplacementSolver::updateGradientAndBoundary() {
    gradD_ = fvc::grad(mesh_, D_);
    for (int f = mesh_.nInternalFaces(); f < mesh_.nFaces(); ++f) {
        int b = f - mesh_.nInternalFaces(), P = mesh_.owner[f];
        const auto& bc = *bcs_[static_cast<int>(mesh_.sideOfFace(f))];
        bc.evaluate(FaceGeometry::of(mesh_, f), D_.cells[P], gradD_[P], mat_, D_.boundary[b], gradDb_[b]);
    }
}

// div(sigma - (2mu+lambda) grad D): on each face
//   [mu G^T + lambda tr(G) I - (mu+lambda) G] S,
// with G interpolated to internal faces and the boundary gradient on the
// boundary (where a traction condition makes the total face force t|S|).
std::vector<Vec2> DisplacementSolver::divSigmaExplicit() const {
    const double mu = mat_.mu(), lambda = mat_.lambda();
    const std::vector<Tensor2> Gf = fvc::interpolate<Vec2>(mesh_, gradD_, gradDb_);
    std::vector<Vec2> flux(mesh_.nFaces());
    for (int f = 0; f < mesh_.nFaces(); ++f) {
        const Tensor2& G = Gf[f];
        flux[f] = (mu * G.transpose() + lambda * G.trace() * Tensor2::Identity() - (mu + lambda) * G) * mesh_.Sf[f];
    }
    return fvc::div(mesh_, flux);
}

FvMatrix<Vec2> DisplacementSolver::stiffness() const {
    BoundaryCoeffs<Vec2> bc;
    bc.internal.resize(mesh_.nBoundaryFaces());
    bc.boundary.resize(mesh_.nBoundaryFaces());
    for (int f = mesh_.nInternalFaces(); f < mesh_.nFaces(); ++f) {
        int b = f - mesh_.nInternalFaces(), P = mesh_.owner[f];
        bcs_[static_cast<int>(mesh_.sideOfFace(f))]->snGrad(FaceGeometry::of(mesh_, f), D_.cells[P], gradD_[P],
                                                             D_.boundary[b], gradDb_[b], bc.internal[b],
                                                             bc.boundary[b]);
    }
    return fvm::laplacian(mesh_, implicitStiffness_, gradD_, bc) + divSigmaExplicit() + f_;
}

StepInfo DisplacementSolver::iterate(bool transient, int maxOuter) {
    StepInfo info;
    for (info.outer = 1; info.outer <= maxOuter; ++info.outer) {
        FvMatrix<Vec2> DEqn = transient ? (fvm::d2dt2(mesh_, mat_.rho, scheme_, Dhist_, Vhist_) == stiffness())
                                        : (FvMatrix<Vec2>(mesh_) == stiffness());
        info.residual = DEqn.solve(D_.cells, solvers_);
        if (!std::isfinite(info.residual))
            throw DivergenceError("displacement formulation: the residual is not finite at t = " +
                                  std::to_string(time_) + " s");
        updateGradientAndBoundary();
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

StepInfo DisplacementSolver::solveSteady() { return iterate(false, controls_.maxOuter); }

Vec2 DisplacementSolver::displacementAt(int cell, const Vec2& x) const {
    return D_.cells[cell] + gradD_[cell] * (x - mesh_.C[cell]);
}

std::vector<Tensor2> DisplacementSolver::stress() const {
    std::vector<Tensor2> s(mesh_.nCells());
    for (int i = 0; i < mesh_.nCells(); ++i) s[i] = mat_.stress(gradD_[i]);
    return s;
}

}  // namespace unifsi
