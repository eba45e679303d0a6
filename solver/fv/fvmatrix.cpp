#include "fv/fvmatrix.hpp"
#include <cmath>

namespace unifsi {

template <class T>
std::vector<T> FvMatrix<T>::residual(const std::vector<T>& phi) const {
    std::vector<T> r;
    residual(phi, r);
    return r;
}

template <class T>
void FvMatrix<T>::residual(const std::vector<T>& phi, std::vector<T>& r) const {
    const Mesh& m = *mesh_;
    r.resize(source.size());
    for (size_t i = 0; i < r.size(); ++i) {
        if constexpr (std::is_same<T, double>::value) r[i] = source[i] - diag[i] * phi[i];
        else r[i] = source[i] - diag[i].cwiseProduct(phi[i]);
    }
    if (symmetric())
        for (int f = 0; f < m.nInternalFaces(); ++f) {
            int P = m.owner[f], N = m.neighbour[f];
            r[P] -= off[f] * phi[N];
            r[N] -= off[f] * phi[P];
        }
    else
        for (int f = 0; f < m.nInternalFaces(); ++f) {
            int P = m.owner[f], N = m.neighbour[f];
            r[P] -= off[f] * phi[N];
            r[N] -= lower[f] * phi[P];
        }
}

template <class T>
std::vector<T> FvMatrix<T>::value(const std::vector<T>& phi) const {
    std::vector<T> r;
    value(phi, r);
    return r;
}

template <class T>
void FvMatrix<T>::value(const std::vector<T>& phi, std::vector<T>& r) const {
    residual(phi, r);
    for (size_t i = 0; i < r.size(); ++i) r[i] = -r[i] / mesh_->V[i];
}

template <class T>
std::vector<T> FvMatrix<T>::H(const std::vector<T>& phi) const {
    std::vector<T> h;
    H(phi, h);
    return h;
}

template <class T>
void FvMatrix<T>::H(const std::vector<T>& phi, std::vector<T>& h) const {
    residual(phi, h);
    for (size_t i = 0; i < h.size(); ++i) {
        if constexpr (std::is_same<T, double>::value) h[i] += diag[i] * phi[i];
        else h[i] += diag[i].cwiseProduct(phi[i]);
    }
}

template <class T>
FvMatrix<T> FvMatrix<T>::substitute(const std::vector<T>& phi0, double s) const {
    FvMatrix M(*mesh_);
    substitute(phi0, s, M);
    return M;
}

template <class T>
void FvMatrix<T>::substitute(const std::vector<T>& phi0, double s, FvMatrix& M, Assemble what) const {
    // A (phi0 + s psi) - b = (s A) psi - (b - A phi0)
    residual(phi0, M.source);
    if (what == Assemble::sourcesOnly) return;
    M.diag = diag;
    M.off = off;
    M.lower = lower;
    for (auto& d : M.diag) d *= s;
    for (auto& a : M.off) a *= s;
    for (auto& a : M.lower) a *= s;
}

template <class T>
double FvMatrix<T>::solve(std::vector<T>& phi, std::vector<LinearSolver>& solvers) const {
    const Mesh& m = *mesh_;
    const int n = m.nCells();
    constexpr int nc = nComponents<T>();
    if (static_cast<int>(solvers.size()) != nc) throw std::logic_error("FvMatrix::solve: one solver per component");

    // Normalised initial residual, per component.  (Work storage kept between
    // calls: no allocation in a time loop.)
    static thread_local std::vector<T> r;
    static thread_local std::vector<double> rowSum;
    residual(phi, r);
    double res[nc], norm[nc], largest = 0.0;
    for (int c = 0; c < nc; ++c) {
        double mean = 0.0;
        for (int i = 0; i < n; ++i) mean += comp(phi[i], c);
        mean /= n;
        // A * mean: the row sums times the mean
        rowSum.resize(n);
        for (int i = 0; i < n; ++i) rowSum[i] = comp(diag[i], c);
        for (int f = 0; f < m.nInternalFaces(); ++f) { rowSum[m.owner[f]] += off[f]; rowSum[m.neighbour[f]] += lowerOf(f); }
        res[c] = 0.0, norm[c] = 0.0;
        for (int i = 0; i < n; ++i) {
            double Ax = comp(source[i], c) - comp(r[i], c), Am = rowSum[i] * mean;
            res[c] += std::abs(comp(r[i], c));
            norm[c] += std::abs(Ax - Am) + std::abs(comp(source[i], c) - Am);
        }
        largest = std::max(largest, norm[c]);
    }
    // A component that is zero in the answer (D_y of a bar in tension) has
    // only round-off in its residual and its scale alike: judged on its own
    // its ratio is O(1) for ever.  Its scale is floored at a small fraction
    // of the largest component's.
    constexpr double kComponentScaleFloor = 1e-6;
    double worst = 0.0;
    for (int c = 0; c < nc; ++c) {
        const double scale = std::max(norm[c], kComponentScaleFloor * largest);
        double ratio = scale > 1e-300 ? res[c] / scale : (res[c] > 0 ? 1.0 : 0.0);
        if (!std::isfinite(ratio)) return ratio;  // the caller stops the run
        worst = std::max(worst, ratio);
    }

    solveOnly(phi, solvers);
    return worst;
}

template <class T>
void FvMatrix<T>::solveOnly(std::vector<T>& phi, std::vector<LinearSolver>& solvers) const {
    const Mesh& m = *mesh_;
    const int n = m.nCells();
    constexpr int nc = nComponents<T>();
    if (static_cast<int>(solvers.size()) != nc) throw std::logic_error("FvMatrix::solve: one solver per component");
    static thread_local std::vector<double> d;
    static thread_local Eigen::VectorXd b, x;
    d.resize(n);
    b.resize(n);
    x.resize(n);
    for (int c = 0; c < nc; ++c) {
        for (int i = 0; i < n; ++i) { d[i] = comp(diag[i], c); b[i] = comp(source[i], c); x[i] = comp(phi[i], c); }
        solvers[c].solve(d, off, m.owner, m.neighbour, b, x, symmetric() ? nullptr : &lower);
        for (int i = 0; i < n; ++i) comp(phi[i], c) = x[i];
    }
}

template class FvMatrix<double>;
template class FvMatrix<Vec2>;

}  // namespace unifsi
