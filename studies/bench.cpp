// make bench: the cost of a time step of the 20x5 beam, per formulation and
// solution strategy, on meshes 40x10 to 1280x320, one core; and the static
// deflection of the 1280x320 beam against the Richardson value.
//
// Each configuration runs as its own `unifsi run` process (so that its peak
// memory is its own), several times; the time per step excludes the first two
// steps (the coupled strategy's probing and factorisation) and is reported as
// the median with the spread (min-max).  The floor is measured in this
// process: one pair of triangular solves with the factorised coupled system
// of the same mesh and formulation -- the least an implicit step can cost.
// Output: reports/bench/bench.csv and bench.md (with machine and compiler).
#include "run/run.hpp"
#include "formulations/displacement_solver.hpp"
#include "study.hpp"
#include "formulations/velocity_pressure_solver.hpp"
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>

using namespace unifsi;
using namespace unifsi::study;

namespace {

struct Config {
    std::string formulation, strategy, label;
    std::vector<std::string> sets;
};

struct Mesh2 {
    int nx, ny, steps;
    int reps = 0;  // repetitions (0: the bench's)
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Runs `unifsi run` and returns its peak resident memory in MB (-1 on failure).
double runChild(const std::string& exe, const std::vector<std::string>& args) {
    pid_t pid = fork();
    if (pid == 0) {
        std::vector<char*> argv;
        argv.push_back(const_cast<char*>(exe.c_str()));
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(exe.c_str(), argv.data());
        std::perror("bench: execv");
        _exit(127);
    }
    int status = 0;
    struct rusage ru;
    if (wait4(pid, &status, 0, &ru) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
    return ru.ru_maxrss / 1024.0;  // KB on Linux
}

// The floor: microseconds per solve with the already factorised coupled system
// (`how`: solver.factorisation; `used` says which the step chose, `entries` its size),
// and in `productUs` one product with the (equilibrated) coupled matrix, median
// of 5: the unit an iterative solve's cost is counted in.
double floorMicroseconds(const std::string& scenePath, const Config& c, const Mesh2& m, const std::string& how,
                         int& unknowns, std::string& used, long& entries, double& productUs) {
    std::vector<std::string> sets = {"mesh.nx=" + std::to_string(m.nx), "mesh.ny=" + std::to_string(m.ny),
                                     "formulation=\"" + c.formulation + "\"", "solver.strategy=\"coupled\"",
                                     "solver.factorisation=\"" + how + "\""};
    for (const auto& s : c.sets) sets.push_back(s);
    Scene scene = loadScene(scenePath, sets);
    const Mesh mesh = buildMesh(scene.mesh);
    auto form = makeFormulation(scene, mesh);
    form->advance();
    form->advance();
    const CoupledStep* step = nullptr;
    step = form->coupledStep();
    unknowns = step->unknowns();
    used = step->factorisation();
    entries = step->factorNonZeros();
    Eigen::VectorXd b = Eigen::VectorXd::Ones(unknowns);
    std::vector<double> t;
    {
        const auto& J = step->equilibratedJacobian();
        Eigen::VectorXd w(unknowns);
        const int preps = std::max(5, int(2e7 / double(J.nonZeros())));
        for (int r = 0; r < 5; ++r) {
            auto t0 = std::chrono::steady_clock::now();
            for (int k = 0; k < preps; ++k) {
                w.noalias() = J * b;
                b[k % unknowns] += 1e-3 * w[k % unknowns];  // each product depends on the last
            }
            t.push_back(1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / preps);
        }
        productUs = median(t);
        t.clear();
        b.setOnes();
    }
    // An iterative solve (above kKrylovCells cells) takes a second or more: 3 of them.
    const int reps = step->iterative() ? 1 : std::max(20, 400000 / unknowns);
    for (int r = 0; r < (step->iterative() ? 3 : 5); ++r) {
        auto t0 = std::chrono::steady_clock::now();
        for (int k = 0; k < reps; ++k) {
            step->solveFactorised(b);
            b /= std::max(1.0, b.cwiseAbs().maxCoeff());
        }
        t.push_back(1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / reps);
    }
    return median(t);
}

// One solve of a segregated system (one component, one unknown per cell) on the
// mesh with the loops' LinearSolver (sparse LDL^T, factorised once; the call
// compares the coefficients with the factorised ones, as in the loops): the
// least each of a segregated step's solves costs.  The cost depends on the
// factor's pattern, not on the values: the 5-point matrix of the mesh's faces,
// -1 off the diagonal and 4.1 on it (positive definite).
double segregatedSolveMicroseconds(const std::string& scenePath, const Mesh2& m) {
    Scene scene = loadScene(scenePath, {"mesh.nx=" + std::to_string(m.nx), "mesh.ny=" + std::to_string(m.ny)});
    const Mesh mesh = buildMesh(scene.mesh);
    const int n = mesh.nCells();
    const std::vector<double> diag(n, 4.1), off(mesh.nInternalFaces(), -1.0);
    LinearSolver solver(LinearMethod::direct);
    Eigen::VectorXd b = Eigen::VectorXd::Ones(n), x = Eigen::VectorXd::Zero(n);
    solver.solve(diag, off, mesh.owner, mesh.neighbour, b, x);  // factorises
    std::vector<double> t;
    const int reps = std::max(20, 200000 / n);
    for (int r = 0; r < 5; ++r) {
        auto t0 = std::chrono::steady_clock::now();
        for (int k = 0; k < reps; ++k) {
            solver.solve(diag, off, mesh.owner, mesh.neighbour, b, x);
            b = x / std::max(1.0, x.cwiseAbs().maxCoeff());
        }
        t.push_back(1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / reps);
    }
    return median(t);
}

std::string machine() {
    std::string cpu = "unknown CPU";
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("model name", 0) == 0) {
            cpu = line.substr(line.find(':') + 2);
            break;
        }
    return cpu;
}

// The splitting error: the tip at the end of the same run, segregated against
// coupled ([0] segregated, [1] coupled).
struct Pair {
    double tip[2] = {NAN, NAN}, us[2] = {NAN, NAN};
    double segregatedOuter = NAN;
};

const char* usage =
    "usage: bench [--quick] [--reps N] [--out DIR]\n"
    "Times a step of the 20x5 beam (studies/scenes/beam20x5.json, Euler, dt = 1e-4 s) for the\n"
    "displacement and velocity-pressure formulations, segregated and coupled, on meshes\n"
    "40x10, 80x20, 160x40, 320x80, 640x160 and 1280x320 (the last two once; --quick: 40x10\n"
    "and 80x20, 1 repetition), one process per run, and the static 1280x320 beam against the\n"
    "Richardson value of 160x40 to 1280x320; writes DIR/bench.csv and DIR/bench.md (default\n"
    "DIR reports/bench).  About 20 minutes on one core (measured 18).\n";

std::string meshName(const Mesh2& m) { return std::to_string(m.nx) + "x" + std::to_string(m.ny); }

// The benchmark: every configuration on every mesh, then the tables that
// compare them (the prose in studies/templates/bench.md).
class Bench {
public:
    Bench(std::string exe, std::string out, int reps, bool quick)
        : exe(std::move(exe)), out(std::move(out)), reps(reps), quick(quick) {
        if (quick) {
            meshes.resize(2);
            meshes[0].steps = 200;
            meshes[1].steps = 40;
            this->reps = 1;
        }
    }

