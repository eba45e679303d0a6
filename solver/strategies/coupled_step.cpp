#include "strategies/coupled_step.hpp"
#include <algorithm>
#include <chrono>
#include <iostream>
#include <cmath>
#include <cstdio>
#include <queue>
#include <random>
#include <stdexcept>
#include <string>
#include "core/memory.hpp"

namespace unifsi {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// Cells within `depth` face-neighbour steps of each cell (itself included),
// as one flat list with offsets: per-cell vectors cost twice the memory on
// large meshes (the probing's peak).
struct CellLists {
    std::vector<long> start;
    std::vector<int> cells;
    struct Span {
        const int *b, *e;
        const int* begin() const { return b; }
        const int* end() const { return e; }
        size_t size() const { return static_cast<size_t>(e - b); }
    };
    Span operator[](int c) const { return {cells.data() + start[c], cells.data() + start[c + 1]}; }
};

CellLists cellsWithin(const Mesh& mesh, int depth) {
    const int n = mesh.nCells();
    std::vector<std::vector<int>> adj(n);
    for (int f = 0; f < mesh.nInternalFaces(); ++f) {
        adj[mesh.owner[f]].push_back(mesh.neighbour[f]);
        adj[mesh.neighbour[f]].push_back(mesh.owner[f]);
    }
    CellLists near;
    near.start.assign(n + 1, 0);
    std::vector<int> dist(n, -1), found;
    for (int s = 0; s < n; ++s) {
        std::queue<int> q;
        q.push(s);
        dist[s] = 0;
        found.clear();
        while (!q.empty()) {
            int c = q.front();
            q.pop();
            found.push_back(c);
            if (dist[c] == depth) continue;
            for (int nb : adj[c])
                if (dist[nb] < 0) {
                    dist[nb] = dist[c] + 1;
                    q.push(nb);
                }
        }
        for (int c : found) dist[c] = -1;
        near.cells.insert(near.cells.end(), found.begin(), found.end());
        near.start[s + 1] = static_cast<long>(near.cells.size());
    }
    near.cells.shrink_to_fit();
    return near;
}

// A probing plan for one set of unknowns: groups of unknowns perturbed
// together, and for each (cell, group) the unknown of that group near the
// cell.  A cell's k-th unknown is its slot k; each slot is coloured apart
// (distance 2*reach among the cells that have that slot), so that the slots
// only boundary cells have (their faces' values) share few probes: on
// 640x160 this cut the displacement step's probes from about 600 to 250.
struct ProbePlan {
    std::vector<std::vector<int>> groups;  // unknown indices
    std::vector<int> slotOf;               // per unknown
    std::vector<std::vector<int>> colour;  // per slot, per cell (-1: the cell has no such slot)
    std::vector<std::vector<int>> unknownsOfCell;

