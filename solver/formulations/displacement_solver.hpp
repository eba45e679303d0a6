// The standard displacement formulation of linear elastodynamics (the
// "standard stress analysis" of the paper's Figure 4):
//
//     rho d2D/dt2 = div(sigma),   sigma = mu (grad D + grad D^T) + lambda tr(grad D) I
//
// solved segregated, component by component, in the usual finite-volume way
// (Jasak & Weller 2000; OpenFOAM's solidDisplacementFoam):
//
//     rho d2D/dt2 - laplacian(2mu+lambda, D)  =  div(sigma - (2mu+lambda) grad D)  + f
//                   \____ implicit ______/       \__________ explicit __________/
//
// with outer iterations on the explicit part until the normalised residual
// falls below the tolerance.
#pragma once
#include "core/formulation.hpp"
#include "strategies/coupled_step.hpp"
#include "strategies/unknown_layout.hpp"
#include <array>
#include "formulations/hooke_operator.hpp"
#include "media/materials.hpp"
#include <memory>

namespace unifsi {


class DisplacementSolver : public Formulation {
public:
    DisplacementSolver(const Mesh& mesh, const Materials& mat, DisplacementBCs bcs, TimeScheme scheme,
                       SolverControls controls, BodyForce bodyForce = nullptr);
    DisplacementSolver(const Mesh& mesh, const Elasticity& mat, DisplacementBCs bcs, TimeScheme scheme,
                       SolverControls controls, BodyForce bodyForce = nullptr)
        : DisplacementSolver(mesh, Materials(mat, mesh.nCells()), std::move(bcs), scheme, controls, std::move(bodyForce)) {}
    const char* name() const override { return "displacement"; }
    StepInfo advance() override;
    StepInfo solveSteady() override;
    void setInitialState(const VectorField& D, const std::vector<Vec2>& V) override;
    Vec2 displacementAt(int cell, const Vec2& x) const override;

    const VectorField& D() const { return D_; }
    const std::vector<Tensor2>& gradD() const { return divSigma_.grad(); }
    std::vector<Tensor2> stress() const override;
    const VectorField& displacement() const override { return D_; }
    std::vector<double> pressure() const override;
    void prepareOutput() override;
    void advanceMany(long steps) override;
    // The fundamental frequency [Hz] of the semi-discrete system
    // M D'' + K D = F of this mesh (no time-step error): inverse iteration
    // x <- K^{-1} M x with K the coupled static matrix, factorised once.
    double fundamentalFrequency() override;
    const CoupledStep* coupledStep() const override { return coupled_.current(); }

private:
    const Mesh& mesh_;
    Materials mat_;
    std::vector<double> rho_;  // per cell
    DisplacementBCs bcs_;
    bool loadsVary() const { return anyTimeDependent(bcs_); }
    TimeScheme scheme_;
    SolverControls controls_;
    BodyForce bodyForce_;
    HookeOperator divSigma_;
    VectorField D_;
    History<Vec2> Dhist_, Vhist_;  // D and dD/dt at t^n, t^{n-1}
    std::vector<Vec2> f_;          // body force per unit volume, per cell, at the current time
    std::vector<LinearSolver> solvers_;
    FvMatrix<Vec2> inertia_, divSigmaEqn_, DEqn_;  // the outer loop's matrices, kept between loops and steps
    std::vector<Vec2> rate_;                       // dD/dt at t^{n+1} (kept storage)

    // The coupled strategy's systems: [0] static, [1] a BDF2 start step, [2] the other steps.
    CoupledSteps coupled_;
    Eigen::VectorXd coupledX_, coupledY_;
    bool historyInY_ = false;  // coupled, transient: coupledY_ holds the history, Dhist_/Vhist_ are stale
    bool stale_ = false;  // gradients and boundary values not yet refreshed (coupled)

    void updateBodyForce();
    AssemblyKey assembledFor_;  // what the matrices' coefficients hold (Assemble)
    Assemble assembleInertia(bool transient);
    void assembleEquation(Assemble what);
    StepInfo iterate(bool transient, int maxOuter);
    StepInfo solveCoupled(bool transient);
    // The coupled step's vectors, block by block (strategies/unknown_layout.hpp):
    // x = (D in the cells, D_b on the boundary faces, D on the material
    // interfaces); transient, the history y = (D^n, D^{n-1}, V^n, V^{n-1}) in the cells.
    struct CoupledLayout {
        VectorBlock D, Db, Df;    // x
        VectorBlock history[4];   // y, in the order of historyFields()
        int xSize = 0, ySize = 0;
    };
    CoupledLayout coupledLayout(bool transient) const;
    std::array<std::vector<Vec2>*, 4> historyFields() { return {&Dhist_.old, &Dhist_.oldOld, &Vhist_.old, &Vhist_.oldOld}; }
    AffineStep affineStep(bool transient);
    void packHistory(const CoupledLayout& L);
    void unpackUnknowns(const CoupledLayout& L, const Eigen::VectorXd& x);
    void unpackHistory(const CoupledLayout& L);
};

}  // namespace unifsi
