#include "hooke_operator.hpp"

namespace unifsi {

HookeOperator::HookeOperator(const Mesh& mesh, Hooke law, const DisplacementBCs& bcs)
    : mesh_(mesh), law_(law), bcs_(bcs), grad_(mesh.nCells(), Tensor2::Zero()),
      gradb_(mesh.nBoundaryFaces(), Tensor2::Zero()), stiffness_(mesh.nFaces(), law.implicitStiffness()) {}

void HookeOperator::correctBoundary(VectorField& D, const std::vector<double>* pb) {
    grad_ = fvc::grad(mesh_, D);
    for (int f = mesh_.nInternalFaces(); f < mesh_.nFaces(); ++f) {
        int b = f - mesh_.nInternalFaces(), P = mesh_.owner[f];
        const auto& bc = *bcs_[static_cast<int>(mesh_.sideOfFace(f))];
        bc.evaluate(FaceGeometry::of(mesh_, f), D.cells[P], grad_[P], law_, pb ? (*pb)[b] : 0.0, D.boundary[b],
                    gradb_[b]);
    }
}

std::vector<Vec2> HookeOperator::divSigmaExplicit() const {
    const double mu = law_.mu, lambda = law_.lambda;
    const std::vector<Tensor2> Gf = fvc::interpolate<Vec2>(mesh_, grad_, gradb_);
    std::vector<Vec2> flux(mesh_.nFaces());
    for (int f = 0; f < mesh_.nFaces(); ++f) {
        const Tensor2& G = Gf[f];
        flux[f] = (mu * G.transpose() + lambda * G.trace() * Tensor2::Identity() - (mu + lambda) * G) * mesh_.Sf[f];
    }
    return fvc::div(mesh_, flux);
}

FvMatrix<Vec2> HookeOperator::divSigma(const VectorField& D) const {
    BoundaryCoeffs<Vec2> bc;
    bc.internal.resize(mesh_.nBoundaryFaces());
    bc.boundary.resize(mesh_.nBoundaryFaces());
    for (int f = mesh_.nInternalFaces(); f < mesh_.nFaces(); ++f) {
        int b = f - mesh_.nInternalFaces(), P = mesh_.owner[f];
        bcs_[static_cast<int>(mesh_.sideOfFace(f))]->snGrad(FaceGeometry::of(mesh_, f), D.cells[P], grad_[P],
                                                            D.boundary[b], gradb_[b], bc.internal[b], bc.boundary[b]);
    }
    return fvm::laplacian(mesh_, stiffness_, grad_, bc) + divSigmaExplicit();
}

}  // namespace unifsi
