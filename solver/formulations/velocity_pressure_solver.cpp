#include "formulations/velocity_pressure_solver.hpp"
#include <algorithm>
#include <limits>
#include "linalg/anderson.hpp"
#include <cmath>
#include <stdexcept>

namespace unifsi {




VelocityPressureSolver::VelocityPressureSolver(const Mesh& mesh, const Materials& mat, DisplacementBCs bcs,
                                               TimeScheme scheme, SolverControls controls, BodyForce bodyForce)
    : mesh_(mesh), mat_(mat), rho_(mat.perCell([](const Elasticity& e) { return e.rho; })), bcs_(std::move(bcs)),
      scheme_(scheme), controls_(controls), bodyForce_(std::move(bodyForce)),
      devSigma_(mesh, mat.laws(true), mat.ofCell, bcs_),
      convection_(mesh, mat), convEqn_(mesh),
      psi_(mat.perCell([](const Elasticity& e) { return e.compressibility(); })),
      divDevEqn_(mesh), ddtU_(mesh), UEqn_(mesh), UEqnP_(mesh), pEqn_(mesh), lapP_(mesh) {
    const int n = mesh.nCells(), nb = mesh.nBoundaryFaces(), nf = mesh.nFaces();
    D_.cells.assign(n, Vec2::Zero());
    D_.boundary.assign(nb, Vec2::Zero());
    U_ = D_;
    Dstar_ = D_;
    p_.cells.assign(n, 0.0);
    p_.boundary.assign(nb, 0.0);
    Uhist_.old = Uhist_.oldOld = U_.cells;
    PhiStar_.assign(nf, 0.0);
    PhiB_.assign(nb, 0.0);
    PhiStarB_ = phiB_ = PhiB_;
    neighbours_.resize(n);
    for (int f = 0; f < mesh.nInternalFaces(); ++f) {
        neighbours_[mesh.owner[f]].push_back(mesh.neighbour[f]);
        neighbours_[mesh.neighbour[f]].push_back(mesh.owner[f]);
    }
    // The least-squares matrices sum w d d^T of cellGradient, factorised once
    lsq_.resize(n);
    for (int P = 0; P < n; ++P) {
        Tensor2 A = Tensor2::Zero();
        for (int N : neighbours_[P]) {
            Vec2 d = mesh.C[N] - mesh.C[P];
            double w = 1.0 / d.squaredNorm();
            A += w * d * d.transpose();
        }
        const Eigen::LDLT<Tensor2> ldlt(A);
        lsq_[P] = {ldlt.transpositionsP().indices()[0] == 1, ldlt.matrixL()(1, 0), ldlt.vectorD()[0], ldlt.vectorD()[1]};
    }
    faceKind_.resize(nb);
    for (int b = 0; b < nb; ++b) {
        const auto& bc = *bcs_[static_cast<int>(mesh.sideOfFace(mesh.nInternalFaces() + b))];
        faceKind_[b] = bc.givesTraction() ? FaceKind::traction : FaceKind::givenFlux;
    }
    // d(D_b . S)/d(p_b) of each traction condition: it is affine in p_b (the
    // difference of two evaluations at zero displacement and gradient).
    compliance_.assign(nb, 0.0);
    pOfDb_.assign(nb, 0.0);
    for (int b = 0; b < nb; ++b) {
        if (faceKind_[b] != FaceKind::traction) continue;
        const int f = mesh.nInternalFaces() + b, P = mesh.owner[f];
        const auto& bc = *bcs_[static_cast<int>(mesh.sideOfFace(f))];
        Vec2 D1, D0;
        Tensor2 G;
        bc.evaluate(FaceGeometry::of(mesh, f), Vec2::Zero(), Tensor2::Zero(), devSigma_.law(P), 1.0, D1, G);
        bc.evaluate(FaceGeometry::of(mesh, f), Vec2::Zero(), Tensor2::Zero(), devSigma_.law(P), 0.0, D0, G);
        compliance_[b] = (D1 - D0).dot(mesh.Sf[f]);
    }
    // (Over the media on the grid; an incompressible one has no modulus to scale its pressure: no limit.)
    for (size_t k = 0; k < mat.list.size(); ++k) {
        if (std::find(mat.ofCell.begin(), mat.ofCell.end(), static_cast<int>(k)) == mat.ofCell.end()) continue;
        const Elasticity& e = mat.list[k];
        pressureLimit_ = std::max({pressureLimit_, 1e3 * e.E, 1e3 * e.pressureModulus()});
    }
    f_.assign(n, Vec2::Zero());
    pTraction_.assign(nb, 0.0);
    pSnGrad_.assign(nb, 0.0);
    for (int c = 0; c < 2; ++c) Usolvers_.emplace_back(controls.linear);
    pSolver_.emplace_back(controls.linear);
    // With psi = 0 and no face where p is given, the pressure equation fixes p
    // only up to a constant: its level is then pinned in cell 0.
    // (The cell-pressure closure fixes it too: D_b . S moves with p_P.)
    bool levelFixed = false;
    for (const auto& bc : bcs_)
        levelFixed = levelFixed || (bc->givesTraction() && controls.pressureBC != PressureBC::normalMomentum);
    const bool incompressible = std::all_of(psi_.begin(), psi_.end(), [](double x) { return x == 0.0; });
    pressureLevelFree_ = incompressible && !levelFixed;
    pJumps_.faces = &devSigma_.interfaces();
    pJumps_.owner.resize(devSigma_.interfaces().size());
    pJumps_.neighbour.resize(devSigma_.interfaces().size());
    // The paper's pressure conditions at the material interfaces too
    // (solver/README.md, "The interface's pressure conditions")
    const size_t nI = devSigma_.interfaces().size();
    if (nI && controls.interfacePressureBC == PressureBC::tractionBalance) {
        for (int f : devSigma_.interfaces())  // (scene.cpp refuses it first)
            if (psi_[mesh.owner[f]] == 0.0 && psi_[mesh.neighbour[f]] == 0.0)
                throw InputError("pressure_bc: \"traction-balance\" at an interface between two incompressible "
                                 "media leaves its face pressures undetermined (use \"cell-pressure\")");
        devSigma_.computeConstitutivePressures(mat.perLaw([](const Elasticity& e) { return e.compressibility(); }));
    }
    if (nI && controls.interfacePressureBC != PressureBC::cellPressure) {
        pIf_ = pJumps_;
        ifCorrP_.assign(nI, 0.0);
        ifCorrN_.assign(nI, 0.0);
        devSigma_.setInterfacePressure(InterfacePressure::given, &pIf_);
    }
    // The partitioned coupling: the interfaces in their Dirichlet-Neumann form
    // (the fluid's equations see the solid through D_f alone; HookeOperator).
    if (nI && controls.partitioned.on) {
        std::vector<signed char> side(nI, 0);
        for (size_t k = 0; k < nI; ++k) {
            const int f = devSigma_.interfaces()[k];
            const bool fP = mat.isFluid(mesh.owner[f]), fN = mat.isFluid(mesh.neighbour[f]);
            side[k] = fP == fN ? 0 : fP ? 1 : -1;
        }
        devSigma_.setDirichletNeumann(side);
    }
    if (mat.anyViscous()) {
        for (int k = 0; k < 4; ++k) rateBcs_[k] = bcs_[k]->rateCondition();
        viscous_ = std::make_unique<HookeOperator>(mesh, mat.viscousLaws(), mat.ofCell, rateBcs_);
        rate_ = {viscous_.get(), &U_.cells, &DstarF_, 0.0};
        DstarF_.assign(devSigma_.interfaces().size(), Vec2::Zero());
        DstarNextF_ = UfNow_ = DstarF_;
        viscEqn_ = std::make_unique<FvMatrix<Vec2>>(mesh);
    }
}

// The viscous stress enters the transient steps (h = dt/2), not the static solve.
void VelocityPressureSolver::setRateActive(bool on) {
    on = on && viscous_;
    if (on == rateActive_ && (!on || rate_.h == half_)) return;
    rateActive_ = on;
    rate_.h = half_;
    devSigma_.setRate(on ? &rate_ : nullptr);
}

// D^{n+1} = D* + h U (Eq. 8, h = dt/2), and its boundary values from the
// conditions, the face pressure entering the traction target.
// With a viscous fluid, grad U first (with the interfaces' U_f of their current
// D_f), then the closure of both parts, whose U_f and viscous traction the
// operator on U takes.
void VelocityPressureSolver::updateD() {
    for (int i = 0; i < mesh_.nCells(); ++i) D_.cells[i] = Dstar_.cells[i] + half_ * U_.cells[i];
    if (rateActive_) {
        for (size_t k = 0; k < UfNow_.size(); ++k) UfNow_[k] = (devSigma_.interfaceD()[k] - DstarF_[k]) / half_;
        viscous_->setInterfaceValues(UfNow_, devSigma_.interfaceRateTraction());
        viscous_->correctBoundary(U_);
    }
    givenInterfacePressures();
    devSigma_.correctBoundary(D_, &p_.boundary, &p_.cells);
    if (rateActive_) viscous_->setInterfaceValues(devSigma_.interfaceVelocity(), devSigma_.interfaceRateTraction());
    if (controls_.pressureBC == PressureBC::cellPressure) pOfDb_ = p_.boundary;
}

// grad(p), Gauss, with each cell's own pressure on the material interfaces:
// the pressure jumps there, and its jump is part of the interface traction
// (HookeOperator), so that a pressure constant in each material has no
// gradient anywhere -- the Rhie-Chow smoothing then leaves it alone.
void VelocityPressureSolver::pressureGradient(std::vector<Vec2>& gradp) const {
    if (pJumps_.empty()) return fvc::grad(mesh_, p_, gradp);
    FaceValues<double>& j = pJumps_;  // work storage
    const bool corrected = interfaceGivenPressure();
    for (size_t k = 0; k < j.faces->size(); ++k) {
        const int f = (*j.faces)[k];
        j.owner[k] = p_.cells[mesh_.owner[f]] + (corrected ? ifCorrP_[k] : 0.0);
        j.neighbour[k] = p_.cells[mesh_.neighbour[f]] + (corrected ? ifCorrN_[k] : 0.0);
    }
    fvc::grad(mesh_, p_, gradp, j);
}

// The paper's conditions at the interfaces: the face pressures the closure takes, p_X + corr_X.
void VelocityPressureSolver::givenInterfacePressures() {
    if (!interfaceGivenPressure()) return;
    for (size_t k = 0; k < pIf_.faces->size(); ++k) {
        const int f = (*pIf_.faces)[k];
        pIf_.owner[k] = p_.cells[mesh_.owner[f]] + ifCorrP_[k];
        pIf_.neighbour[k] = p_.cells[mesh_.neighbour[f]] + ifCorrN_[k];
    }
}

// The corrections corr_X of the face pressures p_X + corr_X on each side X of
// an interface, from the last closure and momentum equation:
//  - normal momentum, corr_X = d_X n_X.(div dev(sigma) + f - rho dU/dt)_X, n_X the
//    normal out of X (as on a traction face);
//  - traction balance, corr_X = p_c,X - p_X, p_c the constitutive face pressure of
//    the closure (HookeOperator).  Converged, the face pressure is p_c; the cell
//    part stays implicit (D_f moves with p_X through the compliance): p_c itself,
//    a stiffness K on the lagged D_f - D_X, made the static loop diverge at once.
void VelocityPressureSolver::interfacePressureCorrections(const std::vector<Vec2>& dUdt) {
    if (!interfaceGivenPressure()) return;
    for (size_t k = 0; k < pIf_.faces->size(); ++k) {
        const int f = (*pIf_.faces)[k], P = mesh_.owner[f], N = mesh_.neighbour[f];
        if (controls_.interfacePressureBC == PressureBC::tractionBalance) {
            ifCorrP_[k] = devSigma_.constitutivePressures().owner[k] - p_.cells[P];
            ifCorrN_[k] = devSigma_.constitutivePressures().neighbour[k] - p_.cells[N];
            continue;
        }
        const Vec2 n = mesh_.Sf[f] / mesh_.magSf[f];
        const double dP = (mesh_.Cf[f] - mesh_.C[P]).dot(n), dN = (mesh_.C[N] - mesh_.Cf[f]).dot(n);
        ifCorrP_[k] = dP * n.dot(divDev_[P] + f_[P] - rho_[P] * dUdt[P]);
        ifCorrN_[k] = -dN * n.dot(divDev_[N] + f_[N] - rho_[N] * dUdt[N]);
    }
}

// Boundary values of p for the Gauss gradient: given on traction faces; on
// fixed and symmetry faces, where the flux is prescribed and p needs no
// condition, the owner's value.  Not a linear extrapolation: that breaks the
// summation by parts between the pressure gradient of the momentum equation
// and the divergence of the continuity equation (which does not see p_b
// there), and the step map then has growing modes at small dt -- measured
// spectral radius 1.00017 per step on a 20x5 all-fixed box at dt = 1e-5 s,
// 1.0000053 on the cantilever with traction balance at 1e-6 s; with the
// owner's value both are 1 (the marginal trapezoidal mode).
void VelocityPressureSolver::updateBoundaryPressure() {
    for (int f = mesh_.nInternalFaces(); f < mesh_.nFaces(); ++f) {
        int b = f - mesh_.nInternalFaces(), P = mesh_.owner[f];
        if (faceKind_[b] != FaceKind::traction || controls_.pressureBC == PressureBC::cellPressure) p_.boundary[b] = p_.cells[P];
        else if (controls_.pressureBC == PressureBC::tractionBalance) p_.boundary[b] = pTraction_[b];
        else p_.boundary[b] = p_.cells[P] + FaceGeometry::of(mesh_, f).dn * pSnGrad_[b];
    }
}

// The pressure equation's boundary conditions (BoundaryCoeffs of its
// Laplacian) and the boundary displacement fluxes where they are prescribed.
void VelocityPressureSolver::pressureBoundaryConditions(const std::vector<Vec2>& HbyA, const std::vector<Vec2>& dUdt,
                                                        BoundaryCoeffs<double>& bc, std::vector<double>& flux) {
    const int nb = mesh_.nBoundaryFaces();
    bc.internal.assign(nb, 0.0);
    bc.boundary.assign(nb, 0.0);
    const std::vector<Vec2>& divDev = divDev_;  // of the last momentumEquation (D unchanged since)
    for (int f = mesh_.nInternalFaces(); f < mesh_.nFaces(); ++f) {
        int b = f - mesh_.nInternalFaces(), P = mesh_.owner[f];
        const Elasticity& mat = mat_.cell(P);
        const double mu = mat.mu(), a = mat.devTraceCoefficient(), lambda = mat.lambda();
        // (lambda + a)/(lambda + 2mu): 1 in the incompressible limit
        const double ratio = std::isinf(lambda) ? 1.0 : (lambda + a) / (lambda + 2 * mu);
        const auto& cond = *bcs_[static_cast<int>(mesh_.sideOfFace(f))];
        if (faceKind_[b] != FaceKind::traction) {
            // Prescribed displacement: the flux is known and p needs no condition.
            flux[f] = cond.displacementFlux(D_.boundary[b], mesh_.Sf[f]);
            continue;
        }
        if (controls_.pressureBC == PressureBC::cellPressure) {
            // D_b . S of the traction condition closed with p_P (no Rhie-Chow
            // part: p needs no condition here).  D_b moves with p_P by the
            // compliance c: that part is implicit (pressureEquation), its lagged
            // share returned here, so that at convergence the flux is D_b . S.
            // (Lagged, the loop p_P -> D_b -> div D -> p_P has a gain of about
            // K/(2mu - a) > 1.)
            flux[f] = D_.boundary[b].dot(mesh_.Sf[f]) - compliance_[b] * pOfDb_[b];
            continue;
        }
        FaceGeometry g = FaceGeometry::of(mesh_, f);
        // The displacement flux through a traction face; the -h rAU_P snGrad(p)|S|
        // part of its Rhie-Chow smoothing is in the Laplacian's coefficients.
        if (controls_.pressureBC == PressureBC::tractionBalance) {
            // The boundary displacement of the momentum condition (lagged), and
            // h (HbyA_P - U_P) . S, which is h rAU_P grad(p)_P . S at convergence.
            flux[f] = D_.boundary[b].dot(mesh_.Sf[f]) + half_ * (HbyA[P] - U_.cells[P]).dot(mesh_.Sf[f]);
        } else {
            // With p_b not given, D_b of the momentum condition cannot enter: it
            // grows with p_b (dev(sigma) n = t + p_b n), p_P falls with it through
            // continuity, and that loop has a gain of about K/(2mu - a) > 1
            // (measured: divergence within 20 steps; still within 60 with D_b at
            // half weight).  The boundary displacement flux is instead integrated
            // in time from the owner's velocity, extrapolated to the face with a
            // least-squares gradient of the cell velocities (exact for linear fields):
            //   Phi_b = Phi*_b + h ((HbyA_P + G_U d) . S - rAU_P snGrad(p)|S|)
            flux[f] = PhiStarB_[b] + half_ * (HbyA[P] + cellGradient(U_.cells, P) * g.d).dot(mesh_.Sf[f]);
        }
        if (controls_.pressureBC == PressureBC::normalMomentum) {
            // n . (div dev(sigma) + f - rho dU/dt), from the boundary cell
            pSnGrad_[b] = g.n.dot(divDev[P] + f_[P] - rho_[P] * dUdt[P]);
            bc.boundary[b] = pSnGrad_[b];
        } else {
            // p = n.dev(sigma).n - t.n with the gradient that satisfies sigma n = t:
            // its normal strain follows from the tangential one, tr(G_t), and
            // p = -K tr(G) = -(lambda + a)/(lambda + 2mu) (t.n + 2 mu tr(G_t))
            // (axisymmetric: the hoop strain D_r/r joins tr(G_t)).
            const Tensor2 Gt = devSigma_.grad()[P] * (Tensor2::Identity() - g.n * g.n.transpose());
            const double hoop = g.hoop(D_.boundary[b]);
            pTraction_[b] = -ratio * (cond.traction(g, D_.boundary[b]).dot(g.n) + 2 * mu * (Gt.trace() + hoop));
            bc.internal[b] = -1.0 / g.dn;
            bc.boundary[b] = pTraction_[b] / g.dn;
        }
    }
}

// Momentum (Eq. 12) as an equation in U, for D = D* + h U with the boundary
// values of the last updateD():  rho dU/dt = div(dev sigma(D* + h U)) + f - grad p
// (grad p added by the caller).
void VelocityPressureSolver::momentumEquation(bool inertia, Assemble what, FvMatrix<Vec2>& UEqn) {
    devSigma_.divSigma(D_, divDevEqn_, what);
    // Its value at D, for the normal-momentum pressure condition of the same loop
    if (normalMomentumAnywhere()) divDevEqn_.value(D_.cells, divDev_);
    divDevEqn_.substitute(Dstar_.cells, half_, UEqn, what);
    if (rateActive_ && inertia) {  // + div(2 eta dev(sym grad U)), implicit in U
        viscous_->divSigma(U_, *viscEqn_, what);
        if (normalMomentumAnywhere()) {
            viscEqn_->value(U_.cells, divVisc_);
            for (size_t i = 0; i < divVisc_.size(); ++i) divDev_[i] += divVisc_[i];
        }
        UEqn.add(*viscEqn_, 1.0, what);
    }
    UEqn += f_;
    UEqn.scale(-1.0, what);
    if (inertia) {
        fvm::ddt(mesh_, rho_, scheme_, Uhist_, ddtU_, what);
        UEqn.add(ddtU_, 1.0, what);
    }
    if (inertia && convection_.active()) {  // + rho U.grad(U), implicit in U (Eq. 2)
        convection_.assemble(U_, convEqn_, what);
        UEqn.add(convEqn_, 1.0, what);
        if (normalMomentumAnywhere()) {  // it belongs with rho dU/dt
            convEqn_.value(U_.cells, convValue_);
            for (size_t i = 0; i < convValue_.size(); ++i) divDev_[i] -= convValue_[i];
        }
    }
}

// The pressure equation for the current U and p (Eqs. 13-16), with the
// Rhie-Chow pieces it is made of left in w for the velocity correction:
//   psi p V + sum_f (Phi*_f + h phi_f) = 0,  phi_f = HbyA_f.S - rAU_f snGrad(p)|S|
// (phi: the Rhie-Chow face velocity flux; Phi* = D*_f . S; U = H/a - (V/a) grad p, Eq. 15).
void VelocityPressureSolver::pressureEquation(const FvMatrix<Vec2>& UEqn, bool inertia, const std::vector<Vec2>& gradp,
                                              Assemble what, PressureWork& w, FvMatrix<double>& pEqn) {
    const Mesh& m = mesh_;
    const int n = m.nCells();
    w.resize(m);
    UEqn.H(U_.cells, w.H);
    for (int i = 0; i < n; ++i) {
        w.HbyA[i] = w.H[i].cwiseQuotient(UEqn.diag[i]);
        w.rAU[i] = m.V[i] / (0.5 * (UEqn.diag[i].x() + UEqn.diag[i].y()));
        w.dUdt[i] = inertia ? Vec2(scheme_.c0() * U_.cells[i] + Uhist_.explicitPart(scheme_, i)) : Vec2::Zero();
    }
    for (int f = 0; f < m.nInternalFaces(); ++f)
        w.rAUf[f] = m.w[f] * w.rAU[m.owner[f]] + (1 - m.w[f]) * w.rAU[m.neighbour[f]];
    for (int f = m.nInternalFaces(); f < m.nFaces(); ++f) w.rAUf[f] = w.rAU[m.owner[f]];
    pressureBoundaryConditions(w.HbyA, w.dUdt, w.pbc, w.flux);
    interfacePressureCorrections(w.dUdt);
    for (int f = 0; f < m.nInternalFaces(); ++f) {
        Vec2 HbyAf = m.w[f] * w.HbyA[m.owner[f]] + (1 - m.w[f]) * w.HbyA[m.neighbour[f]];
        w.flux[f] = PhiStar_[f] + half_ * HbyAf.dot(m.Sf[f]);
    }
    // A material interface: the displacement flux of its one-sided closure,
    // D_f . S.  D_f moves with the pressure jump, -n.M^{-1}.n |S| (p_N - p_P):
    // that part is taken implicitly, as a Laplacian coefficient across the face
    // (lagged, the loop would diverge: its gain is about K/(2(2mu - a)) > 1,
    // 3.6 for nu = 0.45; measured: divergence within 60 steps).  Its explicit
    // share (the lagged jump, the non-orthogonal part the Laplacian adds)
    // returns in the flux, so that at convergence the flux is D_f . S.
    for (size_t k = 0; k < devSigma_.interfaces().size(); ++k) {
        const int f = devSigma_.interfaces()[k], P = m.owner[f], N = m.neighbour[f];
        const double c = devSigma_.interfaceCompliance()[k] * m.magSf[f];
        w.rAUf[f] = c / (half_ * m.compact[f]);
        w.flux[f] = devSigma_.interfaceD()[k].dot(m.Sf[f]) + c * devSigma_.interfacePressureJump(k);
        if (m.hasNonOrthogonalPart(f))
            w.flux[f] += half_ * w.rAUf[f] * (m.w[f] * gradp[P] + (1.0 - m.w[f]) * gradp[N]).dot(m.k[f]);
    }
    // psi p - h laplacian(rAU, p) + div(flux), assembled into kept storage
    fvm::Sp<double>(m, psi_, pEqn, what);
    fvm::laplacian(m, w.rAUf, gradp, w.pbc, lapP_, what);
    lapP_.scale(half_, what);
    pEqn.add(lapP_, -1.0, what);
    fvc::div(m, w.flux, divFlux_);
    pEqn += divFlux_;
    if (controls_.pressureBC == PressureBC::cellPressure && what == Assemble::whole)
        for (int b = 0; b < m.nBoundaryFaces(); ++b) pEqn.diag[m.owner[m.nInternalFaces() + b]] += compliance_[b];
    if (pressureLevelFree_ && what == Assemble::whole) pEqn.diag[0] += pEqn.diag[0];  // OpenFOAM's setReference: p = 0 in cell 0
}

// The velocity fluxes through normal-momentum traction faces, for the pressure
// just solved (Phi_b = Phi*_b + h phi_b at the end of the step).
void VelocityPressureSolver::updateBoundaryVelocityFlux(const PressureWork& w) {
    if (controls_.pressureBC != PressureBC::normalMomentum) return;
    for (int f = mesh_.nInternalFaces(); f < mesh_.nFaces(); ++f) {
        int b = f - mesh_.nInternalFaces();
        phiB_[b] = (w.flux[f] - PhiStarB_[b]) / half_ - w.rAUf[f] * mesh_.magSf[f] * w.pbc.boundary[b];
    }
}

// One pressure-velocity loop: the momentum predictor and the PISO pressure
// corrections.  Returns the normalised initial residual of the momentum equation.
// The matrices' coefficients depend on h, the scheme's coefficient and
// whether inertia enters (besides the mesh and the material): assembled whole
// at the first loop for them, later loops recompute the sources alone.
double VelocityPressureSolver::outerLoop(bool inertia) {
    const Mesh& m = mesh_;
    const AssemblyKey key{half_, inertia ? scheme_.c0() : 0.0, inertia};
    const Assemble what = key == assembledFor_ ? Assemble::sourcesOnly : Assemble::whole;
    std::vector<Vec2>& gradp = gradp_;
    updateD();
    pressureGradient(gradp);  // (after the closure: traction balance's face pressures are its)
    const FvMatrix<Vec2>& UEqn = UEqn_;
    momentumEquation(inertia, what, UEqn_);
    UEqnP_.assign(UEqn, what);  // with the pressure gradient (the matrices keep their storage)
    UEqnP_ += gradp;
    const double residual = UEqnP_.solve(U_.cells, Usolvers_);  // predictor
    if (!std::isfinite(residual))
        throw DivergenceError("velocity-pressure formulation: the momentum residual is not finite at t = " +
                              std::to_string(time_) + " s");
    for (int corr = 0; corr < controls_.piso.correctors; ++corr) {
        pressureEquation(UEqn, inertia, gradp, what, work_, pEqn_);
        pEqn_.solveOnly(p_.cells, pSolver_);
        updateBoundaryVelocityFlux(work_);
        updateBoundaryPressure();
        pressureGradient(gradp);
        for (int i = 0; i < m.nCells(); ++i)
            U_.cells[i] = work_.HbyA[i] - (m.V[i] * gradp[i]).cwiseQuotient(UEqn.diag[i]);
        // (D = D* + hU and its boundary values are refreshed at the next loop's
        // start, not here: refreshing them after each correction made the
        // traction-balance beam grow at 4 outer loops, +67% amplitude in 3 s.)
    }
    assembledFor_ = key;
    return residual;
}

void VelocityPressureSolver::prepareOutput() {
    if (!stale_) return;
    if (rateActive_) {
        viscous_->setInterfaceValues(devSigma_.interfaceVelocity(), devSigma_.interfaceRateTraction());
        viscous_->correctBoundary(U_);
    }
    givenInterfacePressures();
    devSigma_.correctBoundary(D_, &p_.boundary, &p_.cells);
    stale_ = false;
}

void VelocityPressureSolver::finishStep() {
    updateD();
    if (rateActive_)
        for (size_t k = 0; k < DstarF_.size(); ++k) DstarNextF_[k] = 2.0 * devSigma_.interfaceD()[k] - DstarF_[k];
    for (int b = 0; b < mesh_.nBoundaryFaces(); ++b) PhiB_[b] = PhiStarB_[b] + half_ * phiB_[b];
    for (const Vec2& d : D_.cells)
        if (!std::isfinite(d.x()) || !std::isfinite(d.y()))
            throw DivergenceError("velocity-pressure formulation: the displacement is not finite at t = " +
                                  std::to_string(time_) + " s");
    checkBounded("segregated");
}

void VelocityPressureSolver::checkBounded(const char* strategy) const {
    int worst = 0;
    for (int i = 0; i < mesh_.nCells(); ++i)
        if (std::abs(p_.cells[i]) > std::abs(p_.cells[worst])) worst = i;
    if (!(std::abs(p_.cells[worst]) > pressureLimit_)) return;
    throw DivergenceError(std::string("velocity-pressure formulation (") + strategy + "): the pressure reached " +
                          std::to_string(p_.cells[worst]) + " Pa at (" + std::to_string(mesh_.C[worst].x()) + ", " +
                          std::to_string(mesh_.C[worst].y()) + ") m at t = " + std::to_string(time_) +
                          " s, 1000 times the stiffest modulus: the run diverged");
}

// Least-squares gradient of a cell field at cell P from its cell neighbours
// only (no boundary values): sum (d d^T) G^T = sum d (phi_N - phi_P)^T.
Tensor2 VelocityPressureSolver::cellGradient(const std::vector<Vec2>& phi, int P) const {
    Tensor2 B = Tensor2::Zero();
    for (int N : neighbours_[P]) {
        Vec2 d = mesh_.C[N] - mesh_.C[P];
        double w = 1.0 / d.squaredNorm();
        B += w * d * (phi[N] - phi[P]).transpose();
    }
    return lsq_[P].solve(B).transpose();
}

// X <- A^{-1} X: P, L^{-1}, D^{-1} (a zero pivot gives a zero row: Eigen's
// pseudo-inverse), L^{-T}, P^T.
Tensor2 VelocityPressureSolver::Ldlt2::solve(Tensor2 X) const {
    if (swap) X.row(0).swap(X.row(1));
    for (int j = 0; j < 2; ++j) X(1, j) -= X(0, j) * l;
    const double tiny = std::numeric_limits<double>::min();
    for (int i = 0; i < 2; ++i) {
        const double d = i == 0 ? d0 : d1;
        for (int j = 0; j < 2; ++j) X(i, j) = std::abs(d) > tiny ? X(i, j) / d : 0.0;
    }
    for (int j = 0; j < 2; ++j) X(0, j) -= X(1, j) * l;
    if (swap) X.row(0).swap(X.row(1));
    return X;
}

// The displacement flux of D* through each internal face, D*_f . S, with D*_f
// the linear interpolate (boundary faces take D_b of the conditions).  Formed anew each step from D* rather than accumulated
// from the Rhie-Chow fluxes: their pressure-smoothing part is not a
// displacement, and summed over steps it would drift the solid pressure away
// from -K div(D) (it does not vanish at rest when p is curved).
void VelocityPressureSolver::updateDisplacementFluxStar() {
    for (int f = 0; f < mesh_.nInternalFaces(); ++f) {
        Vec2 Df = mesh_.w[f] * Dstar_.cells[mesh_.owner[f]] + (1 - mesh_.w[f]) * Dstar_.cells[mesh_.neighbour[f]];
        PhiStar_[f] = Df.dot(mesh_.Sf[f]);
    }
}

StepInfo VelocityPressureSolver::iterate(bool inertia, double tolerance, int maxOuter) {
    StepInfo info;
    for (info.outer = 1; info.outer <= maxOuter; ++info.outer) {
        info.residual = outerLoop(inertia);
        if (tolerance > 0 && info.residual < tolerance) {
            info.converged = true;
            break;
        }
    }
    info.outer = std::min(info.outer, maxOuter);
    // A fixed number of loops, as the paper: judged by the last loop's residual.
    if (tolerance <= 0) info.converged = info.residual <= controls_.piso.residualLimit;
    finishStep();
    return info;
}

StepInfo VelocityPressureSolver::advance() {
    scheme_.start = time_ == 0.0;
    time_ += scheme_.dt;
    for (auto& bc : bcs_) bc->setTime(time_);  // implicit: the loads at t^{n+1}
    if (viscous_)
        for (auto& bc : rateBcs_) bc->setTime(time_);
    if (bodyForce_)
        for (int i = 0; i < mesh_.nCells(); ++i) f_[i] = bodyForce_(i, time_);
    half_ = 0.5 * scheme_.dt;
    setRateActive(true);
    if (rateActive_) DstarF_ = DstarNextF_;
    // D* = D^n + h U^n
    for (int i = 0; i < mesh_.nCells(); ++i) Dstar_.cells[i] = D_.cells[i] + half_ * U_.cells[i];
    for (int b = 0; b < mesh_.nBoundaryFaces(); ++b) PhiStarB_[b] = PhiB_[b] + half_ * phiB_[b];
    if (convection_.active()) {  // the step's fluxes, from U^n (and U^{n-1}): new coefficients
        convection_.startStep(U_, scheme_.start);
        assembledFor_ = AssemblyKey();
    }
    if (controls_.strategy == Strategy::coupled) return solveCoupled(true);  // the history is its output
    updateDisplacementFluxStar();
    StepInfo info = iterate(true, controls_.piso.tolerance, controls_.piso.outer);
    Uhist_.push(U_.cells);
    return info;
}

StepInfo VelocityPressureSolver::solveSteady() {
    // Without inertia, D = D^n + U (h = 1) and U is the displacement increment.
    if (bodyForce_)
        for (int i = 0; i < mesh_.nCells(); ++i) f_[i] = bodyForce_(i, time_);
    half_ = 1.0;
    setRateActive(false);
    Dstar_ = D_;
    PhiStarB_ = PhiB_;
    std::fill(phiB_.begin(), phiB_.end(), 0.0);
    updateDisplacementFluxStar();
    std::fill(U_.cells.begin(), U_.cells.end(), Vec2::Zero());
    if (controls_.strategy == Strategy::coupled) {
        StepInfo info = solveCoupled(false);
        prepareOutput();
        finishSteady();
        return info;
    }
    // The loop's state: the coupled step's unknowns without inertia (U and p
    // in the cells, p and D on the boundary (lagged), ...: coupledLayout),
    // scaled to strains so that the least squares weigh them alike.
    const CoupledLayout L = coupledLayout(false);
    const double Uscale = 1.0 / std::sqrt(mesh_.A[0]), pscale = 1.0 / mat_.maxE();
    std::vector<Vec2>& Df = devSigma_.interfaceD();
    auto pack = [&] {
        Eigen::VectorXd x(L.xSize);
        for (int i = 0; i < L.U.count; ++i) {
            x[L.U.at(i)] = U_.cells[i].x() * Uscale;
            x[L.U.at(i) + 1] = U_.cells[i].y() * Uscale;
            x[L.p.at(i)] = p_.cells[i] * pscale;
        }
        for (int b = 0; b < L.pb.count; ++b) {
            x[L.pb.at(b)] = p_.boundary[b] * pscale;
            x[L.Db.at(b)] = D_.boundary[b].x() * Uscale;
            x[L.Db.at(b) + 1] = D_.boundary[b].y() * Uscale;
        }
        for (int k = 0; k < L.Df.count; ++k) x.segment<2>(L.Df.at(k)) = Df[k] * Uscale;
        for (int k = 0; k < L.ifCorr.count; ++k) {
            x[L.ifCorr.at(k)] = ifCorrP_[k] * pscale;
            x[L.ifCorr.at(k) + 1] = ifCorrN_[k] * pscale;
        }
        return x;
    };
    auto unpack = [&](const Eigen::VectorXd& x) {
        for (int i = 0; i < L.U.count; ++i) {
            U_.cells[i] = Vec2(x[L.U.at(i)], x[L.U.at(i) + 1]) / Uscale;
            p_.cells[i] = x[L.p.at(i)] / pscale;
        }
        for (int b = 0; b < L.pb.count; ++b) {
            p_.boundary[b] = x[L.pb.at(b)] / pscale;
            D_.boundary[b] = Vec2(x[L.Db.at(b)], x[L.Db.at(b) + 1]) / Uscale;
        }
        for (int k = 0; k < L.Df.count; ++k) Df[k] = x.segment<2>(L.Df.at(k)) / Uscale;
        for (int k = 0; k < L.ifCorr.count; ++k) {
            ifCorrP_[k] = x[L.ifCorr.at(k)] / pscale;
            ifCorrN_[k] = x[L.ifCorr.at(k) + 1] / pscale;
        }
    };
    AndersonAccelerator anderson(50);
    StepInfo info;
    for (info.outer = 1; info.outer <= controls_.maxOuter; ++info.outer) {
        Eigen::VectorXd x = pack();
        outerLoop(false);
        Eigen::VectorXd g = pack();
        // The fixed-point residual: what one more loop would change.
        info.residual = (g - x).norm() / std::max(g.norm(), 1e-300);
        if (info.residual < controls_.tolerance) {
            info.converged = true;
            break;
        }
        unpack(anderson.next(x, g));
    }
    info.outer = std::min(info.outer, controls_.maxOuter);
    finishStep();
    finishSteady();
    return info;
}

void VelocityPressureSolver::finishSteady() {
    if (viscous_) DstarNextF_ = devSigma_.interfaceD();  // at rest: U_f = 0
    for (int b = 0; b < mesh_.nBoundaryFaces(); ++b) PhiB_[b] = PhiStarB_[b] + half_ * phiB_[b];
    Dstar_ = D_;  // the next transient step starts from rest in this state
    std::fill(U_.cells.begin(), U_.cells.end(), Vec2::Zero());
    std::fill(phiB_.begin(), phiB_.end(), 0.0);
}

Vec2 VelocityPressureSolver::displacementAt(int cell, const Vec2& x) const {
    return D_.cells[cell] + gradD()[cell] * (x - mesh_.C[cell]);
}

std::vector<Tensor2> VelocityPressureSolver::stress() const {
    std::vector<Tensor2> s(mesh_.nCells());
    const std::vector<double> hoop = fvc::hoopStrain(mesh_, D_);
    for (int i = 0; i < mesh_.nCells(); ++i)
        s[i] = devSigma_.law(i).stress(gradD()[i], hoop[i]) - p_.cells[i] * Tensor2::Identity();
    if (rateActive_) {  // + the viscous stress
        const std::vector<double> hoopRate = fvc::hoopStrain(mesh_, U_);
        for (int i = 0; i < mesh_.nCells(); ++i) s[i] += viscous_->law(i).stress(viscous_->grad()[i], hoopRate[i]);
    }
    return s;
}

std::vector<double> VelocityPressureSolver::constitutivePressure() const {
    std::vector<double> p(mesh_.nCells());
    const std::vector<double> hoop = fvc::hoopStrain(mesh_, D_);
    for (int i = 0; i < mesh_.nCells(); ++i) p[i] = -mat_.cell(i).pressureModulus() * (gradD()[i].trace() + hoop[i]);
    return p;
}

}  // namespace unifsi