    ProbePlan(const std::vector<int>& cellOf, const CellLists& conflict, int nCells)
        : slotOf(cellOf.size()), unknownsOfCell(nCells) {
        int slots = 0;
        for (size_t j = 0; j < cellOf.size(); ++j) {
            auto& u = unknownsOfCell[cellOf[j]];
            slotOf[j] = static_cast<int>(u.size());
            u.push_back(static_cast<int>(j));
            slots = std::max(slots, slotOf[j] + 1);
        }
        // Greedy colouring per slot, in cell order.
        colour.assign(slots, std::vector<int>(nCells, -1));
        std::vector<int> firstGroup(slots + 1, 0);
        for (int s = 0; s < slots; ++s) {
            int nColours = 0;
            std::vector<char> used;
            for (int c = 0; c < nCells; ++c) {
                if (static_cast<int>(unknownsOfCell[c].size()) <= s) continue;
                used.assign(conflict[c].size() + 1, 0);
                for (int o : conflict[c])
                    if (colour[s][o] >= 0 && colour[s][o] < static_cast<int>(used.size())) used[colour[s][o]] = 1;
                int k = 0;
                while (used[k]) ++k;
                colour[s][c] = k;
                nColours = std::max(nColours, k + 1);
            }
            firstGroup[s + 1] = firstGroup[s] + nColours;
        }
        groups.assign(firstGroup[slots], {});
        for (size_t j = 0; j < cellOf.size(); ++j)
            groups[firstGroup[slotOf[j]] + colour[slotOf[j]][cellOf[j]]].push_back(static_cast<int>(j));
    }
};

double maxAbs(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// A rows x cols matrix by rows from the probes' entries (one list per probe,
// no (row, column) twice), each list freed once copied: the lists and the
// matrix are the probing's peak memory, where Eigen's setFromTriplets would
// also hold a transposed copy.
RowMatrix compress(std::vector<Triplets>& lists, int rows, int cols) {
    std::vector<int> start(rows + 1, 0);
    for (const auto& l : lists)
        for (const auto& t : l) ++start[t.row() + 1];
    for (int i = 0; i < rows; ++i) start[i + 1] += start[i];
    RowMatrix A(rows, cols);
    A.resizeNonZeros(start[rows]);
    std::copy(start.begin(), start.end(), A.outerIndexPtr());
    int* inner = A.innerIndexPtr();
    double* value = A.valuePtr();
    for (auto& l : lists) {
        for (const auto& t : l) {
            const int k = start[t.row()]++;
            inner[k] = t.col();
            value[k] = t.value();
        }
        Triplets().swap(l);
    }
    for (int i = 0; i < rows; ++i)  // columns in order within each row (insertion: a row holds a few dozen)
        for (int k = A.outerIndexPtr()[i] + 1; k < A.outerIndexPtr()[i + 1]; ++k)
            for (int m = k; m > A.outerIndexPtr()[i] && inner[m - 1] > inner[m]; --m) {
                std::swap(inner[m - 1], inner[m]);
                std::swap(value[m - 1], value[m]);
            }
    return A;
}

struct ReachExceeded : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace

// The stencil's reach is not known beforehand (it grows with the boundary
// conditions' gradients, the Rhie-Chow interpolation, ...): start small, widen
// when an equation turns out to see farther.
CoupledStep::CoupledStep(const Mesh& mesh, AffineStep step, CoupledSolve how, int reach)
    : step_(std::move(step)), how_(how) {
    for (int r = reach;; ++r) {
        try {
            build(mesh, r);
            return;
        } catch (const ReachExceeded& e) {
            probes_ = 0;
            if (r >= 8) throw std::runtime_error(e.what());
        }
    }
}

void CoupledStep::build(const Mesh& mesh, int reach) {
    reach_ = reach;
    nx_ = static_cast<int>(step_.xCell.size());
    ny_ = static_cast<int>(step_.yCell.size());
    const int nx = nx_, ny = ny_;
    const int nc = mesh.nCells();
    matrixFree_ = how_.iterative();
    RowMatrix J, K, L, M;
    {  // The probing's lists are freed before the factorisation (the run's peak memory).
    // Unknowns probed together lie more than 2*reach cells apart.
    CellLists conflict = cellsWithin(mesh, 2 * reach);
    const CellLists nearRow = cellsWithin(mesh, reach);

    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(nx), y0 = Eigen::VectorXd::Zero(ny);
    Eigen::VectorXd r0, yn0;
    step_.evaluate(x0, y0, r0, yn0);
    c_ = r0;
    d_ = yn0;
    const int nr = static_cast<int>(r0.size()), nyOut = static_cast<int>(yn0.size());
    if (nr != nx || nyOut != ny)
        throw std::runtime_error("coupled strategy: the residual has " + std::to_string(nr) + " equations for " +
                                 std::to_string(nx) + " unknowns");
    // Which cell an equation belongs to: its unknown's (the residual is ordered as x, the new history as y).
    auto probe = [&](const std::vector<int>& cellOf, const std::vector<double>& scale, bool isX,
                     std::vector<Triplets>& tR, std::vector<Triplets>& tY) {
        const ProbePlan plan(cellOf, conflict, nc);
        Eigen::VectorXd x = x0, y = y0, r, yn;
        for (const auto& g : plan.groups) {
            const int slot = plan.slotOf[g.front()];
            const std::vector<int>& colour = plan.colour[slot];
            const int col = colour[cellOf[g.front()]];
            for (int j : g) (isX ? x : y)[j] = scale[j];
            step_.evaluate(x, y, r, yn);
            ++probes_;
            for (int j : g) (isX ? x : y)[j] = 0.0;
            auto attribute = [&](const Eigen::VectorXd& v, const Eigen::VectorXd& v0, const std::vector<int>& rowCell,
                                 std::vector<Triplets>& lists) {
                Triplets t;
                for (int i = 0; i < v.size(); ++i) {
                    const double delta = v[i] - v0[i];
                    if (delta == 0.0) continue;
                    const double noise = 1e-11 * std::max(std::abs(v[i]), std::abs(v0[i]));
                    int found = -1;
                    for (int cell : nearRow[rowCell[i]])
                        if (colour[cell] == col) {
                            found = plan.unknownsOfCell[cell][slot];
                            break;
                        }
                    if (found < 0) {
                        if (std::abs(delta) <= noise) continue;
                        throw ReachExceeded("coupled strategy: equation " + std::to_string(i) +
                                                 " depends on an unknown more than " + std::to_string(reach) +
                                                 " cells away");
                    }
                    if (std::abs(delta) > noise) t.emplace_back(i, found, delta / scale[found]);
                }
                t.shrink_to_fit();
                lists.push_back(std::move(t));
            };
            attribute(r, r0, step_.xCell, tR);
            attribute(yn, yn0, step_.yCell, tY);
        }
    };
    // The unknowns' columns first; then, once the solve is chosen (a factor
    // that fits, or the Krylov solve, which stores no history matrices), the
    // history's.
    for (bool isX : {true, false}) {
        if (!isX && matrixFree_) break;
        std::vector<Triplets> tR, tY;
        probe(isX ? step_.xCell : step_.yCell, isX ? step_.xScale : step_.yScale, isX, tR, tY);
        RowMatrix R = compress(tR, nx, isX ? nx : ny), Y = compress(tY, ny, isX ? nx : ny);
        (isX ? J : K).swap(R);  // Eigen 3.4's sparse matrices have no move assignment: swapped, not copied
        (isX ? L : M).swap(Y);
        if (isX) {
            equilibrate(J);
            Jhat_.swap(J);
            factorise(mesh);
        }
        if (!isX || matrixFree_) CellLists().cells.swap(conflict.cells);  // not needed past the last probe
    }
    }

    // Verify the affine model at two random states against direct evaluation
    // (with the Krylov solve: the parts of J and L, from the residual at x = 0);
    // J x = R^-1 J^ X^-1 x.
    const Eigen::VectorXd X = Eigen::Map<const Eigen::VectorXd>(step_.xScale.data(), nx);
    std::mt19937 gen(12345);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 2; ++trial) {
        Eigen::VectorXd x(nx), y(ny), r, yn, rm, ym;
        for (int j = 0; j < nx; ++j) x[j] = step_.xScale[j] * u(gen);
        for (int j = 0; j < ny; ++j) y[j] = step_.yScale[j] * u(gen);
        if (matrixFree_) {
            step_.evaluate(Eigen::VectorXd::Zero(nx), y, rm, ym);
        } else {
            rm = K * y + c_;
            ym = M * y + d_;
        }
        const Eigen::VectorXd xs = x.cwiseQuotient(X);
        const Eigen::VectorXd Jxs = equilibratedJacobian() * xs;
        rm += Jxs.cwiseQuotient(rowScale_);
        ym += L * x;
        step_.evaluate(x, y, r, yn);
        const double er = maxAbs(rm - r) / std::max(maxAbs(r), 1e-300);
        const double ey = maxAbs(ym - yn) / std::max(maxAbs(yn), 1e-300);
        if (!(er < 1e-8 && ey < 1e-8))
            throw std::runtime_error("coupled strategy: the probed matrices do not reproduce the residual (relative error " +
                                     std::to_string(std::max(er, ey)) + "): the equations are not affine");
    }
    Khat_.swap(K);
    Lhat_.swap(L);
    M_.swap(M);
    if (matrixFree_) startKrylov(mesh);
    setHat();
}

// Equilibrate: columns by the unknowns' scales, rows by their largest entry.
void CoupledStep::equilibrate(RowMatrix& J) {
    const int nx = nx_;
    const Eigen::VectorXd X = Eigen::Map<const Eigen::VectorXd>(step_.xScale.data(), nx);
    scaleColumns(J, X);
    rowScale_ = Eigen::VectorXd::Zero(nx);
    std::vector<char> seen(nx, 0);
    for (int k = 0; k < J.outerSize(); ++k)
        for (RowMatrix::InnerIterator it(J, k); it; ++it) {
            rowScale_[k] = std::max(rowScale_[k], std::abs(it.value()));
            if (it.value() != 0.0) seen[it.col()] = 1;
        }
    for (int i = 0; i < nx; ++i) {
        if (rowScale_[i] == 0.0)
            throw std::runtime_error("coupled strategy: equation " + std::to_string(i) + " depends on no unknown");
        rowScale_[i] = 1.0 / rowScale_[i];
    }
    scaleRows(J, rowScale_);
    // An unknown no equation depends on: name it (the LU would name a permuted column).
    for (int k = 0; k < nx; ++k)
        if (!seen[k])
            throw std::runtime_error("coupled strategy: no equation depends on unknown " + std::to_string(k) + " (of cell " +
                                     std::to_string(step_.xCell[k]) + "): the system is singular");
}

// The band LU when its envelope is small (up to 2^19 entries, 4 MB) or fits
// in cache (2^21) with at most twice the sparse factor's entries, a sparse
// direct factor otherwise; the
// band only if no pivot is small and a test solve has a backward error at
// round-off level (it does not pivot).  Measured on the 20x5 beam
// (reports/bench): the band solves 2.6-3.5 times faster than a sparse LU on
// 40x10 and 80x20.  The sparse factor's size is known from its symbolic
// analysis before it is computed: one that would pass the memory limit is
// refused, or with "auto" replaced by the Krylov solve (which then stores no
// history matrices: matrixFree_).
void CoupledStep::factorise(const Mesh& mesh) {
    const int n = nx_;
    hatOf_.resize(n);
    for (int k = 0; k < n; ++k) hatOf_[k] = k;
    if (matrixFree_) return;
    const bool automatic = how_.how == Factorisation::automatic;
    if (automatic || how_.how == Factorisation::band) {
        // Band ordering: cell columns across the short side, the long side outer;
        // a cell's unknowns keep their relative order.
        const bool alongX = mesh.nx() >= mesh.ny();
        auto key = [&](int u) {
            const int c = step_.xCell[u], i = c % mesh.nx(), j = c / mesh.nx();
            return alongX ? static_cast<long>(i) * mesh.ny() + j : static_cast<long>(j) * mesh.nx() + i;
        };
        std::vector<int> order(n);
        for (int u = 0; u < n; ++u) order[u] = u;
        std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
        std::vector<int> bandOf(n);
        for (int k = 0; k < n; ++k) bandOf[order[k]] = k;
        Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P(Eigen::Map<const Eigen::VectorXi>(bandOf.data(), n));
        // Below this many envelope entries (4 MB of doubles) the band LU is
        // taken without analysing a sparse one; up to 16 MB if its envelope
        // is at most twice the sparse factor's entries.  Measured side by
        // side on 80x20: the band (envelope 1.7 and 1.4 times UMFPACK's
        // entries, displacement and velocity-pressure) solves 1.6 and 1.8
        // times faster than UMFPACK (150 against 235 us, 332 against 606); on
        // 160x40 (2.2 and 1.8 times, 36 and 82 MB: out of cache) UMFPACK's
        // 1.4 and 5.1 ms (reports/bench/factor.md) against the band's 5.6 and
        // 11.5 ms (reports/bench/bench.md).
        constexpr double kSmallBandEntries = 524288.0, kCachedBandEntries = 2097152.0;
        double sparseEntries = -1;  // the sparse factor's, once analysed
        {
            const Eigen::SparseMatrix<double> Js = Jhat_;
            Eigen::SparseMatrix<double> A = (P * Js * P.transpose()).eval();
            const double bandEntries = double(BandLU::envelopeEntries(A));
            if (automatic && bandEntries > kSmallBandEntries && bandEntries <= kCachedBandEntries) {
                SparseDirect probe(directLibrary());
                probe.analyse(Js);
                sparseEntries = double(probe.estimatedEntries());
            }
            const bool tryIt = !automatic || bandEntries <= kSmallBandEntries ||
                               (sparseEntries > 0 && bandEntries <= kCachedBandEntries && bandEntries <= 2 * sparseEntries);
            if (tryIt && tryBand(A)) {
                hatOf_ = bandOf;
                return;
            }
        }
        if (!automatic)
            throw std::runtime_error("solver.factorisation = \"band\": the band LU (no pivoting) is unstable for this system "
                                     "(a small pivot or a large backward error); use \"auto\" or \"sparse\"");
    }
    const DirectLibrary lib = directLibrary();
    const char* key = automatic ? "auto" : how_.how == Factorisation::sparse ? "sparse"
                      : how_.how == Factorisation::mumps ? "mumps" : how_.how == Factorisation::umfpack ? "umfpack" : "eigen";
    Eigen::SparseMatrix<double> Js = Jhat_;
    direct_ = std::make_unique<SparseDirect>(lib);
    try {
        const auto t0 = std::chrono::steady_clock::now();
        direct_->analyse(Js);
        const auto t1 = std::chrono::steady_clock::now();
        analysisSeconds_ = std::chrono::duration<double>(t1 - t0).count();
        const double need = direct_->estimatedBytes(), held = residentBytes(), limit = how_.memoryLimitBytes;
        if (limit > 0 && need > 0 && held + need > limit) {
            const std::string why = std::string("the ") + directLibraryName(lib) + " factor of the coupled system needs about " +
                                    std::to_string(long(need / 1048576.0)) + " MB (its symbolic analysis), and the run already holds " +
                                    std::to_string(long(held / 1048576.0)) + " MB of its limit of " +
                                    std::to_string(long(limit / 1048576.0)) + " MB (--max-memory)";
            if (!automatic)
                throw std::runtime_error(std::string("solver.factorisation = \"") + key + "\": " + why +
                                         "; raise --max-memory, or use \"krylov\"");
            note_ = why + ": solved by BiCGSTAB with a multigrid instead (solver.factorisation \"krylov\")";
            std::cerr << "unifsi: " << note_ << "\n";
            direct_.reset();
            matrixFree_ = true;
            return;
        }
        direct_->factorise();
        factorSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    } catch (const std::runtime_error& e) {
        direct_.reset();
        const std::string what = e.what();
        if (what.rfind("solver.factorisation", 0) == 0) throw;
        throw std::runtime_error("coupled strategy: the coupled matrix could not be factorised by " +
                                 std::string(directLibraryName(lib)) + " (" + what + "; solver.factorisation \"" + key + "\")");
    }
    // A test solve: the factor's backward error at round-off level.
    std::mt19937 gen(4321);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) b[i] = u(gen);
    Eigen::VectorXd x = b;
    direct_->solveInPlace(x);
    const double backward = backwardError(Js, x, b);
    if (!(backward < 1e-10)) {
        direct_.reset();
        throw std::runtime_error("coupled strategy: the " + std::string(directLibraryName(lib)) + " factor's test solve has a backward error of " +
                                 std::to_string(backward) + " (solver.factorisation \"" + key + "\"): the system is near singular");
    }
    try {
        checkCondition(Js, x, b, directLibraryName(lib));
    } catch (...) {
        direct_.reset();
        throw;
    }
}