    // Returns false when a run failed (said on stderr).
    bool run() {
        makeDirectories(out + "/runs");
        csv << "formulation,strategy,mesh,cells,steps,repetitions,us_per_step_median,us_per_step_min,us_per_step_max,"
               "us_per_cell_step,outer_per_step,setup_s,peak_memory_mb,floor_us,ratio_to_floor,coupled_unknowns,"
               "factorisation,factor_entries,floor_sparse_lu_us,heap_allocations_per_step,krylov_iterations_per_step,"
               "matrix_product_us\n";
        const int total = static_cast<int>(meshes.size() * configs.size());
        int done = 0;
        const auto start = std::chrono::steady_clock::now();
        for (const auto& m : meshes)
            for (const auto& c : configs) {
                ++done;
                double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                std::fprintf(stderr, "[%d/%d] %s, %dx%d%s\n", done, total, c.label.c_str(), m.nx, m.ny,
                             done > 1 ? (", about " + std::to_string(int(elapsed / (done - 1) * (total - done + 1))) + " s left").c_str() : "");
                if (!timeStep(c, m)) return false;
            }
        std::string thirty, statics;
        if (!quick && !thirtySecondRuns(thirty)) return false;
        if (!quick && !staticRichardson(statics)) return false;
        writeFileAtomically(out + "/bench.csv", csv.str());
        writeFileAtomically(out + "/bench.md", fillTemplate("studies/templates/bench.md",
                                                            {{"reps", std::to_string(reps)},
                                                             {"machine", machine()},
                                                             {"compiler", std::string("g++ ") + __VERSION__},
                                                             {"version", unifsiVersion()},
                                                             {"steps", rows.str()},
                                                             {"splitting", splittingRows()},
                                                             {"solves", solvesRows()},
                                                             {"target", targetRows()},
                                                             {"thirty_seconds", thirty},
                                                             {"static", statics}}));
        if (!quick && out == "reports/bench")
            writeIndex(out, "reports", "bench", "make bench",
                       {{"bench.md", "cost of a time step per formulation, strategy and mesh (40x10 to 1280x320): us/step, us/cell-step, outer loops, setup, peak memory, and the ratio to one coupled solve (also .csv); the static 1280x320 beam against Richardson"},
                        {"factor.md", "the sparse direct libraries on the coupled matrices (UMFPACK, MUMPS, Eigen's SparseLU, the Krylov solve), 40x10 to 1280x320: factor entries, analysis, factorisation and solve times, bytes read per second, backward error, peak memory; whether the system is symmetric (made by make bench-factor; also .csv)"}});
        return true;
    }

private:
    const std::string exe, out, scenePath = "studies/scenes/beam20x5.json";
    int reps;
    const bool quick;
    std::vector<Mesh2> meshes = {{40, 10, 2000}, {80, 20, 400}, {160, 40, 60}, {320, 80, 14}, {640, 160, 8, 1}, {1280, 320, 6, 1}};
    // The sparse LU's floor is measured up to this many cells (640x160: a 1.4 GB
    // factor for the displacement formulation; 1280x320 would need several times that).
    static constexpr int kSparseFloorCells = 110000;
    struct Floor {
        double us = 0, sparseUs = NAN, productUs = NAN;
        int unknowns = 0;
        std::string used;
        long entries = 0;
    };
    std::map<std::string, Floor> floors;  // formulation + mesh: measured once for both strategies
    const std::vector<Config> configs = {
        {"displacement", "segregated", "displacement, segregated (tolerance 1e-6)", {}},
        {"displacement", "coupled", "displacement, coupled", {}},
        {"velocity-pressure", "segregated", "velocity-pressure, segregated (2 correctors, 4 outer loops)",
         {"pressure_bc=\"normal-momentum\""}},
        {"velocity-pressure", "coupled", "velocity-pressure, coupled", {"pressure_bc=\"normal-momentum\""}},
    };
    std::ostringstream csv, rows;       // the step table
    std::map<std::string, Pair> pairs;  // formulation + mesh
    std::vector<std::string> pairOrder;

