// Finite-volume operators, each written once.  As in OpenFOAM, `fvc::`
// (calculus) evaluates a term explicitly from the current field, and `fvm::`
// (matrix) returns the implicit FvMatrix of the term.
//
//   fvc::interpolate  linear face interpolation (boundary faces: boundary value)
//   fvc::grad         Gauss gradient, (1/V) sum_f phi_f S_f, using boundary values
//                     (axisymmetric: less phi_P e_r / r_P, mesh.hpp)
//   fvc::div          (1/V) sum_f F_f of a face flux F (the divergence theorem)
//   fvm::laplacian    div(Gamma grad phi): compact two-point normal gradient,
//                     over-relaxed, with the non-orthogonal part deferred
//   fvm::ddt/d2dt2    the time derivatives of time_scheme.hpp
//   fvm::div          convection by given face fluxes, upwind or linear (not symmetric)
#pragma once
#include "fv/fvmatrix.hpp"
#include "core/time_scheme.hpp"

namespace unifsi {

// How a boundary condition enters the compact normal gradient on a boundary
// face: snGrad(phi)_c = internal_c * phi_P,c + boundary_c (per component c).
// A value condition has internal = -1/dn; a gradient condition internal = 0.
template <class T>
struct BoundaryCoeffs {
    std::vector<T> internal, boundary;  // indexed by face - nInternalFaces
};

// Values a field takes on some internal faces in the Gauss gradient instead
// of its linear interpolate, seen from each side: at a material interface the
// displacement's one-sided reconstruction (the same from both sides), the
// pressure's own cell value (it jumps there).  No skewness correction on them.
template <class T>
struct FaceValues {
    const std::vector<int>* faces = nullptr;
    std::vector<T> owner, neighbour;  // per listed face
    bool empty() const { return !faces || faces->empty(); }
};

template <class T> using GradType = std::conditional_t<std::is_same<T, double>::value, Vec2, Tensor2>;

namespace fvc {

template <class T> std::vector<T> interpolate(const Mesh& m, const Field<T>& phi);
template <class T> std::vector<GradType<T>> interpolate(const Mesh& m, const std::vector<GradType<T>>& g,
                                                        const std::vector<GradType<T>>& boundary);
template <class T> std::vector<GradType<T>> grad(const Mesh& m, const Field<T>& phi);
// Divergence of a face flux (one value per face, area already included).
template <class T> std::vector<T> div(const Mesh& m, const std::vector<T>& faceFlux);
// The same into storage the caller keeps (no allocation once it has its size).
template <class T> void interpolate(const Mesh& m, const Field<T>& phi, std::vector<T>& out);
template <class T> void interpolate(const Mesh& m, const std::vector<GradType<T>>& g,
                                    const std::vector<GradType<T>>& boundary, std::vector<GradType<T>>& out);
template <class T> void grad(const Mesh& m, const Field<T>& phi, std::vector<GradType<T>>& out);
template <class T>
void grad(const Mesh& m, const Field<T>& phi, std::vector<GradType<T>>& out, const FaceValues<T>& given);
template <class T> void div(const Mesh& m, const std::vector<T>& faceFlux, std::vector<T>& out);
// The hoop strain D_r/r in each cell (axisymmetric; zeros in a planar mesh).
std::vector<double> hoopStrain(const Mesh& m, const Field<Vec2>& D);
// The face fluxes Gamma grad(phi).S of fvm::laplacian below, evaluated for phi.
std::vector<double> laplacianFlux(const Mesh& m, const std::vector<double>& GammaFace, const std::vector<double>& phi,
                                  const std::vector<Vec2>& gradPhi, const BoundaryCoeffs<double>& bc);

}  // namespace fvc

namespace fvm {

// div(Gamma grad phi) with Gamma given per face.  The non-orthogonal part
// k.grad(phi)_f (k = S - Delta, Delta = d |S|^2 / (d.S)) is explicit, from
// the interpolated gradient `gradPhi` (deferred correction).
template <class T>
FvMatrix<T> laplacian(const Mesh& m, const std::vector<double>& GammaFace,
                      const std::vector<GradType<T>>& gradPhi, const BoundaryCoeffs<T>& bc);

// div(F phi): convection by the face fluxes F (one per face, area included,
// owner -> neighbour), upwind -- the face takes the upstream cell's value, or
// the boundary value on an inflow boundary face.  First order; not symmetric
// (FvMatrix::lower).
template <class T>
FvMatrix<T> div(const Mesh& m, const std::vector<double>& F, const Field<T>& phi);
// The same with the face value `scheme` gives (linear: the interpolate, and
// the boundary value on every boundary face; second order), into storage.
template <class T>
void div(const Mesh& m, const std::vector<double>& F, const Field<T>& phi, Convection scheme, FvMatrix<T>& out,
         Assemble what = Assemble::whole);

// An implicit source coeff * phi (per unit volume).
template <class T>
FvMatrix<T> Sp(const Mesh& m, double coeff);

// rho * d(phi)/dt with the scheme's coefficients and the field's history.
template <class T>
FvMatrix<T> ddt(const Mesh& m, double rho, const TimeScheme& s, const History<T>& phi);
// The same with rho (or the source coefficient) per cell (several materials).
template <class T>
void ddt(const Mesh& m, const std::vector<double>& rho, const TimeScheme& s, const History<T>& phi, FvMatrix<T>& out,
         Assemble what = Assemble::whole);
template <class T>
void d2dt2(const Mesh& m, const std::vector<double>& rho, const TimeScheme& s, const History<T>& phi,
           const History<T>& dphidt, FvMatrix<T>& out, Assemble what = Assemble::whole);
template <class T>
void Sp(const Mesh& m, const std::vector<double>& coeff, FvMatrix<T>& out, Assemble what = Assemble::whole);
// rho * d2(phi)/dt2, as the time derivative of the time derivative.
template <class T>
FvMatrix<T> d2dt2(const Mesh& m, double rho, const TimeScheme& s, const History<T>& phi,
                  const History<T>& dphidt);

// The same terms into a matrix the caller keeps (overwritten; no allocation):
// whole, or their sources alone into a matrix that holds their coefficients
// from an earlier whole assembly (Assemble, fvmatrix.hpp).
template <class T>
void laplacian(const Mesh& m, const std::vector<double>& GammaFace, const std::vector<GradType<T>>& gradPhi,
               const BoundaryCoeffs<T>& bc, FvMatrix<T>& out, Assemble what = Assemble::whole);
template <class T> void Sp(const Mesh& m, double coeff, FvMatrix<T>& out, Assemble what = Assemble::whole);
template <class T>
void ddt(const Mesh& m, double rho, const TimeScheme& s, const History<T>& phi, FvMatrix<T>& out,
         Assemble what = Assemble::whole);
template <class T>
void d2dt2(const Mesh& m, double rho, const TimeScheme& s, const History<T>& phi, const History<T>& dphidt,
           FvMatrix<T>& out, Assemble what = Assemble::whole);

}  // namespace fvm

}  // namespace unifsi
