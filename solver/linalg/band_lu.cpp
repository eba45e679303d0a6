#include "linalg/band_lu.hpp"
#include <algorithm>
#include <cmath>
#include <cstddef>

// The sweeps are compiled for the widest vector unit the machine has, chosen
// when the program starts (GCC function multi-versioning, which needs glibc's
// ifunc): the same binary runs everywhere.  The Makefile compiles this file
// with -ffp-contract=off, so that no version fuses a multiply-add: every
// version rounds the same axpys the same way, and a run gives the same
// numbers on any x86-64 machine.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define UNIFSI_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define UNIFSI_VECTOR_CLONES
#endif

namespace unifsi {

namespace {

// Right-looking elimination on the envelope, column by column: column j holds
// rows top[j] .. bot[j] contiguously from off[j].  Both bounds are
// non-decreasing in j, so step k updates the contiguous columns k+1 .. last
// whose top is at most k, each over the contiguous rows k+1 .. bot[k].
UNIFSI_VECTOR_CLONES
bool eliminate(int n, const int* top, const int* bot, const size_t* off, double* __restrict a, const double* colMax,
               double tol) {
    int last = 0;  // the last column whose envelope reaches row k
    for (int k = 0; k < n; ++k) {
        double* ck = a + off[k] - top[k];  // ck[i] = a(i, k)
        const double pivot = ck[k];
        if (!(std::abs(pivot) > tol * colMax[k])) return false;
        const int rows = bot[k] - k;
        double* l = ck + k + 1;
        const double inv = 1.0 / pivot;
        for (int t = 0; t < rows; ++t) l[t] *= inv;
        while (last + 1 < n && top[last + 1] <= k) ++last;
        for (int c = k + 1; c <= last; ++c) {
            double* cc = a + off[c] - top[c];
            const double f = cc[k];
            if (f == 0.0) continue;
            double* y = cc + k + 1;
            for (int t = 0; t < rows; ++t) y[t] -= f * l[t];
        }
    }
    return true;
}

UNIFSI_VECTOR_CLONES
void sweeps(int n, const int* top, const int* bot, const size_t* off, const double* __restrict a,
            double* __restrict x) {
    for (int k = 0; k < n; ++k) {  // L (unit diagonal)
        const double xk = x[k];
        if (xk == 0.0) continue;
        const int rows = bot[k] - k;
        const double* l = a + off[k] - top[k] + k + 1;
        double* y = x + k + 1;
        for (int t = 0; t < rows; ++t) y[t] -= xk * l[t];
    }
    for (int k = n - 1; k >= 0; --k) {  // U
        const double* ck = a + off[k] - top[k];
        const double xk = x[k] / ck[k];
        x[k] = xk;
        if (xk == 0.0) continue;
        const int rows = k - top[k];
        const double* u = ck + top[k];
        double* y = x + top[k];
        for (int t = 0; t < rows; ++t) y[t] -= xk * u[t];
    }
}

}  // namespace

// The envelope: the first nonzero row of each column (top) and the last row
// whose first nonzero column is at most j (bot), from first-column and
// first-row profiles made non-decreasing (a suffix minimum: a superset, so
// that every column's part of L and of U is one run of rows).  Without
// pivoting, the fill stays inside it.
void BandLU::envelope(const Eigen::SparseMatrix<double>& A, std::vector<int>& top, std::vector<int>& bot) {
    const int n = static_cast<int>(A.rows());
    std::vector<int> firstCol(n, n);
    top.assign(n, n);
    for (int j = 0; j < A.outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
            firstCol[it.row()] = std::min(firstCol[it.row()], j);
            top[j] = std::min(top[j], static_cast<int>(it.row()));
        }
    for (int i = n - 1; i >= 0; --i) {
        firstCol[i] = std::min(firstCol[i], i);
        top[i] = std::min(top[i], i);
        if (i + 1 < n) {
            firstCol[i] = std::min(firstCol[i], firstCol[i + 1]);
            top[i] = std::min(top[i], top[i + 1]);
        }
    }
    bot.assign(n, 0);
    for (int j = 0, i = 0; j < n; ++j) {
        while (i + 1 < n && firstCol[i + 1] <= j) ++i;
        bot[j] = i;  // >= j: firstCol[j] <= j
    }
}

long BandLU::envelopeEntries(const Eigen::SparseMatrix<double>& A) {
    std::vector<int> top, bot;
    envelope(A, top, bot);
    long e = 0;
    for (size_t j = 0; j < top.size(); ++j) e += bot[j] - top[j] + 1;
    return e;
}

bool BandLU::factor(const Eigen::SparseMatrix<double>& A, double pivotTolerance) {
    n_ = static_cast<int>(A.rows());
    envelope(A, top_, bot_);
    off_.assign(n_ + 1, 0);
    kl_ = ku_ = 0;
    for (int j = 0; j < n_; ++j) {
        off_[j + 1] = off_[j] + static_cast<size_t>(bot_[j] - top_[j] + 1);
        kl_ = std::max(kl_, bot_[j] - j);
        ku_ = std::max(ku_, j - top_[j]);
    }
    a_.assign(off_[n_], 0.0);
    std::vector<double> colMax(n_, 0.0);
    for (int j = 0; j < A.outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) {
            a_[off_[j] + it.row() - top_[j]] = it.value();
            colMax[j] = std::max(colMax[j], std::abs(it.value()));
        }
    if (!eliminate(n_, top_.data(), bot_.data(), off_.data(), a_.data(), colMax.data(), pivotTolerance)) {
        *this = BandLU();
        return false;
    }
    return true;
}

void BandLU::solveInPlace(double* x) const { sweeps(n_, top_.data(), bot_.data(), off_.data(), a_.data(), x); }

}  // namespace unifsi