DirectLibrary CoupledStep::directLibrary() const {
    return how_.how == Factorisation::umfpack ? DirectLibrary::umfpack
           : how_.how == Factorisation::eigen ? DirectLibrary::eigen
           : how_.how == Factorisation::mumps ? DirectLibrary::mumps
                                              : kDefaultDirectLibrary;
}

// A small backward error does not make a good answer: a matrix singular to
// working precision (a mesh of one cell across a bent beam: a mode nothing
// resists) has a factor whose solves are tiny-residual and meaningless.  The
// test solve's growth ||A||_inf max|x| / max|b| is a lower bound of the
// condition number kappa_inf (measured on random right-hand sides: within a
// factor of a few of it); the answer's relative error is up to kappa times
// the round-off 2.2e-16.  Measured: at most 1.1e10 on every study's and
// exercise's runs and 5e14 on a fluid-fluid interface the stability map warns
// of, 8.7e15 on the 20x1 cantilever (its UMFPACK tip 3e7 m, Eigen's 1.9e7 m).
// Refused from 1e15 (kappa eps > 0.1: not one correct digit); warned of from
// 1e12 (fewer than 4 correct digits may be left).
void CoupledStep::checkCondition(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& x, const Eigen::VectorXd& b,
                                 const std::string& solve) {
    Eigen::VectorXd rowSum = Eigen::VectorXd::Zero(A.rows());
    for (int j = 0; j < A.outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) rowSum[it.row()] += std::abs(it.value());
    const double kappa = maxAbs(rowSum) * maxAbs(x) / maxAbs(b);
    conditionBound_ = kappa;
    char k[32];
    std::snprintf(k, sizeof k, "%.2g", kappa);
    if (!(kappa < 1e15))
        throw std::runtime_error("coupled strategy: the coupled matrix is singular to working precision (its condition number is at least " +
                                 std::string(k) + ", measured by the " + solve +
                                 "'s test solve): its solution would carry no correct digit. A mode nothing resists: "
                                 "a mesh too coarse to bend (one cell across a beam), or a body nothing holds");
    if (kappa >= 1e12) {
        char e[32];
        std::snprintf(e, sizeof e, "%.1g", kappa * 2.2e-16);
        const std::string w = "the coupled matrix's condition number is at least " + std::string(k) + " (the " + solve +
                              "'s test solve): its answer's relative error may reach " + std::string(e) + " (the condition number times the round-off 2.2e-16)";
        note_ = note_.empty() ? w : note_ + "; " + w;
        std::cerr << "unifsi: warning: " << w << "\n";
    }
}

