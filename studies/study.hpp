// What every study driver needs: run a scene with a cache keyed on the
// scene's content and the program version, report progress, read the
// results back from summary.json / probes.csv, write outputs whole.
#pragma once
#include "io/output.hpp"
#include "plot/plot.hpp"
#include "run/run.hpp"
#include "io/signal.hpp"
#include "observed_order.hpp"
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <functional>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <csignal>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <sstream>

const char* unifsiVersion();
const char* unifsiSourceHash();
const char* unifsiBuild();

namespace unifsi::study {

using analytic::observedOrder;

inline std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// A study's solver section: the strategy, and for the segregated loops
// solver.allow_unconverged (the studies measure their splitting error: an
// unconverged step is the quantity, reported in their tables, not a failure).
inline json solverOf(const std::string& strategy) {
    json j = {{"strategy", strategy}};
    if (strategy == "segregated") j["allow_unconverged"] = true;
    return j;
}

inline json loadJson(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError("cannot read " + path);
    return json::parse(in);
}

// A probe series read back from probes.csv.
struct Series {
    std::vector<double> t;
    std::vector<std::vector<double>> columns;  // one per header column after t
    std::vector<std::string> names;
    const std::vector<double>& column(const std::string& name) const {
        for (size_t i = 0; i < names.size(); ++i)
            if (names[i] == name) return columns[i];
        throw InputError("probes.csv: no column " + name);
    }
};

// A CSV field as a double: strtod, which (unlike std::stod) takes subnormal
// values such as 1e-320 -- a probe far ahead of a wave front has them.
inline double csvNumber(const std::string& v, const std::string& path) {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || (*end != '\0' && *end != '\r')) throw InputError(path + ": \"" + v + "\" is not a number");
    return x;
}

// probes.csv by the program's own reader (solver/plot/plot.hpp: strict, a torn
// or edited file refused with its line), as columns.
inline Series readProbes(const std::string& path) {
    const ProbeTable p = readProbesCsv(path);
    Series s;
    s.names = p.names;
    s.columns.resize(s.names.size());
    for (const auto& row : p.rows) {
        s.t.push_back(row[0]);
        for (size_t i = 0; i < s.names.size(); ++i) s.columns[i].push_back(row[i + 1]);
    }
    return s;
}

// fields.csv read back: its columns by name (comment and blank lines skipped).
struct CellTable {
    std::vector<std::string> names;
    std::vector<std::vector<double>> columns;
    const std::vector<double>& column(const std::string& name) const {
        for (size_t i = 0; i < names.size(); ++i)
            if (names[i] == name) return columns[i];
        throw InputError("fields.csv: no column " + name);
    }
};

inline CellTable readFieldsCsv(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError("cannot read " + path);
    CellTable t;
    std::string line, v;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::stringstream ls(line);
        if (t.names.empty()) {
            while (std::getline(ls, v, ',')) t.names.push_back(v);
            t.columns.resize(t.names.size());
            continue;
        }
        size_t k = 0;
        for (; k < t.names.size() && std::getline(ls, v, ','); ++k) t.columns[k].push_back(csvNumber(v, path));
        if (k != t.names.size()) throw InputError(path + ": a row with " + std::to_string(k) + " values, not " + std::to_string(t.names.size()));
    }
    return t;
}

// A planned run: a name (its folder), and the scene to run.
struct Run {
    std::string name;
    json scene;
};

// Where a study's runs are made: by the study itself (in this process or its
// children), or by other tools from a job list: --emit-jobs FILE writes the
// runs the cache lacks as lines of FILE, to be run by GNU parallel, Slurm or
// a shell, and --collect builds the report from the cache alone.  Set once
// from the command line (parseStudyArgs), read by Runner::runAll.
struct RunPlace {
    std::string emitJobs;  // non-empty: the job list to write instead of running
    bool collect = false;  // run nothing: a run missing from the cache is an error naming them all
    std::string unifsi = "build/unifsi";  // the program the job lines call: the one beside the study
};
inline RunPlace& runPlace() {
    static RunPlace place;
    return place;
}
// Thrown once the job list is written: the study ends there (exit status 0).
struct JobsWritten : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Runs each scene into dir/<name>/ unless that folder already holds the
// results of the same scene and program version (the cache key), printing
// "run i/N" with the time left, estimated from the runs done so far.
class Runner {
public:
    explicit Runner(std::string dir) : dir_(std::move(dir)) {}
    std::string folder(const std::string& name) const { return dir_ + "/" + name; }

