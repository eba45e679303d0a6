// make bench-factor: the sparse direct libraries on the project's own coupled
// matrices (issue 36).  For the 20x5 beam on meshes 40x10 to 1280x320, both
// formulations, static, Euler and BDF2: the factor's entries, the symbolic
// analysis and the numeric factorisation (s), one solve with the factor (the
// step's floor, us), the setup of the coupled step, the peak memory, and the
// backward error of a solve; for MUMPS (METIS), UMFPACK, Eigen's SparseLU
// (COLAMD) and, for comparison, the Krylov solve (BiCGSTAB + multigrid).
// Whether the displacement system is symmetric (or can be made so by a
// diagonal scaling) is measured on its unscaled matrix.
//
// Each configuration runs in a child process of its own (fork), so that its
// peak memory (VmHWM) is its own; the child writes one CSV line.
// Output: reports/bench/factor.csv and factor.md.
#include "coupled_step.hpp"
#include "resources.hpp"
#include "run.hpp"
#include "study.hpp"
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace unifsi;
using namespace unifsi::study;

namespace {

struct Case {
    int nx, ny;
    std::string formulation, scheme, library;
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double seconds(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// ||A - A^T||_F / ||A||_F, and the same for the symmetric part of the
// sign pattern: whether A_ij A_ji > 0 wherever either is non-zero (the
// condition for a diagonal scaling D A to be symmetric).
void symmetry(const Eigen::SparseMatrix<double>& A, double& asym, double& signMismatch) {
    const Eigen::SparseMatrix<double> At = A.transpose();
    asym = (A - At).norm() / A.norm();
    const Eigen::SparseMatrix<double> P = A.cwiseProduct(At);
    long bad = 0, total = 0;
    for (int k = 0; k < A.outerSize(); ++k)
        for (Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it) {
            if (it.row() == it.col()) continue;
            ++total;
            if (!(P.coeff(it.row(), it.col()) > 0)) ++bad;
        }
    signMismatch = total ? double(bad) / total : 0.0;
}

// One configuration, in the child: the CSV line's fields after the case's own.
std::string measure(const std::string& scenePath, const Case& c) {
    std::vector<std::string> sets = {"mesh.nx=" + std::to_string(c.nx), "mesh.ny=" + std::to_string(c.ny),
                                     "formulation=\"" + c.formulation + "\"", "solver.strategy=\"coupled\"",
                                     "solver.factorisation=\"" + c.library + "\""};
    if (c.scheme == "static") sets.push_back("time={\"scheme\":\"static\"}");
    else sets.push_back("time.scheme=\"" + c.scheme + "\"");
    Limits limits;
    limits.maxMemoryBytes = 0.9 * physicalMemoryBytes();
    Scene scene = loadScene(scenePath, sets, limits);
    const Mesh mesh = buildMesh(scene.mesh);
    auto form = makeFormulation(scene, mesh);
    const auto t0 = std::chrono::steady_clock::now();
    if (c.scheme == "static") {
        form->solveSteady();
    } else {
        form->advance();  // BDF2's start step has a system of its own: the second is the run's
        form->advance();
    }
    const double setup = seconds(t0);
    const CoupledStep* step = form->coupledStep();
    const int n = step->unknowns();
    // The floor: one solve with the factor (or the Krylov solve from zero).
    Eigen::VectorXd b = Eigen::VectorXd::Ones(n);
    std::vector<double> t;
    const int reps = step->iterative() ? 1 : std::max(3, 200000 / n);
    for (int r = 0; r < (step->iterative() ? 2 : 5); ++r) {
        const auto s0 = std::chrono::steady_clock::now();
        for (int k = 0; k < reps; ++k) {
            step->solveFactorised(b);
            b /= std::max(1.0, b.cwiseAbs().maxCoeff());
        }
        t.push_back(1e6 * seconds(s0) / reps);
    }
    // The backward error of one solve, on the equilibrated system.
    const auto& J = step->equilibratedJacobian();
    Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0), x = rhs;
    step->solveFactorised(x);
    double normA = 0;
    for (int k = 0; k < J.outerSize(); ++k) {
        double row = 0;
        for (CoupledStep::RowMatrix::InnerIterator it(J, k); it; ++it) row += std::abs(it.value());
        normA = std::max(normA, row);
    }
    double backward = NAN;
    {
        // The band and the sparse factors solve in their own (reordered) order:
        // solveJacobian maps back to the unknowns' order, unscaled.
        Eigen::VectorXd xs;
        Eigen::VectorXd bu = rhs.cwiseQuotient(step->rowScales());
        step->solveJacobian(bu, xs);
        const Eigen::VectorXd X = Eigen::Map<const Eigen::VectorXd>(step->unknownScales().data(), n);
        const Eigen::VectorXd z = xs.cwiseQuotient(X);
        backward = (J * z - rhs).cwiseAbs().maxCoeff() / (normA * z.cwiseAbs().maxCoeff() + 1.0);
    }
    std::string sym = ",";
    if (c.formulation == "displacement" && c.library == "umfpack") {
        // The unscaled J = R^-1 J^ X^-1.
        Eigen::SparseMatrix<double> A = J;
        const Eigen::VectorXd X = Eigen::Map<const Eigen::VectorXd>(step->unknownScales().data(), n);
        for (int k = 0; k < A.outerSize(); ++k)
            for (Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it)
                it.valueRef() /= step->rowScales()[it.row()] * X[it.col()];
        double asym = NAN, mismatch = NAN;
        symmetry(A, asym, mismatch);
        sym = fmt(asym, 3) + "," + fmt(mismatch, 3);
    }
    std::ostringstream o;
    o.precision(6);
    o << n << ',' << J.nonZeros() << ",\"" << step->factorisation() << "\"," << step->factorNonZeros() << ','
      << step->estimatedFactorBytes() / 1048576.0 << ',' << step->analysisSeconds() << ',' << step->factorSeconds() << ','
      << setup << ',' << median(t) << ',' << backward << ',' << peakResidentBytes() / 1048576.0 << ','
      << step->meanIterations() << ',' << sym;
    return o.str();
}

const char* usage =
    "usage: bench_factor [--quick] [--out DIR]\n"
    "The coupled step's sparse direct solve by MUMPS (METIS), UMFPACK and Eigen's SparseLU (COLAMD),\n"
    "and the Krylov solve, on the 20x5 beam's coupled matrices, 40x10 to 1280x320, both formulations,\n"
    "static, Euler and BDF2: factor entries, analysis, factorisation and solve times, peak memory,\n"
    "backward error; each in a process of its own.  Writes DIR/factor.csv and DIR/factor.md (default\n"
    "reports/bench).  About 30 minutes on one core; --quick: 40x10 to 160x40; --filter TEXT: only the\n"
    "cases whose \"MESH FORMULATION SCHEME LIBRARY\" holds TEXT (e.g. \"160x40 displacement euler\").\n";

}  // namespace

int main(int argc, char** argv) {
    std::string out = "reports/bench";
    bool quick = false;
    std::string filter;  // only the cases whose "mesh formulation scheme library" holds it
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::cout << usage;
            return 0;
        } else if (a == "--quick") {
            quick = true;
        } else if (a == "--filter" && i + 1 < argc) {
            filter = argv[++i];
        } else if (a == "--out" && i + 1 < argc) {
            out = argv[++i];
        } else {
            std::cerr << "bench_factor: unknown argument '" << a << "'\n" << usage;
            return 2;
        }
    }
    const std::string scene = "studies/scenes/beam20x5.json", sceneVp = "studies/scenes/beam20x5_vp.json";
    std::vector<std::pair<int, int>> meshes = {{40, 10}, {80, 20}, {160, 40}, {320, 80}, {640, 160}, {1280, 320}};
    if (quick) meshes.resize(3);
    std::vector<Case> cases;
    for (const auto& [nx, ny] : meshes)
        for (const std::string f : {"displacement", "velocity-pressure"})
            for (const std::string sc : {"static", "euler", "bdf2"})
                for (const std::string lib : {"auto", "mumps", "umfpack", "eigen", "krylov"}) {
                    const long cells = long(nx) * ny;
                    if (lib == "mumps" && !directLibraryAvailable(DirectLibrary::mumps)) continue;  // make bench-factor builds it
                    if (lib == "auto" && cells > 12800) continue;         // the band's range: the others above
                    if (lib != "umfpack" && lib != "auto" && sc == "bdf2") continue;  // BDF2's pattern is Euler's
                    if (lib == "eigen" && cells > (f == "displacement" ? 102400 : 51200)) continue;  // > 1.4 GB of fill
                    if (lib == "krylov" && cells < 12800) continue;
                    if (lib == "mumps" && cells > 204800 && f != "displacement") continue;  // its fill: 2 x UMFPACK's
                    const std::string name = std::to_string(nx) + "x" + std::to_string(ny) + " " + f + " " + sc + " " + lib;
                    if (name.find(filter) == std::string::npos) continue;
                    cases.push_back({nx, ny, f, sc, lib});
                }
    makeDirectories(out);
    std::ostringstream csv;
    csv << "mesh,cells,formulation,scheme,requested,unknowns,matrix_entries,factorisation,factor_entries,"
           "estimated_factor_mb,analysis_s,factor_s,setup_s,solve_us,backward_error,peak_memory_mb,krylov_iterations,"
           "asymmetry,sign_mismatch\n";
    const auto start = std::chrono::steady_clock::now();
    int done = 0;
    for (const Case& c : cases) {
        ++done;
        std::fprintf(stderr, "[%d/%zu] %dx%d %s %s %s (%.0f s so far)\n", done, cases.size(), c.nx, c.ny,
                     c.formulation.c_str(), c.scheme.c_str(), c.library.c_str(), seconds(start));
        int fd[2];
        if (pipe(fd) != 0) return 3;
        const pid_t pid = fork();
        if (pid == 0) {
            close(fd[0]);
            std::string line;
            try {
                line = measure(c.formulation == "displacement" ? scene : sceneVp, c);
            } catch (const std::exception& e) {
                line = std::string("failed: ") + e.what();
            }
            (void)!write(fd[1], line.data(), line.size());
            close(fd[1]);
            _exit(0);
        }
        close(fd[1]);
        std::string line;
        char buf[4096];
        for (ssize_t k; (k = read(fd[0], buf, sizeof buf)) > 0;) line.append(buf, k);
        close(fd[0]);
        int status = 0;
        waitpid(pid, &status, 0);
        if (line.empty()) line = "failed: the child died (status " + std::to_string(status) + ")";
        if (line.rfind("failed", 0) == 0) std::fprintf(stderr, "  %s\n", line.c_str());
        const std::string mesh = std::to_string(c.nx) + "x" + std::to_string(c.ny);
        csv << mesh << ',' << long(c.nx) * c.ny << ',' << c.formulation << ',' << c.scheme << ',' << c.library << ','
            << (line.rfind("failed", 0) == 0 ? ",,\"" + line + "\",,,,,,,,,,," : line) << '\n';
    }
    writeFileAtomically(out + "/factor.csv", csv.str());
    std::fprintf(stderr, "bench_factor: %s/factor.csv (%.0f s)\n", out.c_str(), seconds(start));
    return 0;
}