// max |A x - b| / (||A||_inf max|x| + max|b|).
double CoupledStep::backwardError(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
    Eigen::VectorXd rowSum = Eigen::VectorXd::Zero(A.rows());
    for (int j = 0; j < A.outerSize(); ++j)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) rowSum[it.row()] += std::abs(it.value());
    return maxAbs(A * x - b) / (maxAbs(rowSum) * maxAbs(x) + maxAbs(b));
}

bool CoupledStep::tryBand(const Eigen::SparseMatrix<double>& A) {
    const int n = nx_;
    if (!band_.factor(A)) return false;
    std::mt19937 gen(4321);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) b[i] = u(gen);
    Eigen::VectorXd x = b;
    band_.solveInPlace(x.data());
    if (backwardError(A, x, b) < 1e-12) {
        checkCondition(A, x, b, "band LU");
        return true;
    }
    band_ = BandLU();
    return false;
}

// The Krylov solve, handed the matrix (not copied: it is the Krylov solve's from now on).
void CoupledStep::startKrylov(const Mesh& mesh) {
    const int n = nx_;
    std::vector<int> ci(n), cj(n);
    for (int u = 0; u < n; ++u) {
        ci[u] = step_.xCell[u] % mesh.nx();
        cj[u] = step_.xCell[u] / mesh.nx();
    }
    krylov_ = std::make_unique<Bicgstab>(std::move(Jhat_), ci, cj, step_.xField, how_.krylovTolerance,
                                         how_.krylovMaxIterations);
}

