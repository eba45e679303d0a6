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
//
// A stress with a rate part (Kelvin-Voigt, a viscous fluid's: sigma = L(grad D) +
// L_v(grad U), U = dD/dt) takes two operators: this one on D, and one on U with
// the laws L_v (zero in the solids).  Their interfaces are closed together, by
// this operator (setRate): one face displacement D_f and face velocity
// U_f = (D_f - D*_f)/h (the trapezoidal rule of Eq. 8 on the face), the traction
// of both parts balanced; the operator on U takes its face values and its share
// of the traction from there (setInterfaceValues).  A law of zero (L_v in a
// solid) gives no flux and needs no condition: its boundary values are the
// cell's.
//
// Each side's face pressure (the paper's pressure conditions at an interface,
// solver/README.md "The interface's pressure conditions"): the cell's own
// (cell pressure) or given by the caller (normal momentum, traction balance).
// For traction balance the closure also returns each side's constitutive face
// pressure p = -K tr(G_b) of its one-sided gradient, with the face value the
// full laws (lambda = K - a) would give (constitutivePressures).
#pragma once
#include "conditions/displacement_bc.hpp"
#include "fv/operators.hpp"

namespace unifsi {

class HookeOperator;
// The rate part of the stress for the interface closure: its operator (laws and
// cell gradients of U), the cell velocities, D* = D^n + h U^n on each interface, h.
struct RatePart {
    const HookeOperator* op = nullptr;
    const std::vector<Vec2>* U = nullptr;
    const std::vector<Vec2>* Dstar = nullptr;
    double h = 0;
};

// Which pressure each side of an interface carries in its traction
enum class InterfacePressure { cell, given };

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
    double interfacePressureJump(size_t k) const { return cellJump_[k]; }
    // How the face pressures are found: given, each side's face pressure, read
    // at each closure (InterfacePressure::given).
    void setInterfacePressure(InterfacePressure mode, const FaceValues<double>* given = nullptr);
    // psi: 1/K per law; from then on each closure also finds the constitutive
    // face pressures (owner, neighbour side).
    void computeConstitutivePressures(std::vector<double> psi);
    const FaceValues<double>& constitutivePressures() const { return pConstitutive_; }
    // The rate part closed with this operator's interfaces (nullptr: none);
    // the compliance then includes it (its stiffness L_v/h on D).
    void setRate(const RatePart* rate);
    // With a rate part: the face velocity of each interface and the rate part
    // of the owner side's traction, from the last closure.
    const std::vector<Vec2>& interfaceVelocity() const { return Uf_; }
    const std::vector<Vec2>& interfaceRateTraction() const { return vP_; }
    // For the operator on U: its interface values and owner-side traction are
    // given (the closure of the operator on D), not closed here.
    void setInterfaceValues(const std::vector<Vec2>& values, const std::vector<Vec2>& ownerTraction);
    bool zeroLaw(int cell) const { return law(cell).mu == 0 && law(cell).lambda == 0; }
    // The Dirichlet-Neumann form of the interfaces (the classical partitioned
    // split; partitioned_step.hpp): per interface the fluid's side (+1 owner,
    // -1 neighbour, 0 none: the shared closure).  The face displacement is then
    // given (the step's unknown, not re-closed): the fluid's side computes its
    // traction from it alone, the solid takes that traction, and the closure
    // returns the face displacement the solid's side gives under it
    // (interfaceDFromSolid).  At the solution it is the shared closure's.
    void setDirichletNeumann(std::vector<signed char> fluidSide);
    const std::vector<Vec2>& interfaceDFromSolid() const { return DfSolid_; }
    bool dirichletNeumann() const { return !fluidSide_.empty(); }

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
    std::vector<double> pOwner_, pNeighbour_;  // each side's face pressure tf_ was computed with
    std::vector<double> cellJump_;             // p_N - p_P of the cells then (what D_f moves with)
    InterfacePressure pressureMode_ = InterfacePressure::cell;
    std::vector<double> psi_;                  // per law (constitutive pressures; empty: not asked for)
    const FaceValues<double>* givenP_ = nullptr;
    FaceValues<double> pConstitutive_;
    std::vector<double> compliance_;           // n.M^{-1}.n per interface
    RatePart rate_;                            // rate.op null: none
    std::vector<Vec2> Uf_, vP_;                // with a rate part: U_f and the owner's rate traction
    bool givenInterfaces_ = false;             // setInterfaceValues: no closure here
    std::vector<signed char> fluidSide_;       // setDirichletNeumann (empty: the shared closure)
    std::vector<Vec2> DfSolid_;
    void closeInterfaces(const VectorField& D, const std::vector<double>* pc);
    double hoopAtFace(const VectorField& D, int f) const;
    void computeCompliance();
    // Work storage of divSigma, kept so that a time loop does not allocate
    mutable BoundaryCoeffs<Vec2> bc_;
    mutable std::vector<Tensor2> Gf_;
    mutable std::vector<Vec2> flux_, explicit_;
};

}  // namespace unifsi
