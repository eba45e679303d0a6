// The paper's velocity-pressure formulation for solids (Eqs. 7-16), solved
// with the same finite-volume core as the displacement formulation:
//
//   D^{n+1} = D^n + dt/2 (U^{n+1} + U^n)                               (Eq. 8)
//   rho dU/dt = div(dev sigma(D^{n+1})) - grad p + f                   (Eq. 12)
//   p^{n+1}/K + div(D^{n+1}) = 0,  div(D) from face displacement fluxes (Eqs. 13-16)
//
// with dev(sigma) = mu (grad D + grad D^T) - a tr(grad D) I and K, a of the plane
// (Elasticity::devTraceCoefficient, pressureModulus); see solver/README.md for the
// derivation of Eq. 12 and the sign of its trace term.
//
// The continuity equation, integrated in time with the same trapezoidal rule as
// Eq. 8, is psi (p^{n+1} - p^n)/dt + (div U^{n+1} + div U^n)/2 = 0 (psi = 1/K per
// unit rho0); summed over the steps it is the relation above, which is what is
// solved, with div(D^{n+1}) = div(D*) + h div(U^{n+1}): the pressure stays equal to
// -K div(D) (plus the Rhie-Chow smoothing of that step), with no drift, and psi = 0
// (nu = 0.5, plane strain) is the incompressible constraint div(D) = 0.
//
// PISO (Issa 1986): per time step `outer` pressure-velocity loops, each a momentum
// predictor and `correctors` pressure corrections with Rhie-Chow face fluxes
//   phi_f = (H/a)_f . S - (V/a)_f snGrad(p) |S|.
#pragma once
#include "core/formulation.hpp"
#include "media/convection.hpp"
#include "strategies/coupled_step.hpp"
#include "strategies/unknown_layout.hpp"
#include "strategies/partitioned_step.hpp"
#include "formulations/hooke_operator.hpp"
#include "media/materials.hpp"
#include <Eigen/Cholesky>
#include <memory>

namespace unifsi {

class VelocityPressureSolver : public Formulation {
public:
    // controls: the PISO loops, the pressure condition, the strategy, and
    // the static solve's tolerance and loops (tolerance, maxOuter).
    VelocityPressureSolver(const Mesh& mesh, const Materials& mat, DisplacementBCs bcs, TimeScheme scheme,
                           SolverControls controls, BodyForce bodyForce = nullptr);
    VelocityPressureSolver(const Mesh& mesh, const Elasticity& mat, DisplacementBCs bcs, TimeScheme scheme,
                           SolverControls controls, BodyForce bodyForce = nullptr)
        : VelocityPressureSolver(mesh, Materials(mat, mesh.nCells()), std::move(bcs), scheme, controls, std::move(bodyForce)) {}
    const char* name() const override { return "velocity-pressure"; }
    StepInfo advance() override;
    // The static problem with the same equations: inertia dropped, one step
    // whose outer loops run until one more loop would change the state (U, p
    // and the lagged boundary values) by less than `tolerance` relative, at
    // most maxOuter.  Without inertia the plain loop diverges (an unrelaxed
    // SIMPLE); Anderson acceleration of the loop converges in ~50-300 loops.
    // (Under-relaxation would too, but more slowly, and the Rhie-Chow flux
    // would then depend on the relaxation factor.)
    StepInfo solveSteady() override;
    void prepareOutput() override;
    void advanceMany(long steps) override;
    const CoupledStep* coupledStep() const override { return coupled_.current(); }
    const PartitionedStep* partitionedStep() const override { return partitioned_.get(); }
    Vec2 displacementAt(int cell, const Vec2& x) const override;

