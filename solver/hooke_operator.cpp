#include "hooke_operator.hpp"

namespace unifsi {

HookeOperator::HookeOperator(const Mesh& mesh, Hooke law, const DisplacementBCs& bcs)
    : mesh_(mesh), law_(law), bcs_(bcs), grad_(mesh.nCells(), Tensor2::Zero()),
      gradb_(mesh.nBoundaryFaces(), Tensor2::Zero()), stiffness_(mesh.nFaces(), law.implicitStiffness()) {}

void HookeOperator::correctBoundary(VectorField& D, const std::vector<double>* pb) {
    fvc::grad(mesh_, D, grad_);
    for (int f = mesh_.nInternalFaces(); f < mesh_.nFaces(); ++f) {
        int b = f - mesh_.nInternalFaces(), P = mesh_.owner[f];
        const auto& bc = *bcs_[static_cast<int>(mesh_.sideOfFace(f))];
        bc.evaluate(FaceGeometry::of(mesh_, f), D.cells[P], grad_[P], law_, pb ? (*pb)[b] : 0.0, D.boundary[b],
                    gradb_[b]);
    }
}

std::vector<Vec2> HookeOperator::divSigmaExplicit() const {
    std::vector<Vec2> d;
    divSigmaExplicit(d);
    return d;
}

void HookeOperator::divSigmaExplicit(std::vector<Vec2>& out) const {
    const double mu = law_.mu, lambda = law_.lambda;
    fvc::interpolate<Vec2>(mesh_, grad_, gradb_, Gf_);
    flux_.resize(mesh_.nFaces());
    for (int f = 0; f < mesh_.nFaces(); ++f) {
        const Tensor2& G = Gf_[f];
        flux_[f] = (mu * G.transpose() + lambda * G.trace() * Tensor2::Identity() - (mu + lambda) * G) * mesh_.Sf[f];
    }
    fvc::div(mesh_, flux_, out);
}

FvMatrix<Vec2> HookeOperator::divSigma(const VectorField& D) const {
    FvMatrix<Vec2> M(mesh_);
    divSigma(D, M);
    return M;
}

void HookeOperator::divSigma(const VectorField& D, FvMatrix<Vec2>& M) const {
    bc_.internal.resize(mesh_.nBoundaryFaces());
    bc_.boundary.resize(mesh_.nBoundaryFaces());
    for (int f = mesh_.nInternalFaces(); f < mesh_.nFaces(); ++f) {
        int b = f - mesh_.nInternalFaces(), P = mesh_.owner[f];
        bcs_[static_cast<int>(mesh_.sideOfFace(f))]->snGrad(FaceGeometry::of(mesh_, f), D.cells[P], grad_[P],
                                                            D.boundary[b], gradb_[b], bc_.internal[b], bc_.boundary[b]);
    }
    fvm::laplacian(mesh_, stiffness_, grad_, bc_, M);
    divSigmaExplicit(explicit_);
    M += explicit_;
}

}  // namespace unifsi
