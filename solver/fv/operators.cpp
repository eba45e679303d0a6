#include "fv/operators.hpp"

namespace unifsi {

const char* schemeName(Scheme s) { return s == Scheme::euler ? "euler" : "bdf2"; }

namespace {
// The over-relaxed split of an internal face's area vector (Mesh::compact, Mesh::k).
struct FaceSplit {
    double compact;
    const Vec2& k;
};
inline FaceSplit overRelaxed(const Mesh& m, int f) { return {m.compact[f], m.k[f]}; }

// phi_f (x) S_f: a vector for a scalar phi, a tensor (U S^T) for a vector.
inline Vec2 outer(double phi, const Vec2& S) { return phi * S; }
inline Tensor2 outer(const Vec2& U, const Vec2& S) { return U * S.transpose(); }
}  // namespace

namespace fvc {

template <class T>
void interpolate(const Mesh& m, const Field<T>& phi, std::vector<T>& f) {
    f.resize(m.nFaces());
    for (int i = 0; i < m.nInternalFaces(); ++i)
        f[i] = m.w[i] * phi.cells[m.owner[i]] + (1.0 - m.w[i]) * phi.cells[m.neighbour[i]];
    for (int i = m.nInternalFaces(); i < m.nFaces(); ++i) f[i] = phi.boundary[i - m.nInternalFaces()];
}
template <class T>
std::vector<T> interpolate(const Mesh& m, const Field<T>& phi) {
    std::vector<T> f;
    interpolate(m, phi, f);
    return f;
}

template <class T>
void interpolate(const Mesh& m, const std::vector<GradType<T>>& g, const std::vector<GradType<T>>& boundary,
                 std::vector<GradType<T>>& f) {
    f.resize(m.nFaces());
    for (int i = 0; i < m.nInternalFaces(); ++i)
        f[i] = m.w[i] * g[m.owner[i]] + (1.0 - m.w[i]) * g[m.neighbour[i]];
    for (int i = m.nInternalFaces(); i < m.nFaces(); ++i) f[i] = boundary[i - m.nInternalFaces()];
}
template <class T>
std::vector<GradType<T>> interpolate(const Mesh& m, const std::vector<GradType<T>>& g,
                                     const std::vector<GradType<T>>& boundary) {
    std::vector<GradType<T>> f;
    interpolate<T>(m, g, boundary, f);
    return f;
}

namespace {
// Axisymmetric: the faces' sum is that of the volume of revolution, whose
// wedge sides (normals -e_r, area A per radian) are not faces of the mesh:
// int grad(phi) dV = sum_f phi_f S_f - e_r int phi 2 pi dA, the last term
// phi_P e_r V/r_P (exact for linear fields on parallelogram cells; on others
// the midpoint face values miss dphi dr L/12 per edge: second order).
template <class T>
void gaussGrad(const Mesh& m, const std::vector<T>& cells, const std::vector<T>& phiF, std::vector<GradType<T>>& g,
               const FaceValues<T>* given) {
    g.assign(m.nCells(), GradType<T>::Zero());
    for (int f = 0; f < m.nInternalFaces(); ++f) {
        GradType<T> flux = outer(phiF[f], m.Sf[f]);
        g[m.owner[f]] += flux;
        g[m.neighbour[f]] -= flux;
    }
    if (given && !given->empty())
        for (size_t k = 0; k < given->faces->size(); ++k) {
            const int f = (*given->faces)[k];
            g[m.owner[f]] += outer(given->owner[k], m.Sf[f]) - outer(phiF[f], m.Sf[f]);
            g[m.neighbour[f]] -= outer(given->neighbour[k], m.Sf[f]) - outer(phiF[f], m.Sf[f]);
        }
    for (int f = m.nInternalFaces(); f < m.nFaces(); ++f) g[m.owner[f]] += outer(phiF[f], m.Sf[f]);
    for (int i = 0; i < m.nCells(); ++i) g[i] /= m.V[i];
    if (m.axisymmetric())
        for (int i = 0; i < m.nCells(); ++i) g[i] -= outer(cells[i], Vec2(1.0 / Mesh::radius(m.C[i]), 0.0));
}

// Gauss gradient with a skewness correction: the linear interpolate lies on
// the line P-N, not at the face centre; moving it there with the first
// gradient, phi_f += grad(phi)_f . skew, and summing again keeps the
// gradient consistent (and the scheme second order) on skewed grids.
template <class T>
void gradWith(const Mesh& m, const Field<T>& phi, std::vector<GradType<T>>& g, const FaceValues<T>* given) {
    static thread_local std::vector<T> phiF;  // kept between calls: no allocation in a time loop
    interpolate(m, phi, phiF);
    if (given && !given->empty())  // the given values replace the interpolate (and take no skew correction)
        for (size_t k = 0; k < given->faces->size(); ++k) phiF[(*given->faces)[k]] = given->owner[k];
    gaussGrad(m, phi.cells, phiF, g, given);
    if (!m.skewed()) return;
    static thread_local std::vector<char> fixed;
    fixed.assign(m.nInternalFaces(), 0);
    if (given && !given->empty())
        for (int f : *given->faces) fixed[f] = 1;
    for (int f = 0; f < m.nInternalFaces(); ++f) {
        if (fixed[f]) continue;
        GradType<T> gf = m.w[f] * g[m.owner[f]] + (1.0 - m.w[f]) * g[m.neighbour[f]];
        if constexpr (std::is_same<T, double>::value) phiF[f] += gf.dot(m.skew[f]);
        else phiF[f] += gf * m.skew[f];
    }
    gaussGrad(m, phi.cells, phiF, g, given);
}
}  // namespace

template <class T>
void grad(const Mesh& m, const Field<T>& phi, std::vector<GradType<T>>& g) {
    gradWith<T>(m, phi, g, nullptr);
}
template <class T>
void grad(const Mesh& m, const Field<T>& phi, std::vector<GradType<T>>& g, const FaceValues<T>& given) {
    gradWith<T>(m, phi, g, &given);
}
template <class T>
std::vector<GradType<T>> grad(const Mesh& m, const Field<T>& phi) {
    std::vector<GradType<T>> g;
    grad(m, phi, g);
    return g;
}

template <class T>
void div(const Mesh& m, const std::vector<T>& F, std::vector<T>& d) {
    d.assign(m.nCells(), zero<T>());
    for (int f = 0; f < m.nInternalFaces(); ++f) {
        d[m.owner[f]] += F[f];
        d[m.neighbour[f]] -= F[f];
    }
    for (int f = m.nInternalFaces(); f < m.nFaces(); ++f) d[m.owner[f]] += F[f];
    for (int i = 0; i < m.nCells(); ++i) d[i] /= m.V[i];
}
template <class T>
std::vector<T> div(const Mesh& m, const std::vector<T>& F) {
    std::vector<T> d;
    div(m, F, d);
    return d;
}

std::vector<double> hoopStrain(const Mesh& m, const Field<Vec2>& D) {
    std::vector<double> h(m.nCells(), 0.0);
    if (m.axisymmetric())
        for (int i = 0; i < m.nCells(); ++i) h[i] = D.cells[i].x() / Mesh::radius(m.C[i]);
    return h;
}

std::vector<double> laplacianFlux(const Mesh& m, const std::vector<double>& Gamma, const std::vector<double>& phi,
                                  const std::vector<Vec2>& gradPhi, const BoundaryCoeffs<double>& bc) {
    std::vector<double> F(m.nFaces());
    for (int f = 0; f < m.nInternalFaces(); ++f) {
        int P = m.owner[f], N = m.neighbour[f];
        const FaceSplit fs = overRelaxed(m, f);
        Vec2 gf = m.w[f] * gradPhi[P] + (1.0 - m.w[f]) * gradPhi[N];
        F[f] = Gamma[f] * (fs.compact * (phi[N] - phi[P]) + gf.dot(fs.k));
    }
    for (int f = m.nInternalFaces(); f < m.nFaces(); ++f) {
        int b = f - m.nInternalFaces();
        F[f] = Gamma[f] * m.magSf[f] * (bc.internal[b] * phi[m.owner[f]] + bc.boundary[b]);
    }
    return F;
}

}  // namespace fvc

namespace fvm {

template <class T>
void Sp(const Mesh& m, double coeff, FvMatrix<T>& M, Assemble what) {
    M.clear(what);
    if (what == Assemble::sourcesOnly) return;
    for (int i = 0; i < m.nCells(); ++i) M.diag[i] = coeff * m.V[i] * ones<T>();
}
template <class T>
FvMatrix<T> Sp(const Mesh& m, double coeff) {
    FvMatrix<T> M(m);
    Sp(m, coeff, M);
    return M;
}
template <class T>
void Sp(const Mesh& m, const std::vector<double>& coeff, FvMatrix<T>& M, Assemble what) {
    M.clear(what);
    if (what == Assemble::sourcesOnly) return;
    for (int i = 0; i < m.nCells(); ++i) M.diag[i] = coeff[i] * m.V[i] * ones<T>();
}
template void Sp(const Mesh&, const std::vector<double>&, FvMatrix<double>&, Assemble);
template void Sp(const Mesh&, const std::vector<double>&, FvMatrix<Vec2>&, Assemble);
template FvMatrix<double> Sp(const Mesh&, double);
template FvMatrix<Vec2> Sp(const Mesh&, double);
template void Sp(const Mesh&, double, FvMatrix<double>&, Assemble);

template <class T>
FvMatrix<T> laplacian(const Mesh& m, const std::vector<double>& Gamma,
                      const std::vector<GradType<T>>& gradPhi, const BoundaryCoeffs<T>& bc) {
    FvMatrix<T> M(m);
    laplacian(m, Gamma, gradPhi, bc, M);
    return M;
}

template <class T>
void laplacian(const Mesh& m, const std::vector<double>& Gamma, const std::vector<GradType<T>>& gradPhi,
               const BoundaryCoeffs<T>& bc, FvMatrix<T>& M, Assemble what) {
    M.clear(what);
    const T one = ones<T>();
    const bool coefficients = what == Assemble::whole;
    // (With the coefficients kept, an orthogonal mesh leaves nothing to do on internal faces.)
    const int nInternal = coefficients || m.nonOrthogonal() ? m.nInternalFaces() : 0;
    for (int f = 0; f < nInternal; ++f) {
        const FaceSplit fs = overRelaxed(m, f);
        int P = m.owner[f], N = m.neighbour[f];
        if (coefficients) {
            double a = Gamma[f] * fs.compact;  // orthogonal part, over-relaxed
            M.off[f] += a;
            M.diag[P] -= a * one;
            M.diag[N] -= a * one;
        }
        // Deferred non-orthogonal correction: Gamma k.grad(phi)_f, explicit.
        if (m.hasNonOrthogonalPart(f)) {
            GradType<T> gf = m.w[f] * gradPhi[P] + (1.0 - m.w[f]) * gradPhi[N];
            T corr;
            if constexpr (std::is_same<T, double>::value) corr = Gamma[f] * gf.dot(fs.k);
            else corr = Gamma[f] * (gf * fs.k);
            M.source[P] -= corr;
            M.source[N] += corr;
        }
    }
    // Boundary faces: Gamma |S| snGrad, with snGrad linearised by the condition.
    for (int f = m.nInternalFaces(); f < m.nFaces(); ++f) {
        int b = f - m.nInternalFaces(), P = m.owner[f];
        double a = Gamma[f] * m.magSf[f];
        if (coefficients) M.diag[P] += a * bc.internal[b];
        M.source[P] -= a * bc.boundary[b];
    }
}

template <class T>
void ddt(const Mesh& m, double rho, const TimeScheme& s, const History<T>& phi, FvMatrix<T>& M, Assemble what) {
    M.clear(what);
    const T one = ones<T>();
    for (int i = 0; i < m.nCells(); ++i) {
        if (what == Assemble::whole) M.diag[i] = rho * m.V[i] * s.c0() * one;
        M.source[i] = -rho * m.V[i] * phi.explicitPart(s, i);
    }
}
template <class T>
void ddt(const Mesh& m, const std::vector<double>& rho, const TimeScheme& s, const History<T>& phi, FvMatrix<T>& M,
         Assemble what) {
    M.clear(what);
    const T one = ones<T>();
    for (int i = 0; i < m.nCells(); ++i) {
        if (what == Assemble::whole) M.diag[i] = rho[i] * m.V[i] * s.c0() * one;
        M.source[i] = -rho[i] * m.V[i] * phi.explicitPart(s, i);
    }
}
template <class T>
FvMatrix<T> ddt(const Mesh& m, double rho, const TimeScheme& s, const History<T>& phi) {
    FvMatrix<T> M(m);
    ddt(m, rho, s, phi, M);
    return M;
}

template <class T>
FvMatrix<T> d2dt2(const Mesh& m, double rho, const TimeScheme& s, const History<T>& phi,
                  const History<T>& rate) {
    FvMatrix<T> M(m);
    d2dt2(m, rho, s, phi, rate, M);
    return M;
}

template <class T>
void d2dt2(const Mesh& m, double rho, const TimeScheme& s, const History<T>& phi, const History<T>& rate,
           FvMatrix<T>& M, Assemble what) {
    // a = accelCoeff (rateCoeff phi + rateExplicit) + accelExplicit
    M.clear(what);
    const T one = ones<T>();
    const SecondDerivative k = SecondDerivative::of(s);
    for (int i = 0; i < m.nCells(); ++i) {
        if (what == Assemble::whole) M.diag[i] = rho * m.V[i] * k.accelCoeff * k.rateCoeff * one;
        M.source[i] = -rho * m.V[i] *
                      (k.accelCoeff * SecondDerivative::rateExplicit(s, phi, rate, i) + SecondDerivative::accelExplicit(s, rate, i));
    }
}

template <class T>
void d2dt2(const Mesh& m, const std::vector<double>& rho, const TimeScheme& s, const History<T>& phi,
           const History<T>& rate, FvMatrix<T>& M, Assemble what) {
    M.clear(what);
    const T one = ones<T>();
    const SecondDerivative k = SecondDerivative::of(s);
    for (int i = 0; i < m.nCells(); ++i) {
        if (what == Assemble::whole) M.diag[i] = rho[i] * m.V[i] * k.accelCoeff * k.rateCoeff * one;
        M.source[i] = -rho[i] * m.V[i] *
                      (k.accelCoeff * SecondDerivative::rateExplicit(s, phi, rate, i) + SecondDerivative::accelExplicit(s, rate, i));
    }
}
template void ddt(const Mesh&, const std::vector<double>&, const TimeScheme&, const History<Vec2>&, FvMatrix<Vec2>&,
                  Assemble);
template void d2dt2(const Mesh&, const std::vector<double>&, const TimeScheme&, const History<Vec2>&,
                    const History<Vec2>&, FvMatrix<Vec2>&, Assemble);

template <class T>
void div(const Mesh& m, const std::vector<double>& F, const Field<T>& phi, Convection scheme, FvMatrix<T>& M,
         Assemble what) {
    M.clear(what);
    if (what == Assemble::whole) M.makeNonSymmetric();
    const T one = ones<T>();
    const bool upwind = scheme == Convection::upwind;
    if (what == Assemble::whole)
        for (int f = 0; f < m.nInternalFaces(); ++f) {
            const int P = m.owner[f], N = m.neighbour[f];
            // phi_f = wP phi_P + (1 - wP) phi_N: upwind wP = 1 (F >= 0) or 0, linear the interpolation weight
            const double wP = upwind ? (F[f] >= 0 ? 1.0 : 0.0) : m.w[f];
            M.diag[P] += F[f] * wP * one;
            M.off[f] += F[f] * (1.0 - wP);
            M.lower[f] -= F[f] * wP;
            M.diag[N] -= F[f] * (1.0 - wP) * one;
        }
    for (int f = m.nInternalFaces(); f < m.nFaces(); ++f) {
        const int P = m.owner[f];
        if (upwind && F[f] >= 0) {  // outflow: the cell's value
            if (what == Assemble::whole) M.diag[P] += F[f] * one;
        } else {  // inflow, or a linear face value: the boundary value
            M.source[P] -= F[f] * phi.boundary[f - m.nInternalFaces()];
        }
    }
}
template <class T>
FvMatrix<T> div(const Mesh& m, const std::vector<double>& F, const Field<T>& phi) {
    FvMatrix<T> M(m);
    div(m, F, phi, Convection::upwind, M, Assemble::whole);
    return M;
}
template void div(const Mesh&, const std::vector<double>&, const VectorField&, Convection, FvMatrix<Vec2>&, Assemble);
template FvMatrix<double> div(const Mesh&, const std::vector<double>&, const ScalarField&);
template FvMatrix<Vec2> div(const Mesh&, const std::vector<double>&, const VectorField&);

template FvMatrix<double> laplacian(const Mesh&, const std::vector<double>&,
                                    const std::vector<Vec2>&, const BoundaryCoeffs<double>&);
template FvMatrix<Vec2> laplacian(const Mesh&, const std::vector<double>&,
                                  const std::vector<Tensor2>&, const BoundaryCoeffs<Vec2>&);
template FvMatrix<double> ddt(const Mesh&, double, const TimeScheme&, const History<double>&);
template FvMatrix<Vec2> ddt(const Mesh&, double, const TimeScheme&, const History<Vec2>&);
template FvMatrix<Vec2> d2dt2(const Mesh&, double, const TimeScheme&, const History<Vec2>&, const History<Vec2>&);
template void laplacian(const Mesh&, const std::vector<double>&, const std::vector<Vec2>&, const BoundaryCoeffs<double>&,
                        FvMatrix<double>&, Assemble);
template void laplacian(const Mesh&, const std::vector<double>&, const std::vector<Tensor2>&, const BoundaryCoeffs<Vec2>&,
                        FvMatrix<Vec2>&, Assemble);
template void ddt(const Mesh&, double, const TimeScheme&, const History<Vec2>&, FvMatrix<Vec2>&, Assemble);
template void d2dt2(const Mesh&, double, const TimeScheme&, const History<Vec2>&, const History<Vec2>&, FvMatrix<Vec2>&,
                    Assemble);

}  // namespace fvm

namespace fvc {
template std::vector<double> interpolate(const Mesh&, const ScalarField&);
template std::vector<Vec2> interpolate(const Mesh&, const VectorField&);
template std::vector<Vec2> interpolate<double>(const Mesh&, const std::vector<Vec2>&, const std::vector<Vec2>&);
template std::vector<Tensor2> interpolate<Vec2>(const Mesh&, const std::vector<Tensor2>&, const std::vector<Tensor2>&);
template std::vector<Vec2> grad(const Mesh&, const ScalarField&);
template std::vector<Tensor2> grad(const Mesh&, const VectorField&);
template std::vector<double> div(const Mesh&, const std::vector<double>&);
template std::vector<Vec2> div(const Mesh&, const std::vector<Vec2>&);
template void interpolate<Vec2>(const Mesh&, const std::vector<Tensor2>&, const std::vector<Tensor2>&, std::vector<Tensor2>&);
template void grad(const Mesh&, const ScalarField&, std::vector<Vec2>&);
template void grad(const Mesh&, const VectorField&, std::vector<Tensor2>&);
template void grad(const Mesh&, const ScalarField&, std::vector<Vec2>&, const FaceValues<double>&);
template void grad(const Mesh&, const VectorField&, std::vector<Tensor2>&, const FaceValues<Vec2>&);
template void div(const Mesh&, const std::vector<double>&, std::vector<double>&);
template void div(const Mesh&, const std::vector<Vec2>&, std::vector<Vec2>&);
}  // namespace fvc

}  // namespace unifsi