    const VectorField& D() const { return D_; }
    const VectorField& U() const { return U_; }
    const ScalarField& p() const { return p_; }
    const std::vector<Tensor2>& gradD() const { return devSigma_.grad(); }
    std::vector<Tensor2> stress() const override;  // dev(sigma) - p I, per cell (in plane)
    const VectorField& displacement() const override { return D_; }
    const VectorField* velocity() const override { return &U_; }
    std::vector<double> pressure() const override { return p_.cells; }
    // -K div(D) from the cell displacement gradient: what p should be for a
    // compressible solid (its difference from p is the drift reported by studies).
    std::vector<double> constitutivePressure() const override;

private:
    const Mesh& mesh_;
    Materials mat_;
    std::vector<double> rho_;  // per cell
    DisplacementBCs bcs_;
    bool loadsVary() const { return anyTimeDependent(bcs_); }
    TimeScheme scheme_;
    SolverControls controls_;
    BodyForce bodyForce_;
    HookeOperator devSigma_;  // div(dev sigma) with the deviatoric Hooke-type law
    // A viscous fluid's stress 2 eta dev(sym grad U) (Eq. 6), on U: its
    // operator (null without a viscous fluid), the velocity's conditions, and
    // the interfaces' D* = D^n + h U_f^n of the step and of the next one.
    // Transient steps only (a static solve has no velocity: the fluid at rest).
    DisplacementBCs rateBcs_;
    std::unique_ptr<HookeOperator> viscous_;
    RatePart rate_;
    bool rateActive_ = false;
    std::vector<Vec2> DstarF_, DstarNextF_, UfNow_;
    std::unique_ptr<FvMatrix<Vec2>> viscEqn_;
    std::vector<Vec2> divVisc_;
    void setRateActive(bool on);
    // A fluid's convective term rho U.grad(U) (Eq. 2), where a scene asks for
    // it; transient steps only.  Its fluxes change every step: the coupled
    // step is then probed and factorised anew each step.
    ConvectionTerm convection_;
    FvMatrix<Vec2> convEqn_;
    std::vector<Vec2> convValue_;
    std::vector<double> psi_; // 1/K per cell (0: incompressible)
    double half_ = 0.0;       // dt/2 of Eq. 8 (1 in the static solve: D = D* + U)
    VectorField D_, U_;       // D and U at t^{n+1} (current iterate)
    ScalarField p_;
    VectorField Dstar_;       // D^n + dt/2 U^n: the old part of Eq. 8
    History<Vec2> Uhist_;
    std::vector<double> PhiStar_;        // face displacement fluxes D*_f . S
    // Normal-momentum traction faces: the displacement flux, its old part, the velocity flux
    std::vector<double> PhiB_, PhiStarB_, phiB_;
    std::vector<std::vector<int>> neighbours_;  // cell neighbours of each cell
    // cellGradient's least-squares matrix per cell, factorised once (Eigen's
    // LDLT of a 2x2: P A P^T = L D L^T, P a swap or none, L = [1 0; l 1]) and
    // solved by hand in the order of Eigen's own solve (the same bits, 10x faster).
    struct Ldlt2 {
        bool swap;
        double l, d0, d1;
        Tensor2 solve(Tensor2 X) const;
    };
    std::vector<Ldlt2> lsq_;
    enum class FaceKind : char { givenFlux, traction };  // DisplacementBC::givesTraction
    std::vector<FaceKind> faceKind_;            // the condition of each boundary face
    std::vector<Vec2> f_;
    std::vector<Vec2> divDev_;           // div(dev sigma(D)) per cell, from momentumEquation
    std::vector<double> pTraction_;      // Dirichlet pressure (traction balance) per boundary face
    std::vector<double> pSnGrad_;        // normal pressure gradient (normal momentum) per boundary face
    // Cell pressure: how the displacement flux D_b . S of each traction face
    // moves with the pressure in its traction condition [m^3/Pa], and the
    // pressure D_b was last computed with.
    std::vector<double> compliance_, pOfDb_;
    std::vector<LinearSolver> Usolvers_, pSolver_;
    bool pressureLevelFree_ = false;     // psi = 0 and no Dirichlet pressure: fix the level

