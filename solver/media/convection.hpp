// The convective term of a fluid's momentum (the paper's Eq. 2), where a scene
// asks for it (regions[].fluid.convection):
//
//   rho U.grad(U) = div(F U) - div(F) U,   F_f = rho_f U~_f . S_f,
//
// the non-conservative form (rho is the rho0 of the linearised Eq. 14; the
// conservative div(rho U U) differs from it by rho U div(U), of second order in
// an acoustic motion), with the face fluxes of the velocity extrapolated to
// t^{n+1}, U~ = 2 U^n - U^{n-1} (U^n on the first step).  The term is then
// linear in U^{n+1}: a step stays one linear system -- the same equations for
// the segregated loop and the coupled solve -- and second order in time.
// It acts on the faces between two convective cells and on the boundary faces
// of convective cells; a face with a solid (or with a fluid without convection)
// carries none: its velocity is the wall's, and with small displacements on a
// fixed grid the mass flux through it is of second order (solver/README.md,
// "Convection").
#pragma once
#include "media/materials.hpp"
#include "fv/operators.hpp"

namespace unifsi {

class ConvectionTerm {
public:
    ConvectionTerm(const Mesh& mesh, const Materials& mat);
    bool active() const { return scheme_ != Convection::none; }
    // The fluxes of the step about to be taken, from the velocity at its start
    // (U^n in the cells and on the boundary faces) and the one this object
    // was last given (U^{n-1}); `first`: no earlier level (a start from rest).
    void startStep(const VectorField& Un, bool first);
    // rho U.grad(U) as an implicit term in U (its boundary values: inflow and,
    // linear, every boundary face).
    void assemble(const VectorField& U, FvMatrix<Vec2>& out, Assemble what) const;

private:
    const Mesh& mesh_;
    Convection scheme_ = Convection::none;
    std::vector<double> rhoF_;          // rho on each convective face, 0 on the others
    std::vector<double> F_, Fnow_, Fold_;  // the step's fluxes; those of U^n and of U^{n-1}
    std::vector<double> divF_;          // -div(F) per cell (the non-conservative part)
    bool haveOld_ = false;
    void fluxOf(const VectorField& U, std::vector<double>& F) const;
};

}  // namespace unifsi
