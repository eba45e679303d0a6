#include "formulations/hooke_operator.hpp"
#include <Eigen/LU>
#include <algorithm>

namespace unifsi {

namespace {
// The normal distances from the face to the owner's and the neighbour's centre.
std::pair<double, double> sideDistances(const Mesh& m, int f) {
    const Vec2 n = m.Sf[f] / m.magSf[f];
    return {(m.Cf[f] - m.C[m.owner[f]]).dot(n), (m.C[m.neighbour[f]] - m.Cf[f]).dot(n)};
}
}  // namespace

HookeOperator::HookeOperator(const Mesh& mesh, std::vector<Hooke> laws, std::vector<int> lawOfCell,
                             const DisplacementBCs& bcs)
    : mesh_(mesh), laws_(std::move(laws)), lawOfCell_(std::move(lawOfCell)), bcs_(bcs),
      grad_(mesh.nCells(), Tensor2::Zero()), gradb_(mesh.nBoundaryFaces(), Tensor2::Zero()),
      stiffness_(mesh.nFaces()) {
    for (int f = 0; f < mesh.nFaces(); ++f) {
        const int P = mesh.owner[f];
        stiffness_[f] = law(P).implicitStiffness();
        if (f >= mesh.nInternalFaces() || lawOfCell_[P] == lawOfCell_[mesh.neighbour[f]]) continue;
        // A series of two half cells: flux = (phi_N - phi_P) / (d_P/G_P + d_N/G_N)
        const auto [dP, dN] = sideDistances(mesh, f);
        const double GP = law(P).implicitStiffness(), GN = law(mesh.neighbour[f]).implicitStiffness();
        stiffness_[f] = (dP + dN) / (dP / GP + dN / GN);
        interfaces_.push_back(f);
    }
    Df_.faces = &interfaces_;
    Df_.owner.assign(interfaces_.size(), Vec2::Zero());
    Df_.neighbour = Df_.owner;
    tf_.assign(interfaces_.size(), Vec2::Zero());
    pOwner_.assign(interfaces_.size(), 0.0);
    pNeighbour_ = cellJump_ = pOwner_;
    computeCompliance();
}

void HookeOperator::setDirichletNeumann(std::vector<signed char> fluidSide) {
    fluidSide_ = std::move(fluidSide);
    DfSolid_.assign(interfaces_.size(), Vec2::Zero());
}

void HookeOperator::setInterfacePressure(InterfacePressure mode, const FaceValues<double>* given) {
    pressureMode_ = mode;
    givenP_ = given;
}

void HookeOperator::computeConstitutivePressures(std::vector<double> psi) {
    psi_ = std::move(psi);
    pConstitutive_.faces = &interfaces_;
    pConstitutive_.owner.assign(interfaces_.size(), 0.0);
    pConstitutive_.neighbour = pConstitutive_.owner;
}

namespace {
// The normal stiffness tensor mu I + (mu + lambda) n n^T of a law
Tensor2 normalStiffness(const Hooke& a, const Tensor2& nn) { return a.mu * Tensor2::Identity() + (a.mu + a.lambda) * nn; }
}  // namespace

// n.M^{-1}.n of each interface, M = A_P/d_P + A_N/d_N (+ the rate part's A/(h d)).
void HookeOperator::computeCompliance() {
    compliance_.clear();
    for (int f : interfaces_) {
        const Vec2 n = mesh_.Sf[f] / mesh_.magSf[f];
        const auto [dP, dN] = sideDistances(mesh_, f);
        const Tensor2 nn = n * n.transpose();
        const int P = mesh_.owner[f], N = mesh_.neighbour[f];
        Tensor2 M = normalStiffness(law(P), nn) / dP + normalStiffness(law(N), nn) / dN;
        if (rate_.op) M += normalStiffness(rate_.op->law(P), nn) / (rate_.h * dP) + normalStiffness(rate_.op->law(N), nn) / (rate_.h * dN);
        // (Two zero laws, the rate operator's solid-solid faces: nothing moves the face.)
        compliance_.push_back(M.determinant() != 0 ? n.dot(M.inverse() * n) : 0.0);
    }
}

void HookeOperator::setRate(const RatePart* rate) {
    rate_ = rate ? *rate : RatePart();
    Uf_.assign(interfaces_.size(), Vec2::Zero());
    vP_.assign(interfaces_.size(), Vec2::Zero());
    computeCompliance();
}

void HookeOperator::setInterfaceValues(const std::vector<Vec2>& values, const std::vector<Vec2>& ownerTraction) {
    givenInterfaces_ = true;
    Df_.owner = values;
    tf_ = ownerTraction;
}

void HookeOperator::correctBoundary(VectorField& D, const std::vector<double>* pb, const std::vector<double>* pc) {
    if (interfaces_.empty()) fvc::grad(mesh_, D, grad_);
    else {
        Df_.neighbour = Df_.owner;
        fvc::grad(mesh_, D, grad_, Df_);
    }
    for (int f = mesh_.nInternalFaces(); f < mesh_.nFaces(); ++f) {
        int b = f - mesh_.nInternalFaces(), P = mesh_.owner[f];
        const auto& bc = *bcs_[static_cast<int>(mesh_.sideOfFace(f))];
        const FaceGeometry g = FaceGeometry::of(mesh_, f);
        if (zeroLaw(P)) {  // no stress: no condition to meet (the cell's value, not its gradient: that loop can be free)
            gradb_[b] = grad_[P];
            D.boundary[b] = D.cells[P];
            continue;
        }
        bc.evaluate(g, D.cells[P], grad_[P], law(P), pb ? (*pb)[b] : 0.0, D.boundary[b], gradb_[b]);
    }
    if (!givenInterfaces_) closeInterfaces(D, pc);
}

// The one-sided closure of each interface (see the header):
//   (A_P/d_P + A_N/d_N) D_f = A_P D_P'/d_P + A_N D_N'/d_N + b_N - b_P - (p_N - p_P) n,
// D_P' = D_P moved along its gradient to the foot of the face normal, p_X each
// side's face pressure.  The constitutive face pressures: the same with, for
// each side, psi_X p_X + tr(G_b,X) = 0, the one-sided gradient's trace
// n.(D_f - D_P')/d_P + tr(G_t,P) (owner; the neighbour's normal points into it):
// a 4x4 solve for D_f, p_P, p_N, of which p_P, p_N are kept.
void HookeOperator::closeInterfaces(const VectorField& D, const std::vector<double>* pc) {
    const Tensor2 I = Tensor2::Identity();
    for (size_t k = 0; k < interfaces_.size(); ++k) {
        const int f = interfaces_[k], P = mesh_.owner[f], N = mesh_.neighbour[f];
        const Vec2 n = mesh_.Sf[f] / mesh_.magSf[f];
        const auto [dP, dN] = sideDistances(mesh_, f);
        const Tensor2 nn = n * n.transpose(), T = I - nn;
        const Hooke &a = law(P), &c = law(N);
        const Tensor2 AP = a.mu * I + (a.mu + a.lambda) * nn, AN = c.mu * I + (c.mu + c.lambda) * nn;
        const Tensor2 GtP = grad_[P] * T, GtN = grad_[N] * T;
        // Axisymmetric: the hoop strain D_r/r (continuous, as D_f) joins both
        // sides' traces, from the last closure's D_f (lagged; the fixed point
        // of the coupled step has it exact).
        const double rf = mesh_.axisymmetric() ? Mesh::radius(mesh_.Cf[f]) : 0.0;
        const double hoop = rf > 0 ? Df_.owner[k].x() / rf : 0.0;
        const Vec2 bP = a.mu * GtP.transpose() * n + a.lambda * (GtP.trace() + hoop) * n;
        const Vec2 bN = c.mu * GtN.transpose() * n + c.lambda * (GtN.trace() + hoop) * n;
        const Vec2 footP = D.cells[P] + grad_[P] * (mesh_.Cf[f] - mesh_.C[P] - dP * n);
        const Vec2 footN = D.cells[N] + grad_[N] * (mesh_.Cf[f] - mesh_.C[N] + dN * n);
        cellJump_[k] = pc ? (*pc)[N] - (*pc)[P] : 0.0;
        const bool given = pressureMode_ == InterfacePressure::given && givenP_;
        pOwner_[k] = given ? givenP_->owner[k] : pc ? (*pc)[P] : 0.0;
        pNeighbour_[k] = given ? givenP_->neighbour[k] : pc ? (*pc)[N] : 0.0;
        Tensor2 M = AP / dP + AN / dN;
        Vec2 rhs = AP * footP / dP + AN * footN / dN + bN - bP - (pNeighbour_[k] - pOwner_[k]) * n;
        // The rate part: A_v (U_f - U_X')/d_X + b_v on each side, U_f = (D_f - D*_f)/h
        Tensor2 AvP = Tensor2::Zero(), AvN = Tensor2::Zero();
        Vec2 footUP = Vec2::Zero(), bvP = Vec2::Zero(), footUN = Vec2::Zero(), bvN = Vec2::Zero();
        if (rate_.op) {
            const Hooke &va = rate_.op->law(P), &vc = rate_.op->law(N);
            const std::vector<Tensor2>& GU = rate_.op->grad();
            const std::vector<Vec2>& U = *rate_.U;
            const Vec2& Ds = (*rate_.Dstar)[k];
            AvP = normalStiffness(va, nn);
            AvN = normalStiffness(vc, nn);
            const Tensor2 GtUP = GU[P] * T, GtUN = GU[N] * T;
            const double hoopU = rf > 0 ? Uf_[k].x() / rf : 0.0;
            bvP = va.mu * GtUP.transpose() * n + va.lambda * (GtUP.trace() + hoopU) * n;
            bvN = vc.mu * GtUN.transpose() * n + vc.lambda * (GtUN.trace() + hoopU) * n;
            footUP = U[P] + GU[P] * (mesh_.Cf[f] - mesh_.C[P] - dP * n);
            footUN = U[N] + GU[N] * (mesh_.Cf[f] - mesh_.C[N] + dN * n);
            const double h = rate_.h;
            M += AvP / (h * dP) + AvN / (h * dN);
            rhs += AvP * (footUP + Ds / h) / dP + AvN * (footUN + Ds / h) / dN + bvN - bvP;
        }
        if (!psi_.empty()) {
            // In the unknowns D_f and p/S, the last two rows times S, S a stiffness
            // of the face: every entry then of the size of M (psi ~ 1e-12 beside
            // M ~ 1e12 is otherwise below any pivoting threshold).
            const double psiP = psi_[lawOfCell_[P]], psiN = psi_[lawOfCell_[N]];
            const double S = n.dot(M * n) * 0.5 * (dP + dN) + std::max(psiP > 0 ? 1 / psiP : 0.0, psiN > 0 ? 1 / psiN : 0.0);
            Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
            Eigen::Vector4d r;
            A.topLeftCorner<2, 2>() = M;
            A.block<2, 1>(0, 2) = -S * n;
            A.block<2, 1>(0, 3) = S * n;
            A.block<1, 2>(2, 0) = S * n.transpose() / dP;
            A(2, 2) = S * S * psiP;
            A.block<1, 2>(3, 0) = -S * n.transpose() / dN;
            A(3, 3) = S * S * psiN;
            r << rhs + (pNeighbour_[k] - pOwner_[k]) * n, S * (n.dot(footP) / dP - GtP.trace() - hoop),
                -S * (n.dot(footN) / dN + GtN.trace() + hoop);
            const Eigen::Vector4d x = A.partialPivLu().solve(r);
            pConstitutive_.owner[k] = S * x[2];
            pConstitutive_.neighbour[k] = S * x[3];
        }
        if (!fluidSide_.empty() && fluidSide_[k] != 0) {
            // Dirichlet-Neumann: D_f given; the fluid side's own traction (its
            // elastic and rate parts), and the solid side's D_f under it.
            const Vec2 Dg = Df_.owner[k];
            const bool ownerFluid = fluidSide_[k] > 0;
            Vec2 tF = ownerFluid ? Vec2(AP * (Dg - footP) / dP + bP - pOwner_[k] * n)
                                 : Vec2(AN * (footN - Dg) / dN + bN - pNeighbour_[k] * n);
            Vec2 vF = Vec2::Zero();
            if (rate_.op) {
                Uf_[k] = (Dg - (*rate_.Dstar)[k]) / rate_.h;
                vF = ownerFluid ? Vec2(AvP * (Uf_[k] - footUP) / dP + bvP) : Vec2(AvN * (footUN - Uf_[k]) / dN + bvN);
                vP_[k] = vF;
            }
            tF += vF;
            DfSolid_[k] = ownerFluid ? Vec2(footN - dN * AN.inverse() * (tF - bN + pNeighbour_[k] * n))
                                     : Vec2(footP + dP * AP.inverse() * (tF - bP + pOwner_[k] * n));
            tf_[k] = tF;
            continue;
        }
        const Vec2 Df = M.inverse() * rhs;
        Df_.owner[k] = Df;
        if (!DfSolid_.empty()) DfSolid_[k] = Df;  // (no fluid side: the shared closure's)
        tf_[k] = AP * (Df - footP) / dP + bP - pOwner_[k] * n;
        if (rate_.op) {
            Uf_[k] = (Df - (*rate_.Dstar)[k]) / rate_.h;
            vP_[k] = AvP * (Uf_[k] - footUP) / dP + bvP;
            tf_[k] += vP_[k];
        }
    }
}

// The hoop strain D_r/r on face f: of the linear interpolate inside, of the
// boundary value on the boundary (0 on the axis).
double HookeOperator::hoopAtFace(const VectorField& D, int f) const {
    const Mesh& m = mesh_;
    const double r = Mesh::radius(m.Cf[f]);
    if (!(r > 0)) return 0.0;
    const double Dr = f < m.nInternalFaces() ? m.w[f] * D.cells[m.owner[f]].x() + (1.0 - m.w[f]) * D.cells[m.neighbour[f]].x()
                                             : D.boundary[f - m.nInternalFaces()].x();
    return Dr / r;
}

FvMatrix<Vec2> HookeOperator::divSigma(const VectorField& D) const {
    FvMatrix<Vec2> M(mesh_);
    divSigma(D, M);
    return M;
}

void HookeOperator::divSigma(const VectorField& D, FvMatrix<Vec2>& M, Assemble what) const {
    const Mesh& m = mesh_;
    bc_.internal.resize(m.nBoundaryFaces());
    bc_.boundary.resize(m.nBoundaryFaces());
    for (int f = m.nInternalFaces(); f < m.nFaces(); ++f) {
        int b = f - m.nInternalFaces(), P = m.owner[f];
        if (zeroLaw(P)) {
            bc_.internal[b] = bc_.boundary[b] = Vec2::Zero();
            continue;
        }
        bcs_[static_cast<int>(m.sideOfFace(f))]->snGrad(FaceGeometry::of(m, f), D.cells[P], grad_[P], D.boundary[b],
                                                        gradb_[b], law(P), bc_.internal[b], bc_.boundary[b]);
    }
    fvm::laplacian(m, stiffness_, grad_, bc_, M, what);
    // The explicit flux [mu G^T + lambda tr(G) I - (mu+lambda) G] S, with the
    // law both cells share (the owner's on boundary faces); axisymmetric, the
    // face's hoop strain D_r/r in the trace.
    fvc::interpolate<Vec2>(m, grad_, gradb_, Gf_);
    flux_.resize(m.nFaces());
    const bool axisymmetric = m.axisymmetric();
    auto explicitFlux = [&](int f, double mu, double lambda) {
        const Tensor2& G = Gf_[f];
        double trace = G.trace();
        if (axisymmetric) trace += hoopAtFace(D, f);
        const Tensor2 M = mu * G.transpose() + lambda * trace * Tensor2::Identity() - (mu + lambda) * G;
        flux_[f] = M * m.Sf[f];
    };
    if (laws_.size() == 1) {  // one material: its constants hoisted (the common case, and the faster loop)
        const double mu = laws_[0].mu, lambda = laws_[0].lambda;
        for (int f = 0; f < m.nFaces(); ++f) explicitFlux(f, mu, lambda);
    } else {
        for (int f = 0; f < m.nFaces(); ++f) explicitFlux(f, law(m.owner[f]).mu, law(m.owner[f]).lambda);
    }
    // Interfaces: the closure's traction (plus the owner's own pressure, which
    // the pressure gradient takes away again), less what the Laplacian adds.
    for (size_t k = 0; k < interfaces_.size(); ++k) {
        const int f = interfaces_[k], P = m.owner[f], N = m.neighbour[f];
        Vec2 laplacianFlux = stiffness_[f] * m.compact[f] * (D.cells[N] - D.cells[P]);
        if (m.hasNonOrthogonalPart(f)) {  // what fvm::laplacian defers, exactly
            const Tensor2 gf = m.w[f] * grad_[P] + (1.0 - m.w[f]) * grad_[N];
            laplacianFlux += stiffness_[f] * (gf * m.k[f]);
        }
        // (With a rate part, its share of the traction is the rate operator's flux.)
        const Vec2 t = rate_.op ? Vec2(tf_[k] - vP_[k]) : tf_[k];
        flux_[f] = t * m.magSf[f] + pOwner_[k] * m.Sf[f] - laplacianFlux;
    }
    fvc::div(m, flux_, explicit_);
    // The neighbour sees the face with its own pressure: -(t + p_N n)|S| in all
    for (size_t k = 0; k < interfaces_.size(); ++k) {
        const int f = interfaces_[k], N = m.neighbour[f];
        explicit_[N] -= (pNeighbour_[k] - pOwner_[k]) * m.Sf[f] / m.V[N];
    }
    // Axisymmetric: the hoop stress's share of the radial balance,
    // -sigma_theta/r, sigma_theta = (2mu + lambda) D_r/r + lambda tr(G): its
    // part in D_r implicit (it adds to the diagonal's weight), the rest explicit.
    if (axisymmetric)
        for (int i = 0; i < m.nCells(); ++i) {
            const Hooke& a = law(i);
            const double r = Mesh::radius(m.C[i]);
            if (what == Assemble::whole) M.diag[i].x() -= a.implicitStiffness() * m.V[i] / (r * r);
            explicit_[i].x() -= a.lambda * grad_[i].trace() / r;
        }
    M += explicit_;
}

}  // namespace unifsi