    // jobs > 1: that many runs at a time, each in a child process (its wall
    // time then shares the machine: say so where it is reported).
    void runAll(const std::vector<Run>& runs, int jobs = 1) {
        if (!runPlace().emitJobs.empty()) writeJobs(runs, runPlace().emitJobs);  // throws JobsWritten
        if (runPlace().collect) requireCached(runs);
        auto start = std::chrono::steady_clock::now();
        int executed = 0, pending = 0;
        std::vector<std::string> failedNames;  // the study goes on past them, and fails at the end
        for (const auto& r : runs) pending += cached(r) ? 0 : 1;
        std::map<pid_t, std::string> active;
        auto reap = [&](bool block) {
            int status = 0;
            pid_t pid = waitpid(-1, &status, block ? 0 : WNOHANG);
            if (pid <= 0) return false;
            if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
                std::fprintf(stderr, "%s: failed\n", active[pid].c_str());
                failedNames.push_back(active[pid]);
            }
            active.erase(pid);
            return true;
        };
        for (size_t i = 0; i < runs.size(); ++i) {
            const Run& r = runs[i];
            if (cached(r)) {
                std::fprintf(stderr, "[%zu/%zu] %s: up to date (cached)\n", i + 1, runs.size(), r.name.c_str());
                continue;
            }
            while (jobs > 1 && static_cast<int>(active.size()) >= jobs) reap(true);  // wait for a free slot
            const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            const int finished = executed - static_cast<int>(active.size());
            std::string eta = finished > 0 ? ", about " + std::to_string(int(elapsed / finished * (pending - finished))) + " s left" : "";
            std::fprintf(stderr, "[%zu/%zu] %s: running%s\n", i + 1, runs.size(), r.name.c_str(), eta.c_str());
            ++executed;
            if (jobs <= 1) {
                try {
                    runOne(r);
                } catch (const IoError&) {
                    throw;  // the results cannot be written: no run can
                } catch (const std::exception& e) {
                    std::fprintf(stderr, "%s: failed: %s\n", r.name.c_str(), e.what());
                    failedNames.push_back(r.name);
                }
                continue;
            }
            std::fflush(nullptr);
            const pid_t parent = ::getpid();
            pid_t pid = fork();
            if (pid < 0) throw InputError("cannot start a run in a child process (fork failed)");
            if (pid == 0) {
                // The child dies with the study: a killed study leaves no run still writing.
                ::prctl(PR_SET_PDEATHSIG, SIGKILL);
                if (::getppid() != parent) _exit(1);  // the parent died before prctl
                int rc = 0;
                try {
                    runOne(r);
                } catch (const std::exception& e) {
                    std::fprintf(stderr, "%s: error: %s\n", r.name.c_str(), e.what());
                    rc = 1;
                }
                std::fflush(nullptr);
                _exit(rc);
            }
            active[pid] = r.name;
        }
        while (!active.empty()) reap(true);
        double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::fprintf(stderr, "%d runs executed (%d at a time), %zu cached, %.1f s\n", executed, std::max(jobs, 1),
                     runs.size() - executed, total);
        if (!failedNames.empty()) {
            std::string names;
            for (const auto& n : failedNames) names += (names.empty() ? "" : ", ") + n;
            throw InputError(std::to_string(failedNames.size()) + " of " + std::to_string(runs.size()) + " runs failed: " + names +
                             " (messages above; each one's summary.json under " + dir_ + "/ says why)");
        }
    }
    json summary(const std::string& name) const { return loadJson(folder(name) + "/summary.json"); }
    Series probes(const std::string& name) const { return readProbes(folder(name) + "/probes.csv"); }

