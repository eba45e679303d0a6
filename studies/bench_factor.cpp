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
#include "strategies/coupled_step.hpp"
#include "core/memory.hpp"
#include "run/run.hpp"
#include "study.hpp"
#include <sys/wait.h>
#include <unistd.h>
#ifdef UNIFSI_MUMPS
#include <dmumps_c.h>
#include <smumps_c.h>
#endif
#include <functional>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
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
// The case's scene: the beam on its mesh, formulation and scheme, the coupled
// strategy with the given solver.factorisation (and any further settings).
Scene caseScene(const std::string& scenePath, const Case& c, const std::string& library, std::vector<std::string> more = {}) {
    std::vector<std::string> sets = {"mesh.nx=" + std::to_string(c.nx), "mesh.ny=" + std::to_string(c.ny),
                                     "formulation=\"" + c.formulation + "\"", "solver.strategy=\"coupled\"",
                                     "solver.factorisation=\"" + library + "\""};
    sets.insert(sets.end(), more.begin(), more.end());
    if (c.scheme == "static") sets.push_back("time={\"scheme\":\"static\"}");
    else sets.push_back("time.scheme=\"" + c.scheme + "\"");
    Limits limits;
    limits.maxMemoryBytes = 0.9 * physicalMemoryBytes();
    return loadScene(scenePath, sets, limits);
}

