// The finite-volume matrix of one (scalar or vector) equation, in integrated
// form: a term T is stored as the affine map  T(phi) = A phi - b, with A's
// off-diagonal shared by all components (one coefficient per internal face
// and side), so that a vector equation is solved component by component --
// the segregated approach of the paper.  A is symmetric (diffusion, the
// time derivatives: one coefficient per face, `off`) unless a term made it
// otherwise (convection, a one-sided closure: `lower` then holds the
// coefficient of phi_P in row N, and `off` that of phi_N in row P).  `lhs == rhs` gives the
// matrix of lhs - rhs, whose solution is A phi = b.
#pragma once
#include "linalg/linear_solver.hpp"
#include "core/mesh.hpp"
#include <cmath>

namespace unifsi {

// Component access for double and Vec2, so that one template serves both.
inline double& comp(double& x, int) { return x; }
inline double comp(const double& x, int) { return x; }
inline double& comp(Vec2& x, int c) { return x[c]; }
inline double comp(const Vec2& x, int c) { return x[c]; }
template <class T> constexpr int nComponents() { return std::is_same<T, double>::value ? 1 : 2; }
template <class T> T ones() { if constexpr (std::is_same<T, double>::value) return 1.0; else return Vec2(1.0, 1.0); }
template <class T> T zero() { if constexpr (std::is_same<T, double>::value) return 0.0; else return Vec2::Zero(); }

// What an assembly into a matrix the caller keeps writes.  A term's
// coefficients depend on the mesh, the material, the time step and the scheme
// only, its sources on the fields too; so a segregated loop assembles `whole`
// at its first loop for a time step size and scheme and `sourcesOnly` at every
// later one: diag, off and lower are then left as they are (they hold this
// same term's coefficients already) and only the source is written.
enum class Assemble { whole, sourcesOnly };

template <class T>
class FvMatrix {
    const Mesh* mesh_;

public:
    explicit FvMatrix(const Mesh& mesh)
        : mesh_(&mesh), diag(mesh.nCells(), zero<T>()), off(mesh.nInternalFaces(), 0.0),
          source(mesh.nCells(), zero<T>()) {}

    const Mesh& mesh() const { return *mesh_; }
    std::vector<T> diag;      // per cell and component
    std::vector<double> off;    // per internal face: coefficient of phi_N in row P (and of phi_P in row N if symmetric)
    std::vector<double> lower;  // empty: symmetric; else per internal face the coefficient of phi_P in row N
    bool symmetric() const { return lower.empty(); }
    // The coefficient of phi_P in row N of face f
    double lowerOf(int f) const { return lower.empty() ? off[f] : lower[f]; }
    std::vector<T> source;    // b

    FvMatrix& operator+=(const FvMatrix& o) { return add(o, 1.0); }
    FvMatrix& operator-=(const FvMatrix& o) { return add(o, -1.0); }
    FvMatrix& operator*=(double s) { return scale(s); }
    // this *= s
    FvMatrix& scale(double s, Assemble what = Assemble::whole) {
        for (auto& b : source) b *= s;
        if (what == Assemble::sourcesOnly) return *this;
        for (auto& d : diag) d *= s;
        for (double& a : off) a *= s;
        for (double& a : lower) a *= s;
        return *this;
    }
    // this += sign o, sign = +1 or -1
    FvMatrix& add(const FvMatrix& o, double sign, Assemble what = Assemble::whole) {
        if (sign == 1.0) for (size_t i = 0; i < source.size(); ++i) source[i] += o.source[i];
        else for (size_t i = 0; i < source.size(); ++i) source[i] -= o.source[i];
        if (what == Assemble::sourcesOnly) return *this;
        if (!o.symmetric()) makeNonSymmetric();  // before off changes: lower starts as this off
        if (sign == 1.0) {
            for (size_t i = 0; i < diag.size(); ++i) diag[i] += o.diag[i];
            for (size_t f = 0; f < off.size(); ++f) off[f] += o.off[f];
        } else {
            for (size_t i = 0; i < diag.size(); ++i) diag[i] -= o.diag[i];
            for (size_t f = 0; f < off.size(); ++f) off[f] -= o.off[f];
        }
        if (!symmetric())
            for (size_t f = 0; f < lower.size(); ++f) lower[f] += sign * o.lowerOf(static_cast<int>(f));
        return *this;
    }
    // o into the storage this matrix has (no allocation once it has its size).
    void assign(const FvMatrix& o, Assemble what = Assemble::whole) {
        source = o.source;
        if (what == Assemble::sourcesOnly) return;
        diag = o.diag;
        off = o.off;
        lower = o.lower;
    }
    // Adding an explicit volume-averaged field f: the term becomes A phi - b + V f.
    FvMatrix& operator+=(const std::vector<T>& f) {
        for (size_t i = 0; i < source.size(); ++i) source[i] -= f[i] * mesh_->V[i];
        return *this;
    }
    FvMatrix& operator-=(const std::vector<T>& f) {
        for (size_t i = 0; i < source.size(); ++i) source[i] += f[i] * mesh_->V[i];
        return *this;
    }