void CoupledStep::setHat() {
    const int n = nx_;
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P(Eigen::Map<const Eigen::VectorXi>(hatOf_.data(), n));
    Eigen::VectorXd X = Eigen::Map<const Eigen::VectorXd>(step_.xScale.data(), n);
    // -R K and L X scaled in place, and permuted only for the band (the sparse
    // LU and the Krylov solve keep the order): a permutation's temporaries are
    // the setup's peak memory on large meshes.
    bool identity = true;
    for (int k = 0; k < n && identity; ++k) identity = hatOf_[k] == k;
    scaleColumns(Lhat_, X);
    if (matrixFree_) {
        zeroX_ = Eigen::VectorXd::Zero(n);
        c_.resize(0);  // in every evaluation instead
        d_.resize(0);
        return;
    }
    scaleRows(Khat_, -rowScale_);
    if (!identity) {
        Khat_ = (P * Khat_).eval();
        Lhat_ = (Lhat_ * P.transpose()).eval();
    }
    chat_ = P * (-rowScale_.cwiseProduct(c_));
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(Lhat_.nonZeros() + M_.nonZeros());
    for (int k = 0; k < Lhat_.outerSize(); ++k)
        for (RowMatrix::InnerIterator it(Lhat_, k); it; ++it) t.emplace_back(it.row(), it.col(), it.value());
    for (int k = 0; k < M_.outerSize(); ++k)
        for (RowMatrix::InnerIterator it(M_, k); it; ++it) t.emplace_back(it.row(), n + it.col(), it.value());
    N_.resize(ny_, n + ny_);
    N_.setFromTriplets(t.begin(), t.end());
    z_.resize(n + ny_);
}