    // The Rhie-Chow pieces of one pressure equation (Eq. 15)
    struct PressureWork {
        std::vector<Vec2> H, HbyA, dUdt;
        std::vector<double> rAU, rAUf, flux;
        BoundaryCoeffs<double> pbc;
        void resize(const Mesh& m) {
            H.resize(m.nCells());
            HbyA.resize(m.nCells());
            dUdt.resize(m.nCells());
            rAU.resize(m.nCells());
            rAUf.resize(m.nFaces());
            flux.resize(m.nFaces());
        }
    } work_;
    // The loop's matrices and fields, kept between loops and steps (no allocation in the time loop)
    FvMatrix<Vec2> divDevEqn_, ddtU_, UEqn_, UEqnP_;
    FvMatrix<double> pEqn_, lapP_;
    AssemblyKey assembledFor_;  // what their coefficients hold (Assemble)
    std::vector<Vec2> gradp_;
    std::vector<double> divFlux_;
    CoupledSteps coupled_;
    std::unique_ptr<PartitionedStep> partitioned_;  // solver.strategy "partitioned": on coupled_'s step system
    const CoupledStep* partitionedFor_ = nullptr;
    Eigen::VectorXd coupledX_, coupledY_;
    bool stale_ = false;  // gradients and boundary values not yet refreshed (coupled)

    void momentumEquation(bool inertia, Assemble what, FvMatrix<Vec2>& UEqn);
    void pressureEquation(const FvMatrix<Vec2>& UEqn, bool inertia, const std::vector<Vec2>& gradp, Assemble what,
                          PressureWork& w, FvMatrix<double>& pEqn);
    void updateBoundaryVelocityFlux(const PressureWork& w);
    // The coupled step's vectors, block by block (strategies/unknown_layout.hpp):
    // x = (U, p in the cells; p_b, D_b on the boundary faces, which the loop
    // lags; D on the interfaces; U_b with a viscous fluid's rate part; the
    // interfaces' pressure corrections (owner's, neighbour's) with a given
    // interface pressure), and with inertia the history y = (D^n, U^n, U^{n-1}
    // in the cells; Phi_b^n, phi_b^n; D* on the interfaces with the rate part).
    struct CoupledLayout {
        VectorBlock U;                              // x
        ScalarBlock p, pb;
        VectorBlock Db, Df, Ub, ifCorr;
        VectorBlock D, Uold, UoldOld;               // y
        ScalarBlock PhiB, phiB;
        VectorBlock DstarF;
        int xSize = 0, ySize = 0;
    };
    CoupledLayout coupledLayout(bool inertia) const;
    AffineStep affineStep(bool inertia);
    void packHistory(const CoupledLayout& L);
    void unpackUnknowns(const CoupledLayout& L, const Eigen::VectorXd& x);
    void unpackHistory(const CoupledLayout& L);
    StepInfo solveCoupled(bool inertia);
    void finishSteady();
    double outerLoop(bool inertia);
    void finishStep();
    // A small-strain linear model whose pressure reaches 1000 times its stiffest
    // modulus has diverged, even while every value is still finite.
    double pressureLimit_ = 0;
    void checkBounded(const char* strategy) const;
    void updateDisplacementFluxStar();
    Tensor2 cellGradient(const std::vector<Vec2>& phi, int P) const;
    void pressureGradient(std::vector<Vec2>& gradp) const;
    mutable FaceValues<double> pJumps_;  // each side's face pressure on the material interfaces
    // The paper's conditions at the interfaces: each side's face pressure is its
    // cell's plus a correction, lagged (unknowns of the coupled step): d n.grad(p)
    // from its momentum equation (normal momentum), or the constitutive face
    // pressure's difference from the cell's (traction balance).
    bool interfaceGivenPressure() const { return controls_.interfacePressureBC != PressureBC::cellPressure && !pIf_.empty(); }
    // d n.grad(p) from the momentum equation is needed (a side's or an interface's normal momentum)
    bool normalMomentumAnywhere() const {
        return controls_.pressureBC == PressureBC::normalMomentum || controls_.interfacePressureBC == PressureBC::normalMomentum;
    }
    FaceValues<double> pIf_;             // the face pressures given to the closure
    std::vector<double> ifCorrP_, ifCorrN_;
    void givenInterfacePressures();
    void interfacePressureCorrections(const std::vector<Vec2>& dUdt);
    StepInfo iterate(bool inertia, double tolerance, int maxOuter);
    void updateD();
    void updateBoundaryPressure();
    void pressureBoundaryConditions(const std::vector<Vec2>& HbyA, const std::vector<Vec2>& dUdt,
                                    BoundaryCoeffs<double>& bc,
                                    std::vector<double>& boundaryFlux);
};

}  // namespace unifsi
