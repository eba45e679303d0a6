// A sparse direct solve of a general (non-symmetric) square system, by one of
// three libraries: UMFPACK (SuiteSparse, multifrontal; its symmetric strategy
// with METIS: the default), Eigen's SparseLU (COLAMD ordering, header-only)
// or MUMPS (sequential, multifrontal, PORD ordering; optional: make MUMPS=1).  The coupled strategy
// factorises its step matrix once and solves with it every step
// (coupled_step.hpp); the libraries' measured costs on the project's own
// matrices are in reports/bench/factor.md (make bench-factor).
//
// The factorisation is split as the libraries split it: analyse() orders the
// matrix and estimates the factor's size from its structure alone, so that a
// caller can refuse a factor that would not fit in memory before the numeric
// factorisation allocates it; factorise() then computes it.
#pragma once
#include <Eigen/SparseCore>
#include <memory>
#include <string>

namespace unifsi {

enum class DirectLibrary { eigen, umfpack, mumps };
const char* directLibraryName(DirectLibrary l);  // "Eigen SparseLU (COLAMD)", ...
// solver.factorisation "sparse" and "auto" (reports/bench/factor.md).
constexpr DirectLibrary kDefaultDirectLibrary = DirectLibrary::umfpack;
// MUMPS is optional (make MUMPS=1: it brings Debian's MPI build along).
bool directLibraryAvailable(DirectLibrary l);

class SparseDirect {
public:
    explicit SparseDirect(DirectLibrary lib);
    ~SparseDirect();
    SparseDirect(const SparseDirect&) = delete;
    SparseDirect& operator=(const SparseDirect&) = delete;

    // The ordering and symbolic factorisation of A (column-major, square);
    // A must stay alive and unchanged until factorise() has returned.
    void analyse(const Eigen::SparseMatrix<double>& A);
    // The numeric factor's size as the analysis predicts it: entries of L
    // and U, and the bytes the numeric factorisation will hold at its peak
    // (the library's own estimate; Eigen's SparseLU gives none: -1).
    long estimatedEntries() const { return estimatedEntries_; }
    double estimatedBytes() const { return estimatedBytes_; }
    // Throws std::runtime_error with the library's reason (a singular or
    // structurally singular matrix, memory).
    void factorise();
    // b <- A^-1 b.
    void solveInPlace(Eigen::VectorXd& b) const;
    void solveInPlace(Eigen::MatrixXd& B) const;
    long factorEntries() const;  // entries of L and U as factorised
    DirectLibrary library() const { return lib_; }
    std::string describe() const { return directLibraryName(lib_); }

private:
    struct Impl;
    DirectLibrary lib_;
    std::unique_ptr<Impl> impl_;
    long estimatedEntries_ = -1;
    double estimatedBytes_ = -1;
};

}  // namespace unifsi