// x = J^-1 b, from the guess in x.
void CoupledStep::krylovSolve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
    krylovIterations_ += krylov_->solve(b, x);
    ++krylovSolves_;
}

void CoupledStep::solveHat(Eigen::VectorXd& b) const {
    if (krylov_) {
        Eigen::VectorXd x = Eigen::VectorXd::Zero(b.size());
        krylovSolve(b, x);
        b.swap(x);
    } else if (direct_) {
        direct_->solveInPlace(b);
    } else {
        band_.solveInPlace(b.data());
    }
}

// (For the step map only: never with the Krylov solve, which stores no K.)
void CoupledStep::solveHat(Eigen::MatrixXd& B) const {
    if (direct_) {
        direct_->solveInPlace(B);
        return;
    }
    for (long j = 0; j < B.cols(); ++j) band_.solveInPlace(B.col(j).data());
}

void CoupledStep::updateConstants() {
    if (matrixFree_) return;  // every step evaluates the residual with the loads of its time
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(nx_), y0 = Eigen::VectorXd::Zero(ny_);
    step_.evaluate(x0, y0, c_, d_);
    powerSteps_ = 0;  // the cached power holds the old constants
    chat_.resize(c_.size());
    for (long u = 0; u < c_.size(); ++u) chat_[hatOf_[u]] = -rowScale_[u] * c_[u];
}