    // One configuration on one mesh, reps times: its row of the step table.
    bool timeStep(const Config& c, const Mesh2& m) {
        const std::string mesh = meshName(m), key = c.formulation + " " + mesh;
        if (!floors.count(key)) {
            Floor f;
            std::string usedSparse;
            long entriesSparse = 0;
            int unknownsSparse = 0;
            double productSparse = 0;
            f.us = floorMicroseconds(scenePath, c, m, "auto", f.unknowns, f.used, f.entries, f.productUs);
            if (f.used.rfind("sparse", 0) == 0) f.sparseUs = f.us;
            else if (m.nx * m.ny <= kSparseFloorCells)
                f.sparseUs = floorMicroseconds(scenePath, c, m, "sparse", unknownsSparse, usedSparse, entriesSparse, productSparse);
            floors[key] = f;
        }
        const Floor& fl = floors.at(key);
        const double floorUs = fl.us, floorSparseUs = fl.sparseUs;
        const int unknowns = fl.unknowns;
        const std::string& used = fl.used;
        const long entries = fl.entries;
        const int reps = m.reps > 0 ? m.reps : this->reps;
        std::vector<double> us, mem;
        double outer = 0, setup = 0, allocations = 0, krylov = 0;
        const std::string dir = out + "/runs/" + c.formulation + "-" + c.strategy + "-" + mesh;
        for (int r = 0; r < reps; ++r) {
            std::vector<std::string> args = {"run", scenePath, "--out", dir,
                                             "--set", "formulation=\"" + c.formulation + "\"",
                                             "--set", "solver.strategy=\"" + c.strategy + "\"",
                                             "--set", "mesh.nx=" + std::to_string(m.nx),
                                             "--set", "mesh.ny=" + std::to_string(m.ny),
                                             "--set", "time.end=" + fmt(m.steps * 1e-4, 10),
                                             "--set", "output.probe_every=" + std::to_string(m.steps)};
            for (const auto& s : c.sets) args.insert(args.end(), {"--set", s});
            // The segregated loops' splitting error is measured here, not refused.
            // Its splitting check (coupled solves beside the run) is off: the
            // peak memory is the loops' own.
            if (c.strategy == "segregated")
                args.insert(args.end(), {"--set", "solver.allow_unconverged=true", "--set", "solver.splitting_check=false"});
            const double mb = runChild(exe, args);
            if (mb < 0) {
                std::fprintf(stderr, "bench: the run in %s failed\n", dir.c_str());
                return false;
            }
            json sum = loadJson(dir + "/summary.json");
            us.push_back(sum["wall_time_per_later_step_us"].get<double>());
            mem.push_back(sum.value("peak_memory_mb", mb));  // the run's own (wait4's maxrss holds this process's image)
            outer = sum["outer_iterations"]["mean"].get<double>();
            if (!pairs.count(key)) pairOrder.push_back(key);
            pairs[key].tip[c.strategy == "coupled"] = sum["probes"]["tip"]["y"]["final"].get<double>();
            setup = sum["wall_time_first_two_steps_s"].get<double>();
            allocations = sum["heap_allocations_per_later_step"].get<double>();
            krylov = sum["strategy"].value("krylov_iterations_per_solve", 0.0);
        }
        const double med = median(us);
        Pair& pair = pairs[key];
        pair.us[c.strategy == "coupled"] = med;
        if (c.strategy == "segregated") pair.segregatedOuter = outer;
        const int cells = m.nx * m.ny;
        const double peak = *std::max_element(mem.begin(), mem.end());
        const double lo = *std::min_element(us.begin(), us.end()), hi = *std::max_element(us.begin(), us.end());
        csv << c.formulation << ',' << c.strategy << ',' << mesh << ',' << cells << ',' << m.steps << ',' << reps << ','
            << fmt(med, 6) << ',' << fmt(lo, 6) << ',' << fmt(hi, 6) << ',' << fmt(med / cells, 4) << ',' << fmt(outer, 4)
            << ',' << fmt(setup, 4) << ',' << fmt(peak, 4) << ',' << fmt(floorUs, 5) << ',' << fmt(med / floorUs, 4)
            << ',' << unknowns << ",\"" << used << "\"," << entries << ',' << (std::isnan(floorSparseUs) ? "" : fmt(floorSparseUs, 5)) << ','
            << fmt(allocations, 4) << ',' << fmt(krylov, 4) << ',' << fmt(fl.productUs, 4) << '\n';
        rows << "| " << c.formulation << " | " << c.strategy << " | " << mesh << " | " << fmt(med, 4) << " | "
             << fmt(lo, 4) << "–" << fmt(hi, 4) << " | " << fmt(med / cells, 3) << " | " << fmt(outer, 3) << " | "
             << fmt(setup, 3) << " | " << fmt(peak, 4) << " | " << fmt(floorUs, 4) << " | " << fmt(med / floorUs, 3) << " | "
             << used << " (" << entries << ") | " << (std::isnan(floorSparseUs) ? "not measured (memory)" : fmt(floorSparseUs, 4)) << " | "
             << fmt(allocations, 4) << " | " << (c.strategy == "coupled" && krylov > 0 ? fmt(krylov, 3) : "") << " | "
             << fmt(fl.productUs, 3) << " |\n";
        return true;
    }

