// A banded LU factorisation without pivoting, for the coupled step's matrix
// on small meshes.
//
// Ordered cell column by cell column across the block's short side, the
// coupled matrix of a structured block is banded (half-bandwidth about
// reach x unknowns per column) and its sparse LU fills that band almost
// entirely anyway.  Stored densely by columns over the envelope (a variable
// band: each column j from its first nonzero row to the last row whose first
// nonzero column is at most j, about 2/3 of the uniform band here), both triangular
// sweeps are contiguous axpys the compiler vectorises, which on the 40x10
// beam makes a solve 2-4 times faster than a general sparse LU.
// Without pivoting it is only used when every pivot stays large and a test
// solve reproduces the system to round-off (coupled_step.cpp checks both and
// falls back to the sparse LU otherwise).
#pragma once
#include <Eigen/SparseCore>
#include <cstddef>
#include <vector>

namespace unifsi {

class BandLU {
public:
    // The entries a factorisation of A would hold (without computing it).
    static long envelopeEntries(const Eigen::SparseMatrix<double>& A);
    // Factorises A in place of any previous factorisation; false if a pivot
    // is smaller than `pivotTolerance` times the largest entry of its column
    // of A (then the factorisation is discarded).
    bool factor(const Eigen::SparseMatrix<double>& A, double pivotTolerance = 1e-10);
    // x <- A^{-1} x.
    void solveInPlace(double* x) const;
    long storage() const { return static_cast<long>(a_.size()); }  // entries held
    int lower() const { return kl_; }  // the widest column's reach below and above the diagonal
    int upper() const { return ku_; }

private:
    int n_ = 0, kl_ = 0, ku_ = 0;
    std::vector<int> top_, bot_;  // column j holds rows top_[j] .. bot_[j]
    std::vector<size_t> off_;     // a(i, j) at a_[off_[j] + i - top_[j]]
    std::vector<double> a_;
    static void envelope(const Eigen::SparseMatrix<double>& A, std::vector<int>& top, std::vector<int>& bot);
};

}  // namespace unifsi