private:
    std::string dir_;

    // A path as one word of a POSIX shell line: in single quotes, each ' as
    // '\'' (nothing inside single quotes is evaluated: no $(), no backquote);
    // a path that starts with '-' gets "./" so that no program reads it as an
    // option.  A newline would end the job's line: refused.
    static std::string shellWord(std::string path) {
        if (path.find('\n') != std::string::npos || path.find('\r') != std::string::npos)
            throw InputError("--emit-jobs: the path \"" + path + "\" holds a line break: a job list holds one job per line");
        if (!path.empty() && path[0] == '-') path = "./" + path;
        std::string w = "'";
        for (char c : path) w += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return w + "'";
    }

    // The runs the cache lacks as a job list: one line each, a self-contained
    // `unifsi run SCENE --out DIR` (through studies/run_job.sh, which then
    // writes the cache key, as runOne does); the scenes and keys in FILE.d/.
    // Paths are relative to the repository's top folder, where the lines run.
    void writeJobs(const std::vector<Run>& runs, const std::string& file) const {
        const std::string scenes = file + ".d";
        std::filesystem::create_directories(scenes);
        std::filesystem::create_directories(dir_);
        std::ostringstream lines;
        int n = 0;
        for (const Run& r : runs) {
            if (cached(r)) continue;
            const std::string scene = scenes + "/" + r.name + ".json", keyFile = scenes + "/" + r.name + ".key";
            writeFileAtomically(scene, r.scene.dump(2) + "\n");
            writeFileAtomically(keyFile, key(r));
            lines << "sh studies/run_job.sh " << shellWord(runPlace().unifsi) << ' ' << shellWord(scene) << ' '
                  << shellWord(folder(r.name)) << ' ' << shellWord(keyFile) << '\n';
            ++n;
        }
        writeFileAtomically(file, lines.str());
        throw JobsWritten(std::to_string(n) + " of " + std::to_string(runs.size()) + " runs written as jobs to " + file +
                          " (the others are cached); run its lines from the top folder (e.g. parallel --jobs 2 < " + file +
                          "), then the study again with --collect");
    }
    void requireCached(const std::vector<Run>& runs) const {
        std::string missing, foreign;
        int n = 0, nForeign = 0;
        for (const Run& r : runs) {
            if (cached(r)) continue;
            // A result for this scene, made by other sources or another build: named, with both.
            const std::string why = madeHere(r.name);
            if (readFile(folder(r.name) + "/cache-key").find("\n" + r.scene.dump() + "\n") != std::string::npos && !why.empty() &&
                why != "no summary.json") {
                foreign += std::string(nForeign++ ? "; " : "") + r.name + ": " + why;
                continue;
            }
            missing += (n++ ? ", " : "") + r.name;
        }
        if (nForeign > 0)
            throw InputError("--collect: " + std::to_string(nForeign) + " run(s) in " + dir_ +
                             " are refused (made by another program, or a file unlike its summary's checksum; rerun them with this build): " + foreign +
                             (n ? "; and " + std::to_string(n) + " are not in the cache: " + missing : std::string()));
        if (n > 0)
            throw InputError("--collect: " + std::to_string(n) + " of " + std::to_string(runs.size()) +
                             " runs are not in the cache " + dir_ + " (not run, failed, or made for another scene or "
                             "program): " + missing);
    }
    // A run that diverged is a result (the studies of stability report it);
    // one that did not converge without solver.allow_unconverged is not
    // cached and counts as failed: a study sets that key where it measures
    // the loops' splitting error.
    void runOne(const Run& r) const {
        Scene scene = parseScene(r.scene);
        ResultDir dir(folder(r.name));  // locked; the previous result set removed first
        RunResult result = runScene(scene, true, &dir);
        writeResults(dir, scene, result);
        const Verdict v = verdictOf(scene, result);
        if (result.solverFailed) throw std::runtime_error(result.divergence);
        if (v.unconvergedRefused) {
            std::string why;
            for (const auto& l : v.lines) why += (why.empty() ? "" : "; ") + l;
            throw DivergenceError(why);
        }
        dir.write("cache-key", key(r));
    }
    // The library sources that compute a run (not the study's own tables and
    // plots, nor the tests and documents), and the scene.
    // ...and the build that makes them (the compiler, the flags that change
    // rounding): results must not depend on where a run ran.
    static std::string key(const Run& r) {
        return std::string("library ") + unifsiSourceHash() + "\nbuild " + unifsiBuild() + "\n" + r.scene.dump() + "\n";
    }
    // Cached: the key matches and the run's own summary says it was made by
    // these sources and this build (a job list's run_job.sh copies the key
    // the study wrote, whatever program then ran the line).
    bool cached(const Run& r) const { return readFile(folder(r.name) + "/cache-key") == key(r) && madeHere(r.name).empty(); }
    // Empty if the run's summary.json was made by these library sources and
    // this build; else why not (missing, or which sources and build made it).
    std::string madeHere(const std::string& name) const {
        const std::string path = folder(name) + "/summary.json";
        if (!std::ifstream(path).good()) return "no summary.json";
        try {
            const json s = loadJson(path);
            const std::string h = s.value("source_hash", std::string("?")), b = s.value("build", std::string("?"));
            if (h == unifsiSourceHash() && b == unifsiBuild()) {
                // Its files as they were written: a torn or edited one is not a result.
                return checkRunFiles(folder(name), s);
            }
            return "made by library sources " + h + ", build \"" + b + "\"; this study is " + unifsiSourceHash() + ", \"" +
                   unifsiBuild() + "\"";
        } catch (const std::exception& e) {
            return std::string("unreadable summary.json: ") + e.what();
        }
    }
};