    // Segregated against coupled at the end of the same steps.
    std::string splittingRows() const {
        std::ostringstream md;
        for (const std::string& key : pairOrder) {
            const Pair& p = pairs.at(key);
            const std::string mesh = key.substr(key.find(' ') + 1);
            int steps = 0;
            for (const auto& m : meshes)
                if (meshName(m) == mesh) steps = m.steps;
            md << "| " << key.substr(0, key.find(' ')) << " | " << mesh << " | " << steps << " | " << fmt(p.tip[1], 6) << " | "
               << fmt((p.tip[0] - p.tip[1]) / p.tip[1], 3) << " | " << fmt(p.us[0] / p.us[1], 3) << " |\n";
        }
        return md.str();
    }

    // The cost target (3 times the 40x10 coupled step's cost per cell) counted
    // in products with the coupled matrix, beside the coupled step measured.
    std::string targetRows() const {
        std::ostringstream md;
        for (const auto& m : meshes) {
            const std::string mesh = meshName(m);
            for (const char* form : {"displacement", "velocity-pressure"}) {
                const std::string key = std::string(form) + " " + mesh, small = std::string(form) + " 40x10";
                if (!pairs.count(key) || !pairs.count(small) || !floors.count(key)) continue;
                const double cells = double(m.nx) * m.ny, target = 3.0 * pairs.at(small).us[1] / 400.0 * cells;
                const double product = floors.at(key).productUs, step = pairs.at(key).us[1];
                md << "| " << form << " | " << mesh << " | " << fmt(target, 4) << " | " << fmt(product, 4) << " | "
                   << fmt(target / product, 3) << " | " << fmt(step, 4) << " | " << fmt(step / product, 3) << " | "
                   << fmt(step / target, 3) << " |\n";
            }
        }
        return md.str();
    }

