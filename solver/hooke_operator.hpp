// div(sigma(D)) for a Hooke-type stress sigma = mu (grad D + grad D^T) + lambda tr(grad D) I,
// in the segregated finite-volume form (Jasak & Weller 2000):
//
//     div(sigma)  =  laplacian(2mu+lambda, D)  +  div(sigma - (2mu+lambda) grad D)
//                    \_____ implicit _____/       \__________ explicit __________/
//
// On each face the explicit flux is [mu G^T + lambda tr(G) I - (mu+lambda) G] S with G
// the interpolated gradient (the boundary gradient on boundary faces).  At convergence
// the compact implicit normal derivative replaces the interpolated one, which damps
// the odd-even modes that a plain div(sigma_f) would leave free.
//
// Written once, used by both formulations: the displacement formulation with the
// material's lambda, the velocity-pressure one with the deviatoric part (lambda = -a)
// and the face pressure in the traction conditions.
//
// Several materials (one law per cell): on a face between two of them the
// displacement is continuous and so is the traction, but the gradient is not,
// so neither the interpolated gradient nor the linear interpolate of D holds
// there.  Each such face is closed with one-sided gradients (solver/README.md,
// "Material interfaces"): the face value D_f is the one for which the traction
// computed from the owner's side, A_P (D_f - D_P')/d_P + b_P - p_P n, equals
// the one from the neighbour's side, with A = mu I + (mu+lambda) n n^T, b the
// tangential-gradient part mu G_t^T n + lambda tr(G_t) n of each cell, and p
// each cell's own pressure (velocity-pressure; 0 otherwise).  The face's flux
// is that traction; D_f enters the Gauss gradient.  The implicit part keeps
// the distance-weighted harmonic mean of 2mu+lambda, the rest is deferred.
#pragma once
#include "displacement_bc.hpp"
#include "operators.hpp"

namespace unifsi {

class HookeOperator {
public:
    // laws: one per material; lawOfCell: which one each cell has.
    HookeOperator(const Mesh& mesh, std::vector<Hooke> laws, std::vector<int> lawOfCell, const DisplacementBCs& bcs);

    // grad(D) from the current boundary and interface values, then the boundary
    // values and gradients from the conditions and the interface values from
    // the one-sided closure (lagged by one outer iteration).  pb: the pressure
    // on each boundary face, pc: in each cell (nullptr: none).
    void correctBoundary(VectorField& D, const std::vector<double>* pb = nullptr,
                         const std::vector<double>* pc = nullptr);
    // The implicit matrix of div(sigma(D)) with its explicit part, for the D last
    // passed to correctBoundary.
    FvMatrix<Vec2> divSigma(const VectorField& D) const;
    // Into a matrix the caller keeps: whole, or its sources alone (Assemble).
    void divSigma(const VectorField& D, FvMatrix<Vec2>& out, Assemble what = Assemble::whole) const;

    const Hooke& law(int cell) const { return laws_[lawOfCell_[cell]]; }
    const std::vector<Tensor2>& grad() const { return grad_; }
    const std::vector<Tensor2>& boundaryGrad() const { return gradb_; }
    // The material interfaces: their faces, and the displacement on each (an
    // unknown of the step, like a boundary value).
    const std::vector<int>& interfaces() const { return interfaces_; }
    std::vector<Vec2>& interfaceD() { return Df_.owner; }
    const std::vector<Vec2>& interfaceD() const { return Df_.owner; }
    // How the interface displacement moves with the pressure jump:
    // d(D_f . n)/d(p_N - p_P) = -n.M^{-1}.n [m/Pa], M = A_P/d_P + A_N/d_N; and the
    // cells' pressures D_f was last computed with.
    const std::vector<double>& interfaceCompliance() const { return compliance_; }
    double interfacePressureJump(size_t k) const { return pNeighbour_[k] - pOwner_[k]; }

private:
    const Mesh& mesh_;
    std::vector<Hooke> laws_;
    std::vector<int> lawOfCell_;
    const DisplacementBCs& bcs_;
    std::vector<Tensor2> grad_, gradb_;
    std::vector<double> stiffness_;  // 2mu+lambda on every face (harmonic mean on interfaces)
    std::vector<int> interfaces_;
    FaceValues<Vec2> Df_;            // D on the interfaces (owner = neighbour: continuous)
    std::vector<Vec2> tf_;           // the traction on each interface, sigma n (n from owner to neighbour)
    std::vector<double> pOwner_, pNeighbour_;  // the cells' pressures tf_ was computed with
    std::vector<double> compliance_;           // n.M^{-1}.n per interface
    void closeInterfaces(const VectorField& D, const std::vector<double>* pc);
    // Work storage of divSigma, kept so that a time loop does not allocate
    mutable BoundaryCoeffs<Vec2> bc_;
    mutable std::vector<Tensor2> Gf_;
    mutable std::vector<Vec2> flux_, explicit_;
};

}  // namespace unifsi