// The command line every study takes: --help, --out DIR, --quick.  Returns
// -1 to go on, or the exit status (0 after --help, 2 for a bad argument).
struct StudyArgs {
    std::string out;
    bool quick = false;
    int jobs = 1;
};
// The job-list arguments every study and exercise takes, written once: the
// program the job lines call (the unifsi beside the driver, or one folder up
// for build/exercises/), --emit-jobs FILE and --collect.
constexpr const char* kJobListUsage =
    "Every study also takes:\n"
    "  --emit-jobs FILE  write the runs the cache lacks as a job list (one `unifsi run` line each,\n"
    "                    the scenes in FILE.d/) instead of running them: run its lines from the\n"
    "                    top folder, with GNU parallel (make study-X ENGINE=parallel), Slurm\n"
    "                    (studies/slurm_jobs.sh) or any shell\n"
    "  --collect         run nothing: build the report from the cache, or list the runs missing\n";
inline void locateUnifsi(const std::string& self) {
    if (self.find('/') == std::string::npos) return;
    const std::string dir = self.substr(0, self.find_last_of('/') + 1);
    runPlace().unifsi = std::filesystem::exists(dir + "unifsi") || !std::filesystem::exists(dir + "../unifsi") ? dir + "unifsi"
                                                                                                          : dir + "../unifsi";
}
// True if argv[i] is one of them (i then past its value).
inline bool jobListArgument(int argc, char** argv, int& i) {
    const std::string arg = argv[i];
    if (arg == "--emit-jobs") {
        if (i + 1 >= argc || std::string(argv[i + 1]).rfind("--", 0) == 0 || !*argv[i + 1])
            throw InputError("--emit-jobs needs a value: the job list's file");
        if (!runPlace().emitJobs.empty()) throw InputError("--emit-jobs given twice (once is the most)");
        runPlace().emitJobs = argv[++i];
        return true;
    }
    if (arg == "--collect") {
        runPlace().collect = true;
        return true;
    }
    return false;
}
// jobListArgument with its refusal as a message and status 2 in rc (-1: none).
inline bool jobListArgumentOr2(int argc, char** argv, int& i, const char* name, int& rc) {
    try {
        return jobListArgument(argc, argv, i);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", name, e.what());
        rc = 2;
        return true;
    }
}
// 2 (with the message) if they conflict, else -1.
inline int checkJobListArguments(const char* name) {
    if (!runPlace().emitJobs.empty() && runPlace().collect) {
        std::fprintf(stderr, "%s: --emit-jobs and --collect exclude each other\n", name);
        return 2;
    }
    return -1;
}