    // The segregated loops against the solves they make: 2 per outer loop for
    // the displacement formulation, 2 + correctors (the paper's 2) per outer
    // loop for the velocity-pressure one.
    std::string solvesRows() const {
        std::ostringstream md;
        for (const auto& m : meshes) {
            const double one = segregatedSolveMicroseconds(scenePath, m);
            const std::string mesh = meshName(m);
            for (const char* form : {"displacement", "velocity-pressure"}) {
                const Pair& p = pairs.at(std::string(form) + " " + mesh);
                const double solves = (std::string(form) == "displacement" ? 2.0 : 4.0) * p.segregatedOuter;
                md << "| " << form << " | " << mesh << " | " << fmt(solves, 3) << " | " << fmt(one, 3) << " | "
                   << fmt(solves * one, 4) << " | " << fmt(p.us[0], 4) << " | " << fmt(solves * one / p.us[0], 2) << " |\n";
            }
        }
        return md.str();
    }

    // The static deflection of the beam (displacement formulation, coupled:
    // the Krylov solve above kKrylovCells cells) on 160x40 to 1280x320, and
    // the Richardson value of the last three meshes and of the three before:
    // the target, 1280x320 within 0.01% of it.
    bool staticRichardson(std::string& md) const {
        const std::vector<Mesh2> ms = {{160, 40, 0}, {320, 80, 0}, {640, 160, 0}, {1280, 320, 0}};
        std::vector<double> tip, wall, peak, its;
        std::vector<std::string> used;
        for (const auto& m : ms) {
            const std::string dir = out + "/runs/static-" + meshName(m);
            std::fprintf(stderr, "bench: the static beam, %s\n", meshName(m).c_str());
            const double mb = runChild(exe, {"run", scenePath, "--out", dir, "--set", "time={\"scheme\":\"static\"}", "--set",
                                             "solver.strategy=\"coupled\"", "--set", "mesh.nx=" + std::to_string(m.nx), "--set",
                                             "mesh.ny=" + std::to_string(m.ny)});
            if (mb < 0) {
                std::fprintf(stderr, "bench: the run in %s failed\n", dir.c_str());
                return false;
            }
            const json sum = loadJson(dir + "/summary.json");
            tip.push_back(sum["probes"]["tip"]["y"]["final"].get<double>());
            wall.push_back(sum["wall_time_s"].get<double>());
            peak.push_back(sum.value("peak_memory_mb", mb));
            its.push_back(sum["strategy"].value("krylov_iterations_per_solve", 0.0));
            used.push_back(sum["strategy"].value("coupled_solve", std::string()));
        }
        // Richardson from three meshes refined by 2: order p and extrapolated value.
        auto richardson = [](double a, double b, double c, double& p) {
            p = observedOrder(a - b, b - c);
            return c + (c - b) / (std::pow(2.0, p) - 1.0);
        };
        double pFine = 0, pCoarse = 0;
        const double fine = richardson(tip[1], tip[2], tip[3], pFine), coarse = richardson(tip[0], tip[1], tip[2], pCoarse);
        std::ostringstream o;
        o << "\n## The static beam on 160x40 to 1280x320 (displacement formulation, coupled)\n\n"
          << "Tip deflection (20, 0), plane strain; the coupled solve as `auto` chooses (the band LU on small meshes, the "
          << "sparse direct factor above). Richardson values from 320x80-1280x320 (order "
          << fmt(pFine, 3) << ") and from 160x40-640x160 (order " << fmt(pCoarse, 3) << ").\n\n"
          << "| mesh | tip [m] | against Richardson (320-1280) | against Richardson (160-640) | wall s | peak MB | solve | iterations |\n"
          << "|---|---|---|---|---|---|---|---|\n";
        for (size_t k = 0; k < ms.size(); ++k)
            o << "| " << meshName(ms[k]) << " | " << fmt(tip[k], 8) << " | " << fmt((tip[k] - fine) / fine, 3) << " | "
              << fmt((tip[k] - coarse) / coarse, 3) << " | " << fmt(wall[k], 3) << " | " << fmt(peak[k], 4) << " | " << used[k]
              << " | " << (its[k] > 0 ? fmt(its[k], 3) : "") << " |\n";
        o << "\nRichardson value " << fmt(fine, 8) << " m (320-1280), " << fmt(coarse, 8)
          << " m (160-640). Target: 1280x320 within 1e-4 of it: " << fmt(std::abs(tip[3] - fine) / fine, 3) << " (320-1280), "
          << fmt(std::abs(tip[3] - coarse) / coarse, 3) << " (160-640).\n";
        md = o.str();
        return true;
    }