std::string measure(const std::string& scenePath, const Case& c) {
    Scene scene = caseScene(scenePath, c, c.library);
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

// f() in a child process (fork), so that its peak memory is its own: its
// string, or "failed: ..." with the exception's message or the child's end.
std::string inChild(const std::function<std::string()>& f) {
    int fd[2];
    if (pipe(fd) != 0) return std::string("failed: pipe");
    const pid_t pid = fork();
    if (pid == 0) {
        close(fd[0]);
        std::string line;
        try {
            line = f();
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
    return line.empty() ? "failed: the child died (status " + std::to_string(status) + ")" : line;
}

std::vector<std::string> fields(const std::string& line);
double number(const std::string& s);
std::string cpuName();

// --mumps-variants refines every solve to this backward error.
constexpr double kRefineTarget = 1e-14;

// mumps_variants.md from its CSV: per case, each variant against the double
// full-rank factor (note: a paragraph on where the rows come from).
std::string variantsMarkdown(const std::string& csvText, double minutes, const std::string& note) {
    std::ostringstream md;
    md << "# A smaller factor: MUMPS in single precision and block low-rank (make bench-factor VARIANTS=1)\n\n"
       << "The coupled step's equilibrated matrices of the 20x5 beam (dt = 1e-4 s), factorised by MUMPS (PORD "
          "ordering, as the solver's `mumps`; METIS for the BLR forms, which cluster with it) in four forms: double precision full rank, single precision, and "
          "block low-rank (ICNTL(35) = 2, dropping threshold CNTL(7)) in double and in single. Every solve is "
          "refined in double on J until its backward error max|J x - b| / (||J|| max|x| + max|b|) is at most "
       << kRefineTarget << " (at most 20 solves), so every variant returns the same accuracy; `solves` counts "
          "them and the solve time includes them all (median of 3). Entries: MUMPS's INFOG(35) (the entries "
          "stored, after compression; INFOG(29) for full rank); MUMPS MB: its INFOG(22), the memory its factorisation used; peak MB: the process's "
          "peak resident memory over what it held before (the matrix copies and the factor). One core ("
       << cpuName() << "; OpenBLAS on one thread)"
       << (std::isfinite(minutes) ? ", program " + std::string(unifsiVersion()) + ", " + fmt(minutes, 2) + " minutes in all" : std::string())
       << ".\n\nThe BLR forms: Debian 12's MUMPS 5.5.1 crashed (SIGSEGV, \"the child died (status 11)\") on every "
          "640x160 matrix, in SCOTCH_graphBuild called by its BLR clustering of the separators (mumps_scotch_kway), "
          "with METIS or PORD as the ordering alike; it ran on 1280x320, and on 160x40 and smaller no front is "
          "large enough for BLR (the full-rank factor is stored).\n";
    {
        std::istringstream in(csvText);
        std::string line, group;
        std::getline(in, line);
        double ref = NAN, refEntries = NAN;
        while (std::getline(in, line)) {
            const std::vector<std::string> f = fields(line);
            if (f.size() < 14) continue;
            const std::string g = f[0] + " " + f[2] + ", " + f[3];
            if (g != group) {
                group = g;
                ref = refEntries = NAN;
                md << "\n## " << g << " (" << f[5] << " unknowns)\n\n| variant | factor entries (M) | vs double | MUMPS MB | "
                      "peak MB | analysis s | factor s | solves | solve ms | vs double | backward error |\n"
                      "|---|---|---|---|---|---|---|---|---|---|---|\n";
            }
            if (f[6].empty()) {
                md << "| " << f[4] << " | " << f[12] << " ||||||||||\n";
                continue;
            }
            const double entries = number(f[8]), ms = number(f[10]);
            if (f[4] == "double") ref = ms, refEntries = entries;
            md << "| " << f[4] << " | " << fmt(entries / 1e6, 3) << " | " << fmt(entries / refEntries, 3) << " | " << f[9]
               << " | " << fmt(number(f[13]), 4) << " | " << fmt(number(f[6]), 3) << " | " << fmt(number(f[7]), 3) << " | "
               << f[11] << " | " << fmt(ms, 3) << " | " << fmt(ms / ref, 3) << " | " << fmt(number(f[12]), 2) << " |\n";
        }
    }
    if (!note.empty()) md << "\n" << note << "\n";
    return md.str();
}

#ifdef UNIFSI_MUMPS
// --mumps-variants: what a smaller factor buys (issue 36's targets: memory and
// the solve's cost are both the factor's size). MUMPS on the coupled step's
// equilibrated matrix J in four forms: double full rank (the solver's
// "mumps"), single precision, and block low-rank (BLR, ICNTL(35) = 2,
// CNTL(7) the dropping threshold) in double and in single; a solve is refined
// in double on J (x += S^-1 (b - J x)) until its backward error is at most
// kRefineTarget, so every variant returns the same accuracy and its cost
// counts every solve it needed.
constexpr int kMumpsComm = -987654;  // the sequential MUMPS's MPI_COMM_WORLD
long mumpsEntries(int v) { return v >= 0 ? long(v) : -long(v) * 1000000L; }

struct VariantSpec {
    const char* name;
    bool single;
    double blr;  // CNTL(7); 0: full rank
};
constexpr VariantSpec kVariants[] = {{"double", false, 0}, {"single", true, 0}, {"double BLR 1e-8", false, 1e-8},
                                     {"single BLR 1e-5", true, 1e-5}};

double residentNow() {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) * 1024.0;
    return NAN;
}

// One variant (in a process of its own: its peak memory over what J took):
// analysis s, factor s, entries, MUMPS's INFOG(22) MB, solve ms, solves, backward error, peak MB.
template <class Struc, class Real>
std::string mumpsVariant(void (*call)(Struc*), const Eigen::SparseMatrix<double>& A, const VariantSpec& v) {
    {
        std::ofstream clear("/proc/self/clear_refs");
        clear << "5";  // VmHWM back to VmRSS: the peak below is this variant's
    }
    const double rss0 = residentNow();
    const int n = int(A.rows());
    std::vector<int> irn(A.nonZeros()), jcn(A.nonZeros());
    std::vector<Real> a(A.nonZeros());
    for (int j = 0; j < A.outerSize(); ++j)
        for (int k = A.outerIndexPtr()[j]; k < A.outerIndexPtr()[j + 1]; ++k) {
            irn[k] = A.innerIndexPtr()[k] + 1;
            jcn[k] = j + 1;
            a[k] = Real(A.valuePtr()[k]);
        }
    Struc m{};
    m.comm_fortran = kMumpsComm;
    m.par = 1;
    m.sym = 0;
    m.job = -1;
    call(&m);
    m.icntl[0] = m.icntl[1] = m.icntl[2] = -1;
    m.icntl[3] = 0;
    // PORD, as the solver's MUMPS (deterministic); BLR with METIS, which also
    // clusters its fronts' variables (with PORD, MUMPS 5.5.1's BLR crashed on 640x160)
    m.icntl[6] = v.blr > 0 ? 5 : 4;
    m.icntl[7] = 0;  // J is equilibrated already
    if (v.blr > 0) {
        m.icntl[34] = 2;  // ICNTL(35): BLR in the factorisation and the solve
        m.cntl[6] = Real(v.blr);
    }
    m.n = n;
    m.nnz = A.nonZeros();
    m.irn = irn.data();
    m.jcn = jcn.data();
    m.a = a.data();
    auto t0 = std::chrono::steady_clock::now();
    m.job = 1;
    call(&m);
    const double analysis = seconds(t0);
    t0 = std::chrono::steady_clock::now();
    for (int attempt = 0;; ++attempt) {
        m.job = 2;
        call(&m);
        if ((m.infog[0] == -8 || m.infog[0] == -9) && attempt < 3) {
            m.icntl[13] = 2 * std::max(m.icntl[13], 20);
            continue;
        }
        break;
    }
    const double factor = seconds(t0);
    if (m.infog[0] < 0) {
        const int e = m.infog[0];
        m.job = -2;
        call(&m);
        return "failed: MUMPS INFOG(1) = " + std::to_string(e);
    }
    // INFOG(35): the entries stored (after BLR compression; INFOG(29) without it)
    const long entries = mumpsEntries(m.infog[34] != 0 ? m.infog[34] : m.infog[28]);
    const int memMB = m.infog[21];                   // INFOG(22): MB effectively used by the factorisation
    std::vector<Real> r(n);
    auto solve = [&](const Eigen::VectorXd& b, Eigen::VectorXd& x, int& solves, double& be) {
        double normA = 0;
        {
            Eigen::VectorXd rowSum = Eigen::VectorXd::Zero(n);
            for (int j = 0; j < A.outerSize(); ++j)
                for (Eigen::SparseMatrix<double>::InnerIterator it(A, j); it; ++it) rowSum[it.row()] += std::abs(it.value());
            normA = rowSum.maxCoeff();
        }
        x.setZero(n);
        Eigen::VectorXd res = b;
        for (solves = 0; solves < 20;) {
            for (int i = 0; i < n; ++i) r[i] = Real(res[i]);
            m.nrhs = 1;
            m.lrhs = n;
            m.rhs = r.data();
            m.job = 3;
            call(&m);
            ++solves;
            for (int i = 0; i < n; ++i) x[i] += double(r[i]);
            res = b - A * x;
            be = res.cwiseAbs().maxCoeff() / (normA * x.cwiseAbs().maxCoeff() + b.cwiseAbs().maxCoeff());
            if (!(be > kRefineTarget)) break;
        }
    };
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
    Eigen::VectorXd x;
    int solves = 0;
    double be = NAN;
    std::vector<double> t;
    for (int rep = 0; rep < 3; ++rep) {
        t0 = std::chrono::steady_clock::now();
        solve(b, x, solves, be);
        t.push_back(1e3 * seconds(t0));
    }
    m.job = -2;
    call(&m);
    std::ostringstream o;
    o.precision(6);
    o << analysis << ',' << factor << ',' << entries << ',' << memMB << ',' << median(t) << ',' << solves << ',' << be << ','
      << (peakResidentBytes() - rss0) / 1048576.0;
    return o.str();
}

// The coupled step's equilibrated J of the case, without a factor: the Krylov
// path with one iteration (its failure ends the step after J is built).
Eigen::SparseMatrix<double> coupledMatrix(const std::string& scenePath, const Case& c) {
    Scene scene = caseScene(scenePath, c, "krylov", {"solver.krylov_max_iterations=1"});
    const Mesh mesh = buildMesh(scene.mesh);
    auto form = makeFormulation(scene, mesh);
    try {
        if (c.scheme == "static") form->solveSteady();
        else form->advance();
    } catch (const std::exception&) {
        // expected: one Krylov iteration does not converge
    }
    if (!form->coupledStep()) throw std::runtime_error("no coupled step");
    return Eigen::SparseMatrix<double>(form->coupledStep()->equilibratedJacobian());
}

int mumpsVariants(const std::string& out, bool quick, const std::string& filter, const std::string& only) {
    const std::string scene = "studies/scenes/beam20x5.json", sceneVp = "studies/scenes/beam20x5_vp.json";
    std::vector<Case> cases;
    const std::vector<std::pair<int, int>> meshes = quick ? std::vector<std::pair<int, int>>{{80, 20}, {160, 40}}
                                                          : std::vector<std::pair<int, int>>{{640, 160}, {1280, 320}};
    for (const auto& [nx, ny] : meshes)
        for (const std::string f : {"displacement", "velocity-pressure"})
            for (const std::string sc : {"static", "euler"}) {
                const std::string name = std::to_string(nx) + "x" + std::to_string(ny) + " " + f + " " + sc;
                if (name.find(filter) == std::string::npos) continue;
                cases.push_back({nx, ny, f, sc, "mumps"});
            }
    std::ostringstream csv;
    csv << "mesh,cells,formulation,scheme,variant,unknowns,analysis_s,factor_s,factor_entries,mumps_memory_mb,solve_ms,"
           "solves,backward_error,peak_memory_mb\n";
    const auto start = std::chrono::steady_clock::now();
    // A child per case builds J; a grandchild per variant factorises it.
    int done = 0;
    for (const Case& c : cases) {
        ++done;
        std::fprintf(stderr, "[%d/%zu] %dx%d %s %s (%.0f s so far)\n", done, cases.size(), c.nx, c.ny, c.formulation.c_str(),
                     c.scheme.c_str(), seconds(start));
        const std::string lines = inChild([&]() {
            const Eigen::SparseMatrix<double> A = coupledMatrix(c.formulation == "displacement" ? scene : sceneVp, c);
            std::string all;
            for (const VariantSpec& v : kVariants) {
                if (std::string(v.name).find(only) == std::string::npos) continue;
                std::fprintf(stderr, "  %s\n", v.name);
                const std::string row = inChild([&]() {
                    return v.single ? mumpsVariant<SMUMPS_STRUC_C, float>(smumps_c, A, v)
                                    : mumpsVariant<DMUMPS_STRUC_C, double>(dmumps_c, A, v);
                });
                if (row.rfind("failed", 0) == 0) std::fprintf(stderr, "  %s\n", row.c_str());
                all += std::string(v.name) + "," + std::to_string(A.rows()) + "," +
                       (row.rfind("failed", 0) == 0 ? ",,,,,,\"" + row + "\"," : row) + "\n";
            }
            return all;
        });
        const std::string mesh = std::to_string(c.nx) + "x" + std::to_string(c.ny);
        std::istringstream in(lines);
        for (std::string l; std::getline(in, l);)
            csv << mesh << ',' << long(c.nx) * c.ny << ',' << c.formulation << ',' << c.scheme << ',' << l << '\n';
        if (lines.rfind("failed", 0) == 0) std::fprintf(stderr, "  %s\n", lines.c_str());
    }
    makeDirectories(out);
    writeFileAtomically(out + "/mumps_variants.csv", csv.str());
    writeFileAtomically(out + "/mumps_variants.md", variantsMarkdown(csv.str(), seconds(start) / 60, ""));
    std::fprintf(stderr, "bench_factor: %s/mumps_variants.csv (%.0f s)\n", out.c_str(), seconds(start));
    return 0;
}
#endif

// A CSV line's fields (double quotes group a field holding commas).
std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> f(1);
    bool quoted = false;
    for (char c : line) {
        if (c == '"') quoted = !quoted;
        else if (c == ',' && !quoted) f.emplace_back();
        else f.back() += c;
    }
    return f;
}

double number(const std::string& s) {
    try {
        return s.empty() ? NAN : std::stod(s);
    } catch (const std::exception&) {
        return NAN;
    }
}

std::string cpuName() {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

// The tables: per formulation and scheme, every mesh and library; the solve's
// cost per cell against the 40x10 one of the same formulation and scheme, and
// the bytes of the factor read per solve (16 per entry: L and U, each value
// read once forward or backward with its index half as wide) over its time.
std::string markdown(const std::string& csv, double totalSeconds, const std::string& note = "") {
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    const std::vector<std::string> head = fields(line);
    std::vector<std::map<std::string, std::string>> rows;
    while (std::getline(in, line)) {
        const std::vector<std::string> f = fields(line);
        std::map<std::string, std::string> r;
        for (size_t k = 0; k < head.size() && k < f.size(); ++k) r[head[k]] = f[k];
        rows.push_back(r);
    }
    // One table per formulation and scheme, the meshes in order within it.
    auto rank = [](const std::map<std::string, std::string>& r) {
        const std::string& sc = r.at("scheme");
        return std::make_pair(r.at("formulation"), sc == "static" ? 0 : sc == "euler" ? 1 : 2);
    };
    std::stable_sort(rows.begin(), rows.end(), [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
    std::map<std::string, double> base;  // formulation + scheme: the 40x10 auto solve's us per cell
    for (const auto& r : rows)
        if (r.at("mesh") == "40x10" && r.at("requested") == "auto")
            base[r.at("formulation") + r.at("scheme")] = number(r.at("solve_us")) / number(r.at("cells"));
    std::ostringstream o;
    o << "# The coupled step's sparse direct solve, per library (make bench-factor)\n\n"
      << "The 20x5 beam's coupled matrices (studies/scenes/beam20x5.json and beam20x5_vp.json, dt = 1e-4 s), "
      << "equilibrated as the coupled step solves them; each configuration in a process of its own, one core ("
      << cpuName() << ", " << unifsiBuild() << "; OpenBLAS on one thread). Program " << unifsiVersion() << ", "
      << (std::isfinite(totalSeconds) ? fmt(totalSeconds / 60, 2) + " minutes in all" : std::string("tables from factor.csv")) << ".\n\n"
      << (note.empty() ? std::string() : note + "\n\n")
      << "Columns: the solve `solver.factorisation` asked for (`auto`: what the coupled strategy chooses: the band LU "
      << "on small meshes, UMFPACK above), the one used, the factor's entries (L and U; the band's envelope; the "
      << "multigrid's stored entries), the size the symbolic analysis predicted (UMFPACK: CHOLMOD's count, "
      << "1.25 x 8 bytes an entry; MUMPS: its INFOG(16)), the analysis and numeric factorisation, the coupled "
      << "step's setup (probing, equilibration, factorisation), one solve with the factor (median of 5; the Krylov "
      << "solve: from a zero guess, median of 2), that solve per cell against the 40x10 `auto` solve per cell of the "
      << "same formulation and scheme, the factor's bytes read per solve (16 an entry) over the solve's time, the "
      << "backward error max|J x - b| / (||J|| max|x| + max|b|) of a solve, the run's peak resident memory.\n\n";
    std::string group;
    for (const auto& r : rows) {
        const std::string g = r.at("formulation") + ", " + r.at("scheme");
        if (g != group) {
            group = g;
            o << "\n## " << g << "\n\n| mesh | asked | used | unknowns | factor entries (M) | predicted MB | analysis s | "
                 "factor s | setup s | solve ms | per cell vs 40x10 | GB/s | backward error | peak MB |\n"
                 "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        }
        if (r.at("factorisation").rfind("failed", 0) == 0) {
            o << "| " << r.at("mesh") << " | " << r.at("requested") << " | " << r.at("factorisation") << " |||||||||||\n";
            continue;
        }
        const double cells = number(r.at("cells")), us = number(r.at("solve_us")), entries = number(r.at("factor_entries"));
        const auto b = base.find(r.at("formulation") + r.at("scheme"));
        const double ratio = b != base.end() ? us / cells / b->second : NAN;
        const bool krylov = r.at("factorisation").rfind("BiCGSTAB", 0) == 0;
        const double predicted = number(r.at("estimated_factor_mb"));
        o << "| " << r.at("mesh") << " | " << r.at("requested") << " | " << r.at("factorisation")
          << (krylov ? " (" + fmt(number(r.at("krylov_iterations")), 3) + " iterations)" : std::string()) << " | "
          << r.at("unknowns") << " | " << fmt(entries / 1e6, 3) << " | " << (predicted > 0 ? fmt(predicted, 3) : "-") << " | "
          << fmt(number(r.at("analysis_s")), 2) << " | " << fmt(number(r.at("factor_s")), 3) << " | "
          << fmt(number(r.at("setup_s")), 3) << " | " << fmt(us / 1000, 3) << " | " << fmt(ratio, 3) << " | "
          << (krylov ? "-" : fmt(16 * entries / (us * 1e-6) / 1e9, 3)) << " | " << fmt(number(r.at("backward_error")), 2)
          << " | " << fmt(number(r.at("peak_memory_mb")), 4) << " |\n";
    }
    o << "\n## Is the displacement system symmetric?\n\n| mesh | ||J - J^T|| / ||J|| | off-diagonal pairs with J_ij J_ji <= 0 |\n|---|---|---|\n";
    for (const auto& r : rows)
        if (!r.at("asymmetry").empty() && r.at("scheme") == "euler")
            o << "| " << r.at("mesh") << " | " << r.at("asymmetry") << " | " << r.at("sign_mismatch") << " |\n";
    o << "\nA diagonal scaling D J can be symmetric only where J_ij and J_ji have the same sign (and the same "
         "pattern); the fraction of pairs where they do not is the second column. So CHOLMOD (a Cholesky "
         "factorisation) does not apply to the coupled system as it stands; UMFPACK's symmetric strategy uses "
         "the symmetry of its pattern only.\n";
    return o.str();
}

const char* usage =
    "usage: bench_factor [--quick] [--out DIR]\n"
    "The coupled step's sparse direct solve by MUMPS (METIS), UMFPACK and Eigen's SparseLU (COLAMD),\n"
    "and the Krylov solve, on the 20x5 beam's coupled matrices, 40x10 to 1280x320, both formulations,\n"
    "static, Euler and BDF2: factor entries, analysis, factorisation and solve times, peak memory,\n"
    "backward error; each in a process of its own.  Writes DIR/factor.csv and DIR/factor.md (default\n"
    "reports/bench).  About 30 minutes on one core; --quick: 40x10 to 160x40; --filter TEXT: only the\n"
    "cases whose \"MESH FORMULATION SCHEME LIBRARY\" holds TEXT (e.g. \"160x40 displacement euler\");\n"
    "--markdown CSV: only write DIR/factor.md from a factor.csv made before (--note TEXT: a paragraph\n"
    "saying where its rows come from).\n"
    "--mumps-variants (a MUMPS build): MUMPS in double, single precision and block low-rank, each solve\n"
    "refined in double to the same backward error, on 640x160 and 1280x320 (--quick: 80x20, 160x40),\n"
    "both formulations, static and Euler: DIR/mumps_variants.csv and .md (--variant TEXT: only those whose\n"
    "name holds TEXT, e.g. \"BLR\"); --variants-markdown CSV: only write DIR/mumps_variants.md from it\n"
    "(--note TEXT: where its rows come from).\n";

}  // namespace

int main(int argc, char** argv) {
    std::string out = "reports/bench";
    bool quick = false;
    std::string filter;  // only the cases whose "mesh formulation scheme library" holds it
    std::string fromCsv;  // --markdown: factor.md from this factor.csv, nothing run
    std::string note;     // --note: a paragraph for factor.md (where its rows come from)
    bool variants = false;  // --mumps-variants: MUMPS single / BLR against double
    std::string variantFilter;  // --variant: only the variants whose name holds it
    std::string variantsCsv;    // --variants-markdown: mumps_variants.md from this CSV, nothing run
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::cout << usage;
            return 0;
        } else if (a == "--quick") {
            quick = true;
        } else if (a == "--note" && i + 1 < argc) {
            note = argv[++i];
        } else if (a == "--markdown" && i + 1 < argc) {
            fromCsv = argv[++i];
        } else if (a == "--mumps-variants") {
            variants = true;
        } else if (a == "--variants-markdown" && i + 1 < argc) {
            variantsCsv = argv[++i];
        } else if (a == "--variant" && i + 1 < argc) {
            variantFilter = argv[++i];
        } else if (a == "--filter" && i + 1 < argc) {
            filter = argv[++i];
        } else if (a == "--out" && i + 1 < argc) {
            out = argv[++i];
        } else {
            std::cerr << "bench_factor: unknown argument '" << a << "'\n" << usage;
            return 2;
        }
    }
    // --markdown, --variants-markdown: a table rewritten from its CSV, nothing run.
    auto fromFile = [&](const std::string& csvPath, const std::string& file,
                        const std::function<std::string(const std::string&)>& write) {
        std::ifstream in(csvPath);
        if (!in) {
            std::cerr << "bench_factor: cannot read " << csvPath << "\n";
            return 2;
        }
        std::stringstream ss;
        ss << in.rdbuf();
        makeDirectories(out);
        writeFileAtomically(out + "/" + file, write(ss.str()));
        return 0;
    };
    if (!fromCsv.empty()) return fromFile(fromCsv, "factor.md", [&](const std::string& c) { return markdown(c, NAN, note); });
    if (!variantsCsv.empty())
        return fromFile(variantsCsv, "mumps_variants.md", [&](const std::string& c) { return variantsMarkdown(c, NAN, note); });
    if (variants) {
#ifdef UNIFSI_MUMPS
        return mumpsVariants(out, quick, filter, variantFilter);
#else
        std::cerr << "bench_factor: --mumps-variants needs MUMPS (make bench-factor VARIANTS=1 builds it)\n";
        return 2;
#endif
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
        const std::string line = inChild([&]() { return measure(c.formulation == "displacement" ? scene : sceneVp, c); });
        if (line.rfind("failed", 0) == 0) std::fprintf(stderr, "  %s\n", line.c_str());
        const std::string mesh = std::to_string(c.nx) + "x" + std::to_string(c.ny);
        csv << mesh << ',' << long(c.nx) * c.ny << ',' << c.formulation << ',' << c.scheme << ',' << c.library << ','
            << (line.rfind("failed", 0) == 0 ? ",,\"" + line + "\",,,,,,,,,,," : line) << '\n';
    }
    writeFileAtomically(out + "/factor.csv", csv.str());
    writeFileAtomically(out + "/factor.md", markdown(csv.str(), seconds(start)));
    std::fprintf(stderr, "bench_factor: %s/factor.csv (%.0f s)\n", out.c_str(), seconds(start));
    return 0;
}
