#include "linalg/sparse_direct.hpp"
#include <Eigen/SparseLU>
#ifdef UNIFSI_MUMPS
#include <dmumps_c.h>
#endif
#include <suitesparse/cholmod.h>
#include <suitesparse/umfpack.h>
#include <cstdlib>
#include <dlfcn.h>
#include <stdexcept>
#include <string>
#include <vector>

namespace unifsi {

const char* directLibraryName(DirectLibrary l) {
    return l == DirectLibrary::eigen     ? "Eigen SparseLU (COLAMD)"
           : l == DirectLibrary::umfpack ? "UMFPACK (SuiteSparse)"
                                         : "MUMPS (PORD)";
}

#ifdef UNIFSI_MUMPS
bool directLibraryAvailable(DirectLibrary) { return true; }
#else
bool directLibraryAvailable(DirectLibrary l) { return l != DirectLibrary::mumps; }
#endif

namespace {
#ifdef UNIFSI_MUMPS
// MUMPS's INFOG counts of entries: negative values are millions.
long mumpsCount(int v) { return v >= 0 ? long(v) : -long(v) * 1000000L; }
// The communicator of the sequential MUMPS (its stand-in for MPI_COMM_WORLD).
constexpr int kMumpsCommWorld = -987654;
#endif
}  // namespace

// nnz(L) of the Cholesky factor of the pattern of A + A^T in the column
// order UMFPACK's symbolic analysis chose (its symmetric strategy pivots on
// the diagonal in that order).
long choleskyFill(const Eigen::SparseMatrix<double>& A, void* symbolic) {
    const int n = static_cast<int>(A.rows());
    using L = SuiteSparse_long;
    std::vector<L> P(n), Q(n), fronts(n + 1);
    L nr, nc, n1, nz, nfr, nchains;
    std::vector<L> f1(n + 1), f2(n + 1), f3(n + 1), c1(n + 1), c2(n + 1), c3(n + 1);
    if (umfpack_dl_get_symbolic(&nr, &nc, &n1, &nz, &nfr, &nchains, P.data(), Q.data(), fronts.data(), f1.data(),
                                f2.data(), f3.data(), c1.data(), c2.data(), c3.data(), symbolic) != UMFPACK_OK)
        return -1;
    // The upper triangle of the pattern of A + A^T.
    Eigen::SparseMatrix<double> B(n, n);
    {
        Eigen::SparseMatrix<double> S = A.cwiseAbs();
        const Eigen::SparseMatrix<double> St = S.transpose();
        S += St;
        B = S.triangularView<Eigen::Upper>();
    }
    B.makeCompressed();
    cholmod_common c;
    cholmod_start(&c);
    c.print = 0;
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_GIVEN;
    c.supernodal = CHOLMOD_SIMPLICIAL;
    c.postorder = 0;
    cholmod_sparse cs{};
    cs.nrow = cs.ncol = n;
    cs.nzmax = B.nonZeros();
    cs.p = B.outerIndexPtr();
    cs.i = B.innerIndexPtr();
    cs.x = B.valuePtr();
    cs.stype = 1;  // the upper triangle of a symmetric matrix
    cs.itype = CHOLMOD_INT;
    cs.xtype = CHOLMOD_PATTERN;
    cs.dtype = CHOLMOD_DOUBLE;
    cs.sorted = 1;
    cs.packed = 1;
    long lnz = -1;
    std::vector<int> q(Q.begin(), Q.end());
    if (cholmod_factor* F = cholmod_analyze_p(&cs, q.data(), nullptr, 0, &c)) {
        lnz = static_cast<long>(c.lnz);
        cholmod_free_factor(&F, &c);
    }
    cholmod_finish(&c);
    return lnz;
}

struct SparseDirect::Impl {
    const Eigen::SparseMatrix<double>* A = nullptr;
    int n = 0;
    // Eigen
    Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> eigen;
    // UMFPACK
    void* symbolic = nullptr;
    void* numeric = nullptr;
    double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
    mutable Eigen::VectorXd work;
    std::vector<SuiteSparse_long> ap, ai;  // A's indices, long, until factorised
#ifdef UNIFSI_MUMPS
    mutable DMUMPS_STRUC_C mumps{};
    bool mumpsOn = false;
    std::vector<int> irn, jcn;
#endif

