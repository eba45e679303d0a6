#include "band_lu.hpp"
#include <algorithm>
#include <cmath>
#include <cstddef>

// The sweeps are compiled for the widest vector unit the machine has, chosen
// when the program starts (GCC function multi-versioning): the same binary
// runs everywhere, and the arithmetic is the same axpys in every version.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define UNIFSI_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define UNIFSI_VECTOR_CLONES
#endif

namespace unifsi {

namespace {

// Right-looking elimination on column-major band storage.
UNIFSI_VECTOR_CLONES
bool eliminate(int n, int kl, int ku, double* __restrict ab, const double* colMax, double tol) {
    const int ld = kl + ku + 1;
    for (int k = 0; k < n; ++k) {
        double* ck = ab + static_cast<size_t>(ld) * k;
        const double pivot = ck[ku];
        if (!(std::abs(pivot) > tol * colMax[k])) return false;
        const int rows = std::min(kl, n - 1 - k);
        double* l = ck + ku + 1;  // a(k+1 .. k+rows, k)
        const double inv = 1.0 / pivot;
        for (int t = 0; t < rows; ++t) l[t] *= inv;
        const int cols = std::min(ku, n - 1 - k);
        for (int c = 1; c <= cols; ++c) {
            double* cj = ab + static_cast<size_t>(ld) * (k + c);
            double* a = cj + ku - c;  // a(k, k+c); below it a(k+1 .., k+c)
            const double f = a[0];
            if (f == 0.0) continue;
            for (int t = 0; t < rows; ++t) a[1 + t] -= f * l[t];
        }
    }
    return true;
}

UNIFSI_VECTOR_CLONES
void sweeps(int n, int kl, int ku, const double* __restrict ab, double* __restrict x) {
    const int ld = kl + ku + 1;
    for (int k = 0; k < n; ++k) {  // L (unit diagonal)
        const double xk = x[k];
        if (xk == 0.0) continue;
        const int rows = std::min(kl, n - 1 - k);
        const double* l = ab + static_cast<size_t>(ld) * k + ku + 1;
        double* y = x + k + 1;
        for (int t = 0; t < rows; ++t) y[t] -= xk * l[t];
    }
    for (int k = n - 1; k >= 0; --k) {  // U
        const double* ck = ab + static_cast<size_t>(ld) * k;
        const double xk = x[k] / ck[ku];
        x[k] = xk;
        if (xk == 0.0) continue;
        const int rows = std::min(ku, k);
        const double* u = ck + ku - rows;  // a(k-rows .. k-1, k)
        double* y = x + k - rows;
        for (int t = 0; t < rows; ++t) y[t] -= xk * u[t];
    }
}

}  // namespace

void BandLU::bandwidth(const Eigen::SparseMatrix<double>& A, int& lower, int& upper) {
    lower = upper = 0;
    for (int j = 0; j < A.outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
            lower = std::max(lower, static_cast<int>(it.row()) - j);
            upper = std::max(upper, j - static_cast<int>(it.row()));
        }
}

bool BandLU::factor(const Eigen::SparseMatrix<double>& A, double pivotTolerance) {
    n_ = static_cast<int>(A.rows());
    bandwidth(A, kl_, ku_);
    const int ld = kl_ + ku_ + 1;
    ab_.assign(static_cast<size_t>(ld) * n_, 0.0);
    std::vector<double> colMax(n_, 0.0);
    for (int j = 0; j < A.outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
            ab_[static_cast<size_t>(ku_ + it.row() - j) + static_cast<size_t>(ld) * j] = it.value();
            colMax[j] = std::max(colMax[j], std::abs(it.value()));
        }
    if (!eliminate(n_, kl_, ku_, ab_.data(), colMax.data(), pivotTolerance)) {
        ab_.clear();
        ab_.shrink_to_fit();
        n_ = 0;
        return false;
    }
    return true;
}

void BandLU::solveInPlace(double* x) const { sweeps(n_, kl_, ku_, ab_.data(), x); }

}  // namespace unifsi