inline int parseStudyArgs(int argc, char** argv, const char* name, const char* usage, StudyArgs& a) {
    locateUnifsi(argv[0]);
    std::set<std::string> seen;
    int rcJobList = -1;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            std::fputs(usage, stdout);
            std::fputs(kJobListUsage, stdout);
            return 0;
        } else if ((arg == "--out" || arg == "--jobs") && !seen.insert(arg).second) {
            std::fprintf(stderr, "%s: %s given twice (once is the most)\n", name, arg.c_str());
            return 2;
        } else if ((arg == "--out" || arg == "--jobs") &&
                   (i + 1 >= argc || !*argv[i + 1] || std::string(argv[i + 1]).rfind("--", 0) == 0)) {
            std::fprintf(stderr, "%s: %s needs a value\n", name, arg.c_str());
            return 2;
        } else if (arg == "--out") {
            a.out = argv[++i];
        } else if (arg == "--quick") {
            a.quick = true;
        } else if (jobListArgumentOr2(argc, argv, i, name, rcJobList)) {
            if (rcJobList >= 0) return rcJobList;
        } else if (arg == "--jobs") {
            // A whole number, all of it: "2.5" and "3abc" are not 2 and 3.
            const std::string v = argv[++i];
            a.jobs = v.size() <= 2 && v.find_first_not_of("0123456789") == std::string::npos ? std::atoi(v.c_str()) : 0;
            if (a.jobs < 1 || a.jobs > 64) {
                std::fprintf(stderr, "%s: --jobs needs a whole number from 1 to 64, got \"%s\"\n", name, v.c_str());
                return 2;
            }
        } else {
            std::fprintf(stderr, "%s: unknown argument %s (see --help)\n", name, arg.c_str());
            return 2;
        }
    }
    return checkJobListArguments(name);
}

// The whole main() of a study driver: its command line (parseStudyArgs),
// then Study(out, quick).run(jobs); any error ends it with its message on
// stderr and exit status 1.
template <class Study>
int studyMain(int argc, char** argv, const char* name, const char* usage, const char* defaultOut) {
    StudyArgs args{defaultOut};
    if (int rc = parseStudyArgs(argc, argv, name, usage, args); rc >= 0) return rc;
    try {
        Study(args.out, args.quick).run(args.jobs);
        std::fprintf(stderr, "%s: results in %s/\n", name, args.out.c_str());
        return 0;
    } catch (const JobsWritten& e) {
        std::fprintf(stderr, "%s: %s\n", name, e.what());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: error: %s\n", name, e.what());
        return 1;
    }
}

// A quantity on meshes refined by 2: the change on the finest [%], the
// observed order and the Richardson value from the last three (NaN when the
// changes do not shrink monotonically).  The one convergence helper of the studies.
struct Convergence {
    std::vector<double> v;
    double change = NAN, order = NAN, richardson = NAN;
};
inline Convergence converge(std::vector<double> v) {
    Convergence c;
    c.v = std::move(v);
    const size_t n = c.v.size();
    if (n < 2) return c;
    c.change = 100 * std::abs(c.v[n - 1] - c.v[n - 2]) / std::abs(c.v[n - 1]);
    if (n < 3) return c;
    const double d1 = c.v[n - 2] - c.v[n - 3], d2 = c.v[n - 1] - c.v[n - 2];
    if (d1 == 0 || d2 / d1 <= 0 || std::abs(d2) >= std::abs(d1)) return c;
    c.order = observedOrder(d1, d2);
    c.richardson = c.v[n - 1] + d2 / (std::pow(2.0, c.order) - 1);
    return c;
}
// Richardson extrapolation from meshes h and h/2 with a known order p.
inline double richardson(double coarse, double fine, double p) { return fine + (fine - coarse) / (std::pow(2.0, p) - 1); }