void CoupledStep::advance(Eigen::VectorXd& y, Eigen::VectorXd& x) {
    const long nx = nx_, ny = y.size();
    if (matrixFree_) {
        // K y + c and M y + d: the residual and the new history at x = 0.
        step_.evaluate(zeroX_, y, r0_, y0_);
        krylovRhs_ = -rowScale_.cwiseProduct(r0_);
        // The guess: the last solution extrapolated linearly in time (into
        // the storage of the one before, which it replaces).
        if (lastCount_ >= 2) beforeLast_ = 2.0 * last_ - beforeLast_;
        else if (lastCount_ == 1) beforeLast_ = last_;
        else beforeLast_.setZero(nx);
        krylovSolve(krylovRhs_, beforeLast_);
        last_.swap(beforeLast_);
        lastCount_ = std::min(lastCount_ + 1, 2);
        y = y0_;
        y.noalias() += Lhat_ * last_;
        x.resize(nx);
        for (long u = 0; u < nx; ++u) x[u] = step_.xScale[u] * last_[u];
        return;
    }
    auto xh = z_.head(nx);
    z_.tail(ny) = y;
    xh.noalias() = Khat_ * y;
    xh += chat_;
    if (direct_) {
        sweep_ = xh;
        direct_->solveInPlace(sweep_);
        xh = sweep_;
    } else {
        band_.solveInPlace(xh.data());
    }
    y.noalias() = N_ * z_;
    y += d_;
    x.resize(nx);
    for (long u = 0; u < nx; ++u) x[u] = step_.xScale[u] * xh[hatOf_[u]];
}