    // The wall-time target: a 30 s Euler run of the 40x10 beam (3e5 steps),
    // coupled; its section of bench.md into `md`.
    bool thirtySecondRuns(std::string& md) const {
        std::ostringstream o;
        o << "\n## A 30 s run (3e5 steps, 40x10, Euler, dt = 1e-4 s, coupled, probes every 100 steps)\n\n"
          << reps << " repetition(s): the median and the spread (min-max) of the wall time.\n\n"
          << "| formulation | wall [s] (median) | spread |\n|---|---|---|\n";
        for (const auto& c : configs) {
            if (c.strategy != "coupled") continue;
            const std::string dir = out + "/runs/" + c.formulation + "-coupled-30s";
            std::vector<double> wall;
            for (int r = 0; r < reps; ++r) {
                std::fprintf(stderr, "bench: the 30 s run, %s (%d/%d)\n", c.label.c_str(), r + 1, reps);
                std::vector<std::string> args = {"run", scenePath, "--out", dir, "--set", "formulation=\"" + c.formulation + "\"",
                                                 "--set", "solver.strategy=\"coupled\"", "--set", "time.end=30", "--set",
                                                 "output.probe_every=100"};
                for (const auto& s : c.sets) args.insert(args.end(), {"--set", s});
                if (runChild(exe, args) < 0) {
                    std::fprintf(stderr, "bench: the run in %s failed\n", dir.c_str());
                    return false;
                }
                wall.push_back(loadJson(dir + "/summary.json")["wall_time_s"].get<double>());
            }
            o << "| " << c.formulation << " | " << fmt(median(wall), 4) << " | "
              << fmt(*std::min_element(wall.begin(), wall.end()), 4) << "–" << fmt(*std::max_element(wall.begin(), wall.end()), 4)
              << " |\n";
        }
        md = o.str();
        return true;
    }
};

}  // namespace

int main(int argc, char** argv) {
    std::string out = "reports/bench";
    int reps = 3;
    bool quick = false;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::printf("%s", usage);
            return 0;
        } else if (a == "--quick") {
            quick = true;
        } else if (a == "--reps" && i + 1 < argc) {
            reps = std::atoi(argv[++i]);
        } else if (a == "--out" && i + 1 < argc) {
            out = argv[++i];
        } else {
            std::fprintf(stderr, "bench: unknown argument '%s' (see --help)\n", a.c_str());
            return 2;
        }
    }
    if (reps < 1) {
        std::fprintf(stderr, "bench: --reps must be at least 1\n");
        return 2;
    }
    std::string exe = std::string(argv[0]);
    exe = exe.substr(0, exe.find_last_of('/') + 1) + "unifsi";
    if (!Bench(exe, out, reps, quick).run()) return 1;
    std::fprintf(stderr, "bench: wrote %s/bench.csv and bench.md\n", out.c_str());
    return 0;
}