// A probe's signal (the beam's tip deflection) analysed once for every study:
// mean, extremes and frequency (analyseSignal), the envelope of the peaks
// above the mean, and the measures derived from them.
struct TipSignal {
    SignalStats stats;
    Envelope env;
    // The last peak below the first [%] (the paper's loss), and the same of the amplitude above the mean.
    double peakLoss() const { return env.peak.size() < 2 ? NAN : 100 * (1 - env.peak.back() / env.peak.front()); }
    double amplitudeLoss() const {
        return env.peak.size() < 2 ? NAN : 100 * (1 - (env.peak.back() - stats.mean) / (env.peak.front() - stats.mean));
    }
    double secondPeakLoss() const { return env.peak.size() < 2 ? NAN : 100 * (1 - env.peak[1] / env.peak[0]); }
    double peakSpan() const { return env.peak.size() < 2 ? NAN : env.t.back() - env.t.front(); }  // [s]
    // The amplitudes above the mean of the peaks after the first, fitted as
    // exp(rate t) by least squares on their logarithms: the growth per period
    // exp(rate / f) - 1 (NaN with fewer than three peaks).  The one fit of growth.
    double growthPerPeriod() const {
        if (env.peak.size() < 3 || !std::isfinite(stats.frequency)) return NAN;
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        int n = 0;
        for (size_t k = 1; k < env.peak.size(); ++k) {
            const double a = env.peak[k] - stats.mean;
            if (a <= 0) continue;
            sx += env.t[k], sy += std::log(a), sxx += env.t[k] * env.t[k], sxy += env.t[k] * std::log(a);
            ++n;
        }
        if (n < 2 || n * sxx - sx * sx <= 0) return NAN;
        const double rate = (n * sxy - sx * sy) / (n * sxx - sx * sx);
        return std::exp(rate / stats.frequency) - 1;
    }
};
// The analysis of the samples with t <= until (all by default).
inline TipSignal tipSignal(const std::vector<double>& t, const std::vector<double>& y,
                           double until = std::numeric_limits<double>::infinity()) {
    std::vector<double> tt, yy;
    const std::vector<double>* T = &t;
    const std::vector<double>* Y = &y;
    if (std::isfinite(until)) {
        for (size_t i = 0; i < t.size(); ++i)
            if (t[i] <= until) tt.push_back(t[i]), yy.push_back(y[i]);
        T = &tt, Y = &yy;
    }
    TipSignal s;
    s.stats = analyseSignal(*T, *Y);
    s.env = envelope(*T, *Y, s.stats.mean);
    return s;
}

// A table written three ways (stem.csv, stem.md, stem.tex) from one list of
// rows: the CSV with machine names and full digits as given, Markdown and
// LaTeX with the readers' headers.  The one table writer of the studies.
struct Table {
    std::vector<std::string> columns, headers;  // CSV names; Markdown/LaTeX headers (same count)
    std::vector<std::vector<std::string>> rows;
    Table(std::vector<std::string> c, std::vector<std::string> h) : columns(std::move(c)), headers(std::move(h)) {}
    void add(std::vector<std::string> r) {
        if (r.size() != columns.size() || headers.size() != columns.size()) throw std::logic_error("Table: a row of " + std::to_string(r.size()) + " cells, " +
                                                               std::to_string(columns.size()) + " columns");
        rows.push_back(std::move(r));
    }
    std::string csv() const {
        std::ostringstream o;
        for (size_t i = 0; i < columns.size(); ++i) o << (i ? "," : "") << columns[i];
        o << '\n';
        for (const auto& r : rows) {
            for (size_t i = 0; i < r.size(); ++i) o << (i ? "," : "") << r[i];
            o << '\n';
        }
        return o.str();
    }
    std::string markdown() const {
        std::ostringstream o;
        o << '|';
        for (const auto& h : headers) o << ' ' << h << " |";
        o << "\n|";
        for (size_t i = 0; i < headers.size(); ++i) o << "---|";
        o << '\n';
        for (const auto& r : rows) {
            o << '|';
            for (const auto& c : r) o << ' ' << c << " |";
            o << '\n';
        }
        return o.str();
    }
    std::string latex() const {
        auto esc = [](std::string t) {
            std::string e;
            for (char ch : t) e += (ch == '_' || ch == '%' || ch == '&' || ch == '#') ? std::string("\\") + ch : std::string(1, ch);
            return e;
        };
        std::ostringstream o;
        o << "\\begin{tabular}{" << std::string(headers.size(), 'l') << "}\n\\hline\n";
        for (size_t i = 0; i < headers.size(); ++i) o << (i ? " & " : "") << esc(headers[i]);
        o << " \\\\\n\\hline\n";
        for (const auto& r : rows) {
            for (size_t i = 0; i < r.size(); ++i) o << (i ? " & " : "") << esc(r[i]);
            o << " \\\\\n";
        }
        o << "\\hline\n\\end{tabular}\n";
        return o.str();
    }
    void write(const std::string& stem) const {
        writeFileAtomically(stem + ".csv", csv());
        writeFileAtomically(stem + ".md", markdown());
        writeFileAtomically(stem + ".tex", latex());
    }
};

