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
#pragma once
#include "displacement_bc.hpp"
#include "operators.hpp"

namespace unifsi {

class HookeOperator {
public:
    HookeOperator(const Mesh& mesh, Hooke law, const DisplacementBCs& bcs);

    // grad(D) from the current boundary values, then the boundary values and
    // gradients from the conditions (lagged by one outer iteration).  pb: the
    // pressure on each boundary face (nullptr: none).
    void correctBoundary(VectorField& D, const std::vector<double>* pb = nullptr);
    // The implicit matrix of div(sigma(D)) with its explicit part, for the D last
    // passed to correctBoundary.
    FvMatrix<Vec2> divSigma(const VectorField& D) const;
    void divSigma(const VectorField& D, FvMatrix<Vec2>& out) const;  // into a matrix the caller keeps
    // The explicit part alone (its value: divSigma(D).value(D.cells)).
    std::vector<Vec2> divSigmaExplicit() const;
    void divSigmaExplicit(std::vector<Vec2>& out) const;

    const Hooke& law() const { return law_; }
    const std::vector<Tensor2>& grad() const { return grad_; }
    const std::vector<Tensor2>& boundaryGrad() const { return gradb_; }

private:
    const Mesh& mesh_;
    Hooke law_;
    const DisplacementBCs& bcs_;
    std::vector<Tensor2> grad_, gradb_;
    std::vector<double> stiffness_;  // 2mu+lambda on every face
    // Work storage of divSigma, kept so that a time loop does not allocate
    mutable BoundaryCoeffs<Vec2> bc_;
    mutable std::vector<Tensor2> Gf_;
    mutable std::vector<Vec2> flux_, explicit_;
};

}  // namespace unifsi
