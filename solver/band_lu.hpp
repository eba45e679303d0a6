// A banded LU factorisation without pivoting, for the coupled step's matrix
// on small meshes.
//
// Ordered cell column by cell column across the block's short side, the
// coupled matrix of a structured block is banded (half-bandwidth about
// reach x unknowns per column) and its sparse LU fills that band almost
// entirely anyway.  Stored densely by columns, both triangular sweeps are
// contiguous axpys the compiler vectorises, which on the 40x10 beam makes a
// solve 2-3 times faster than a general sparse LU with the same fill.
// Without pivoting it is only used when every pivot stays large and a test
// solve reproduces the system to round-off (coupled_step.cpp checks both and
// falls back to the sparse LU otherwise).
#pragma once
#include <Eigen/SparseCore>
#include <vector>

namespace unifsi {

class BandLU {
public:
    // The half-bandwidths of A (below and above the diagonal).
    static void bandwidth(const Eigen::SparseMatrix<double>& A, int& lower, int& upper);
    // Factorises A in place of any previous factorisation; false if a pivot
    // is smaller than `pivotTolerance` times the largest entry of its column
    // of A (then the factorisation is discarded).
    bool factor(const Eigen::SparseMatrix<double>& A, double pivotTolerance = 1e-10);
    // x <- A^{-1} x.
    void solveInPlace(double* x) const;
    long storage() const { return static_cast<long>(ab_.size()); }  // entries held
    int lower() const { return kl_; }
    int upper() const { return ku_; }

private:
    int n_ = 0, kl_ = 0, ku_ = 0;
    std::vector<double> ab_;  // a(i,j) at ab_[(ku + i - j) + (kl + ku + 1) j]
};

}  // namespace unifsi