// A report's prose lives in a template (studies/templates/NAME.md) with
// {{key}} placeholders; every placeholder must be given (no silent blank),
// and every value must be used (no forgotten table).
inline std::string fillTemplate(const std::string& path, const std::map<std::string, std::string>& values) {
    std::string t = readFile(path);
    if (t.empty()) throw std::runtime_error("cannot read the report template " + path);
    std::set<std::string> used;
    std::string out;
    size_t at = 0;
    while (true) {
        const size_t open = t.find("{{", at);
        if (open == std::string::npos) break;
        const size_t close = t.find("}}", open);
        if (close == std::string::npos) throw std::runtime_error(path + ": an unclosed {{");
        const std::string key = t.substr(open + 2, close - open - 2);
        const auto it = values.find(key);
        if (it == values.end()) throw std::runtime_error(path + ": no value for {{" + key + "}}");
        out += t.substr(at, open - at) + it->second;
        used.insert(key);
        at = close + 2;
    }
    out += t.substr(at);
    for (const auto& [k, v] : values)
        if (!used.count(k)) throw std::runtime_error(path + ": the value " + k + " has no {{" + k + "}}");
    return out;
}

inline std::string fmt(double x, int digits = 4) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    return buf;
}

// A report's field picture (unifsi plot --kind field): the runs side by side
// on one colour scale, quiet.
inline PlotOptions fieldPicture(const std::string& field, std::vector<std::string> runs, std::vector<std::string> labels) {
    PlotOptions o;
    o.quiet = true;
    o.kind = "field";
    o.field = field;
    o.runs = std::move(runs);
    o.labels = std::move(labels);
    return o;
}
// Drawn as outStem.png and outStem.svg.
inline void drawPicture(PlotOptions o, const std::string& outStem) {
    for (const char* format : {"png", "svg"}) {
        o.format = format;
        o.out = outStem + "." + format;
        plotRuns(o);
    }
}

// Run gnuplot on a script with variables set; a missing gnuplot is reported, not fatal.
// A figure is written whole or not at all: a script's "out" goes to a
// temporary file beside it, renamed when gnuplot succeeds and removed when it
// fails (a failed plot used to leave an empty figure behind).
inline bool gnuplot(const std::string& script, std::vector<std::pair<std::string, std::string>> vars) {
    std::string out, tmp;
    for (auto& [k, v] : vars)
        if (k == "out") {
            out = v;
            const auto slash = v.find_last_of('/');
            tmp = v.substr(0, slash == std::string::npos ? 0 : slash + 1) + ".tmp-" + v.substr(slash == std::string::npos ? 0 : slash + 1);
            v = tmp;
        }
    std::string cmd = "gnuplot";
    for (const auto& [k, v] : vars) cmd += " -e \"" + k + "='" + v + "'\"";
    cmd += " " + script;
    int rc = std::system(cmd.c_str());
    if (rc != 0) std::fprintf(stderr, "warning: gnuplot failed (%d) on %s%s\n", rc, script.c_str(), out.empty() ? "" : (" for " + out).c_str());
    if (!out.empty()) {
        std::error_code ec;
        if (rc == 0) std::filesystem::rename(tmp, out, ec);
        else std::filesystem::remove(tmp, ec);
        if (rc == 0 && ec) {
            std::fprintf(stderr, "warning: could not move %s to %s: %s\n", tmp.c_str(), out.c_str(), ec.message().c_str());
            return false;
        }
    }
    return rc == 0;
}