    // Every coefficient and source to zero (the storage is kept).
    void clear(Assemble what = Assemble::whole) {
        source.assign(mesh_->nCells(), zero<T>());
        if (what == Assemble::sourcesOnly) return;
        diag.assign(mesh_->nCells(), zero<T>());
        off.assign(mesh_->nInternalFaces(), 0.0);
        lower.clear();
    }
    // From now on the matrix holds its lower coefficients apart (a symmetric
    // one keeps its values).
    void makeNonSymmetric() {
        if (lower.empty()) lower = off;
    }
    std::vector<T> residual(const std::vector<T>& phi) const;  // b - A phi
    std::vector<T> value(const std::vector<T>& phi) const;     // (A phi - b)/V: the term per unit volume
    // The same into storage the caller keeps (no allocation once it has its size).
    void residual(const std::vector<T>& phi, std::vector<T>& out) const;
    void value(const std::vector<T>& phi, std::vector<T>& out) const;
    void H(const std::vector<T>& phi, std::vector<T>& out) const;
    void substitute(const std::vector<T>& phi0, double s, FvMatrix& out, Assemble what = Assemble::whole) const;
    // H(phi) = b - (A - diag) phi: the neighbour and source part of the
    // equation a_P phi_P = H (Eq. 15 of the paper)
    std::vector<T> H(const std::vector<T>& phi) const;
    // The matrix of this term for phi = phi0 + s*psi, as a term in psi.
    FvMatrix substitute(const std::vector<T>& phi0, double s) const;

    // Solve A phi = b for every component, each with its own solver (whose
    // factorisation is reused while that component's matrix is unchanged).
    // Returns the largest normalised initial residual (OpenFOAM's definition:
    // sum|b - A phi| / sum(|A phi - A mean| + |b - A mean|)).
    double solve(std::vector<T>& phi, std::vector<LinearSolver>& solvers) const;
    // The same without the residual (the pressure corrections do not use it).
    void solveOnly(std::vector<T>& phi, std::vector<LinearSolver>& solvers) const;

};

// What a segregated loop's coefficients were assembled for (the time step's
// coefficients, and whether inertia enters): equal keys, the same matrices.
// Never equal before the first assembly (NaN).
struct AssemblyKey {
    double dt = NAN, c = NAN;
    bool inertia = false;
    bool operator==(const AssemblyKey& o) const { return dt == o.dt && c == o.c && inertia == o.inertia; }
};

template <class T> FvMatrix<T> operator+(FvMatrix<T> a, const FvMatrix<T>& b) { return a += b; }
template <class T> FvMatrix<T> operator-(FvMatrix<T> a, const FvMatrix<T>& b) { return a -= b; }
template <class T> FvMatrix<T> operator*(double s, FvMatrix<T> a) { return a *= s; }
template <class T> FvMatrix<T> operator+(FvMatrix<T> a, const std::vector<T>& f) { return a += f; }
template <class T> FvMatrix<T> operator-(FvMatrix<T> a, const std::vector<T>& f) { return a -= f; }
// The equation  lhs == rhs
template <class T> FvMatrix<T> operator==(FvMatrix<T> a, const FvMatrix<T>& b) { return a -= b; }
template <class T> FvMatrix<T> operator==(FvMatrix<T> a, const std::vector<T>& f) { return a -= f; }

}  // namespace unifsi