    ~Impl() {
        if (symbolic) umfpack_dl_free_symbolic(&symbolic);
        if (numeric) umfpack_dl_free_numeric(&numeric);
#ifdef UNIFSI_MUMPS
        if (mumpsOn) {
            mumps.job = -2;
            dmumps_c(&mumps);
        }
#endif
    }
#ifdef UNIFSI_MUMPS
    void mumpsCall(int job, const char* what) const {
        mumps.job = job;
        dmumps_c(&mumps);
        if (mumps.infog[0] < 0)
            throw std::runtime_error(std::string("MUMPS ") + what + " failed (INFOG(1) = " + std::to_string(mumps.infog[0]) +
                                     ", INFOG(2) = " + std::to_string(mumps.infog[1]) +
                                     (mumps.infog[0] == -10 ? ": the matrix is singular" : "") + ")");
    }
#endif
};

// OpenBLAS on one thread: its threaded kernels split the work by the number
// of threads, so the factor's rounding (measured: the backward error of a
// solve) would depend on the machine's cores, and two threads gave no
// measured gain on 640x160 (reports/bench/factor.md).  Looked up at run
// time: the reference BLAS has no such function.
void singleThreadedBlas() {
    static const bool done = [] {
        using SetThreads = void (*)(int);
        if (auto f = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) f(1);
        return true;
    }();
    (void)done;
}

SparseDirect::SparseDirect(DirectLibrary lib) : lib_(lib), impl_(std::make_unique<Impl>()) {
    singleThreadedBlas();
    if (!directLibraryAvailable(lib))
        throw std::runtime_error(std::string("this build has no ") + directLibraryName(lib) + " (build with make MUMPS=1)");
}
SparseDirect::~SparseDirect() = default;

void SparseDirect::analyse(const Eigen::SparseMatrix<double>& A) {
    Impl& s = *impl_;
    if (!A.isCompressed()) throw std::logic_error("SparseDirect: the matrix must be compressed");
    s.A = &A;
    s.n = static_cast<int>(A.rows());
    if (lib_ == DirectLibrary::eigen) {
        s.eigen.analyzePattern(A);
        return;
    }
    if (lib_ == DirectLibrary::umfpack) {
        umfpack_dl_defaults(s.control);
        s.control[UMFPACK_IRSTEP] = 0;
        // The symmetric strategy with METIS on A + A^T: on the coupled beams
        // a quarter to a tenth of the fill of the default (unsymmetric, COLAMD),
        // measured on 160x40 (2.1 against 19.2 million entries) and 640x160.
        s.control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
        s.control[UMFPACK_ORDERING] = UMFPACK_ORDERING_METIS;  // the caller checks the backward error; a step is then one pair of sweeps
        // The long-index interface: with int indices UMFPACK's workspace
        // bound (ten times the factor) overflows on 1280x320 ("out of memory").
        s.ap.assign(A.outerIndexPtr(), A.outerIndexPtr() + s.n + 1);
        s.ai.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
        const long status = umfpack_dl_symbolic(s.n, s.n, s.ap.data(), s.ai.data(), A.valuePtr(), &s.symbolic,
                                               s.control, s.info);
        if (status != UMFPACK_OK)
            throw std::runtime_error("UMFPACK's symbolic analysis failed (status " + std::to_string(status) + ")");
        // UMFPACK's own estimates are upper bounds for any pivoting (10 times
        // the factor on 640x160); with the symmetric strategy and diagonal
        // pivots the factor is that of the Cholesky of A + A^T in the same
        // order, which CHOLMOD's symbolic analysis counts exactly: L + U =
        // 2 nnz(L) - n.  The numeric factorisation's peak is about 1.15
        // times 8 bytes an entry (measured: 61.2 million units of 8 bytes for
        // 53.7 million entries on 640x160).
        estimatedEntries_ = 2 * choleskyFill(A, s.symbolic) - s.n;
        estimatedBytes_ = 1.25 * 8.0 * double(estimatedEntries_);
        // The numeric factorisation's first allocation: by default 0.7 times
        // UMFPACK's bound, which on 1280x320 passes what its int-sized
        // workspace can address ("out of memory"); given here in units of
        // 8 bytes from the count above (it grows if the pivots need more).
        if (estimatedEntries_ > 0) s.control[UMFPACK_ALLOC_INIT] = -1.25 * double(estimatedEntries_);
        return;
    }
#ifdef UNIFSI_MUMPS
    // MUMPS: the assembled matrix in coordinates, 1-based.
    DMUMPS_STRUC_C& m = s.mumps;
    m.comm_fortran = kMumpsCommWorld;
    m.par = 1;  // the host works
    m.sym = 0;  // general
    m.job = -1;
    dmumps_c(&m);
    s.mumpsOn = true;
    if (m.infog[0] < 0) throw std::runtime_error("MUMPS could not start (INFOG(1) = " + std::to_string(m.infog[0]) + ")");
    m.icntl[0] = -1;  // ICNTL(1-4): no output
    m.icntl[1] = -1;
    m.icntl[2] = -1;
    m.icntl[3] = 0;
    // ICNTL(7): PORD.  METIS (5) and SCOTCH (3) gave a factor of another
    // size on every run of the same matrix (160x40: 2.82-2.87 million
    // entries), so a run would not repeat itself to the last digit; PORD is
    // deterministic and filled less there (2.54 million; 640x160: 75.7
    // against METIS's 69.9-73).
    m.icntl[6] = 4;
    m.icntl[7] = 0;   // ICNTL(8): no scaling (the coupled step equilibrates its matrix)
    s.irn.resize(A.nonZeros());
    s.jcn.resize(A.nonZeros());
    for (int j = 0; j < A.outerSize(); ++j)
        for (int k = A.outerIndexPtr()[j]; k < A.outerIndexPtr()[j + 1]; ++k) {
            s.irn[k] = A.innerIndexPtr()[k] + 1;
            s.jcn[k] = j + 1;
        }
    m.n = s.n;
    m.nnz = A.nonZeros();
    m.irn = s.irn.data();
    m.jcn = s.jcn.data();
    m.a = const_cast<double*>(A.valuePtr());
    s.mumpsCall(1, "analysis");
    estimatedEntries_ = mumpsCount(m.infog[19]);        // INFOG(20)
    estimatedBytes_ = double(m.infog[15]) * 1048576.0;  // INFOG(16), MB
#endif
}

void SparseDirect::factorise() {
    Impl& s = *impl_;
    if (!s.A) throw std::logic_error("SparseDirect: factorise() before analyse()");
    if (lib_ == DirectLibrary::eigen) {
        s.eigen.factorize(*s.A);
        if (s.eigen.info() != Eigen::Success)
            throw std::runtime_error("the sparse LU failed (" + s.eigen.lastErrorMessage() + ")");
    } else if (lib_ == DirectLibrary::umfpack) {
        const long status = umfpack_dl_numeric(s.ap.data(), s.ai.data(), s.A->valuePtr(), s.symbolic,
                                              &s.numeric, s.control, s.info);
        if (status == UMFPACK_WARNING_singular_matrix)
            throw std::runtime_error("UMFPACK: the matrix is singular");
        if (status == UMFPACK_ERROR_out_of_memory) throw std::runtime_error("UMFPACK: out of memory for the factor");
        if (status != UMFPACK_OK) throw std::runtime_error("UMFPACK's factorisation failed (status " + std::to_string(status) + ")");
        umfpack_dl_free_symbolic(&s.symbolic);
        std::vector<SuiteSparse_long>().swap(s.ap);  // the factor holds what it needs
        std::vector<SuiteSparse_long>().swap(s.ai);
        s.work.resize(s.n);
    } else {
#ifdef UNIFSI_MUMPS
        // Too little working space (INFOG(1) = -8, -9): MUMPS's advice is a larger ICNTL(14).
        for (int attempt = 0;; ++attempt) {
            s.mumps.job = 2;
            dmumps_c(&s.mumps);
            if ((s.mumps.infog[0] == -8 || s.mumps.infog[0] == -9) && attempt < 3) {
                s.mumps.icntl[13] = 2 * std::max(s.mumps.icntl[13], 20);
                continue;
            }
            if (s.mumps.infog[0] < 0) {
                s.mumps.job = 2;
                throw std::runtime_error("MUMPS factorisation failed (INFOG(1) = " + std::to_string(s.mumps.infog[0]) +
                                         (s.mumps.infog[0] == -10 ? ": the matrix is singular" : "") +
                                         (s.mumps.infog[0] == -13 ? ": out of memory" : "") + ")");
            }
            break;
        }
        std::vector<int>().swap(s.irn);  // the factor holds what it needs
        std::vector<int>().swap(s.jcn);
#endif
    }
    s.A = nullptr;
}

void SparseDirect::solveInPlace(Eigen::VectorXd& b) const {
    Impl& s = *impl_;
    if (lib_ == DirectLibrary::eigen) {
        const Eigen::VectorXd r = b;
        b = s.eigen.solve(r);
    } else if (lib_ == DirectLibrary::umfpack) {
        // Without refinement the matrix itself is not read.
        umfpack_dl_solve(UMFPACK_A, nullptr, nullptr, nullptr, s.work.data(), b.data(), s.numeric, s.control, nullptr);
        b.swap(s.work);
    } else {
#ifdef UNIFSI_MUMPS
        s.mumps.nrhs = 1;
        s.mumps.lrhs = s.n;
        s.mumps.rhs = b.data();
        s.mumpsCall(3, "solve");
#endif
    }
}

void SparseDirect::solveInPlace(Eigen::MatrixXd& B) const {
    Impl& s = *impl_;
#ifdef UNIFSI_MUMPS
    if (lib_ == DirectLibrary::mumps) {
        s.mumps.nrhs = static_cast<int>(B.cols());
        s.mumps.lrhs = s.n;
        s.mumps.rhs = B.data();
        s.mumpsCall(3, "solve");
        return;
    }
#endif
    if (lib_ == DirectLibrary::eigen) {
        B = s.eigen.solve(B).eval();
        return;
    }
    for (long j = 0; j < B.cols(); ++j) {
        Eigen::VectorXd c = B.col(j);
        solveInPlace(c);
        B.col(j) = c;
    }
}

long SparseDirect::factorEntries() const {
    const Impl& s = *impl_;
    if (lib_ == DirectLibrary::eigen) return long(s.eigen.nnzL() + s.eigen.nnzU());
    if (lib_ == DirectLibrary::umfpack) {
        SuiteSparse_long lnz = 0, unz = 0, nr = 0, nc = 0, nzud = 0;
        if (s.numeric) umfpack_dl_get_lunz(&lnz, &unz, &nr, &nc, &nzud, s.numeric);
        return long(lnz) + long(unz);
    }
#ifdef UNIFSI_MUMPS
    return mumpsCount(s.mumps.infog[28]);  // INFOG(29)
#else
    return -1;
#endif
}

}  // namespace unifsi