Eigen::VectorXd CoupledStep::rightSide(const Eigen::VectorXd& y) const {
    Eigen::VectorXd b(nx_);
    if (matrixFree_) {
        Eigen::VectorXd r, yn;
        step_.evaluate(zeroX_, y, r, yn);
        b = -rowScale_.cwiseProduct(r);
    } else {
        const Eigen::VectorXd t = Khat_ * y + chat_;
        for (int u = 0; u < nx_; ++u) b[u] = t[hatOf_[u]];
    }
    return b;
}

Eigen::VectorXd CoupledStep::newHistory(const Eigen::VectorXd& x, const Eigen::VectorXd& y) const {
    if (matrixFree_) {
        Eigen::VectorXd r, yn;
        step_.evaluate(x, y, r, yn);
        return yn;
    }
    Eigen::VectorXd xh(nx_);
    for (int u = 0; u < nx_; ++u) xh[hatOf_[u]] = x[u] / step_.xScale[u];
    return Lhat_ * xh + M_ * y + d_;
}

Eigen::MatrixXd CoupledStep::stepMatrix() const {
    if (matrixFree_)
        throw std::runtime_error("coupled strategy: the step's matrix needs the history's matrices, which the Krylov solve "
                                 "does not store; use solver.factorisation = \"sparse\"");
    Eigen::MatrixXd X = Eigen::MatrixXd(Khat_);
    solveHat(X);
    Eigen::MatrixXd S = Lhat_ * X;
    S += Eigen::MatrixXd(M_);
    return S;
}

void CoupledStep::advanceMany(Eigen::VectorXd& y, long steps) {
    const long ny = ny_;
    if (steps <= 0) return;
    if (matrixFree_) throw std::logic_error("coupled strategy: steps at once with the Krylov solve (no stored history)");
    if (ny > 12000)
        throw std::runtime_error("coupled strategy: propagating " + std::to_string(steps) + " steps at once needs a dense " +
                                 std::to_string(ny) + "^2 matrix; refine less or step directly (solver.propagate = false)");
    if (powerSteps_ != steps) {
        // One step as an augmented matrix A = [S s; 0 1].
        Eigen::MatrixXd A = Eigen::MatrixXd::Zero(ny + 1, ny + 1);
        Eigen::MatrixXd X(nx_, ny + 1);
        X.leftCols(ny) = Eigen::MatrixXd(Khat_);
        X.col(ny) = chat_;
        solveHat(X);  // the step's unknowns for each column of [K c]
        A.topRows(ny) = Lhat_ * X;
        A.topLeftCorner(ny, ny) += Eigen::MatrixXd(M_);
        A.block(0, ny, ny, 1) += d_;
        A(ny, ny) = 1.0;
        // A^steps by repeated squaring.
        Eigen::MatrixXd P = Eigen::MatrixXd::Identity(ny + 1, ny + 1), T(ny + 1, ny + 1);
        for (long m = steps; m > 0; m >>= 1) {
            if (m & 1) {
                T.noalias() = P * A;
                P.swap(T);
            }
            if (m > 1) {
                T.noalias() = A * A;
                A.swap(T);
            }
        }
        power_.swap(P);
        powerSteps_ = steps;
    }
    Eigen::VectorXd ya(ny + 1);
    ya.head(ny) = y;
    ya[ny] = 1.0;
    y.noalias() = power_.topRows(ny) * ya;
}

void CoupledStep::solveJacobian(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
    Eigen::VectorXd r(b.size());
    for (long u = 0; u < b.size(); ++u) r[hatOf_[u]] = rowScale_[u] * b[u];
    solveHat(r);
    x.resize(b.size());
    for (long u = 0; u < x.size(); ++u) x[u] = step_.xScale[u] * r[hatOf_[u]];
}

long CoupledStep::factorNonZeros() const {
    if (krylov_) return krylov_->storedEntries();
    return direct_ ? direct_->factorEntries() : band_.storage();
}

std::string CoupledStep::factorisation() const {
    if (krylov_) return krylov_->describe() + (note_.empty() ? "" : "; " + note_);
    if (direct_) return direct_->describe();
    return "band LU (lower " + std::to_string(band_.lower()) + ", upper " + std::to_string(band_.upper()) + ")";
}

}  // namespace unifsi