// The inputs a study's report depends on besides the library sources and the
// build (which the runs' cache key holds): the shipped scenes, the prose
// templates, this header and the study's own driver -- hashed (FNV-1a, 64
// bits, over the files' names and contents in name order), so that `make
// reports-status` can say whether a committed report is still current.
inline std::vector<std::string> studyInputs(const std::string& study) {
    namespace fs = std::filesystem;
    std::vector<std::string> files;
    auto add = [&](const fs::path& dir, bool recursive) {
        std::error_code ec;
        if (recursive) {
            for (const auto& e : fs::recursive_directory_iterator(dir, ec))
                if (e.is_regular_file()) files.push_back(e.path().string());
        } else {
            for (const auto& e : fs::directory_iterator(dir, ec))
                if (e.is_regular_file()) files.push_back(e.path().string());
        }
    };
    // The scenes its driver names ("studies/scenes/NAME.json", or a prefix
    // such as "studies/scenes/beam" that the driver completes), so that a
    // scene of one study does not make another's report stale.
    const std::string driver = study == "exercises" ? "" : study == "bench" ? "studies/bench.cpp"
                               : study == "output" ? "studies/bench_output.cpp" : "studies/study_" + study + ".cpp";
    if (!driver.empty()) {
        std::ifstream in(driver);
        std::stringstream text;
        text << in.rdbuf();
        const std::string t = text.str(), mark = "\"studies/scenes/";
        std::vector<std::string> prefixes;
        for (size_t at = t.find(mark); at != std::string::npos; at = t.find(mark, at + 1)) {
            const size_t end = t.find('"', at + 1);
            if (end != std::string::npos) prefixes.push_back(t.substr(at + 1, end - at - 1));
        }
        std::error_code ec;
        for (const auto& e : fs::directory_iterator("studies/scenes", ec)) {
            const std::string path = e.path().string();
            for (const std::string& p : prefixes)
                if (e.is_regular_file() && path.rfind(p, 0) == 0) {
                    files.push_back(path);
                    break;
                }
        }
    }
    // Its own templates only (templates/<study>*.md: each driver fills those),
    // so that the text of one study's report does not make another's stale.
    {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator("studies/templates", ec))
            if (e.is_regular_file() && e.path().filename().string().rfind(study, 0) == 0) files.push_back(e.path().string());
    }
    files.push_back("studies/study.hpp");
    if (study == "exercises") add("studies/exercises", true);
    else if (study == "bench" || study == "output") files.push_back(study == "bench" ? "studies/bench.cpp" : "studies/bench_output.cpp");
    else files.push_back("studies/study_" + study + ".cpp");
    std::sort(files.begin(), files.end());
    return files;
}
inline std::string inputsHash(const std::vector<std::string>& files) {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&](const std::string& text) {
        for (unsigned char c : text) {
            h ^= c;
            h *= 1099511628211ull;
        }
    };
    for (const auto& f : files) {
        mix(f + "\n");
        mix(readFile(f));
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}
// reports/<study>/STAMP: the program, library sources, build and inputs that made it.
inline void writeStamp(const std::string& reports, const std::string& study) {
    std::ostringstream o;
    o << "program " << unifsiVersion() << "\nsource_hash " << unifsiSourceHash() << "\nbuild " << unifsiBuild()
      << "\ninputs " << inputsHash(studyInputs(study)) << "\n";
    writeFileAtomically(reports + "/" + study + "/STAMP", o.str());
}

// reports/index.md lists every table and figure: each study writes its own
// captions (reports/<study>/CAPTIONS.md, one "- `file`: caption" line each)
// and the index is rebuilt from all of them.
// Only for a report written where it is committed (out = reports/<study>): a
// study run into another folder (--out) leaves the committed report's
// captions, STAMP and the index alone (its STAMP would call a report current
// that was not regenerated).
inline void writeIndex(const std::string& out, const std::string& reports, const std::string& study, const std::string& command,
                       const std::vector<std::pair<std::string, std::string>>& captions) {
    std::error_code ec;
    if (std::filesystem::weakly_canonical(out, ec) != std::filesystem::weakly_canonical(reports + "/" + study, ec)) return;
    std::ostringstream c;
    c << "## " << study << "\n\nMade by `" << command << "`.\n\n";
    for (const auto& [file, caption] : captions) c << "- [`" << study << "/" << file << "`](" << study << "/" << file << "): " << caption << "\n";
    c << "\n";
    writeFileAtomically(reports + "/" + study + "/CAPTIONS.md", c.str());
    writeStamp(reports, study);
    std::ostringstream index;
    index << "# Reports\n\nGenerated by the studies (`make study-...`); regenerate rather than edit.\n\n";
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(reports))
        if (e.is_directory() && std::filesystem::exists(e.path() / "CAPTIONS.md")) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    for (const auto& n : names) index << readFile(reports + "/" + n + "/CAPTIONS.md");
    writeFileAtomically(reports + "/index.md", index.str());
}

}  // namespace unifsi::study
