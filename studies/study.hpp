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

std::string readFile(const std::string& path);

// A study's solver section: the strategy, and for the segregated loops
// solver.allow_unconverged (the studies measure their splitting error: an
// unconverged step is the quantity, reported in their tables, not a failure).
json solverOf(const std::string& strategy);

json loadJson(const std::string& path);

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
double csvNumber(const std::string& v, const std::string& path);

// probes.csv by the program's own reader (solver/plot/plot.hpp: strict, a torn
// or edited file refused with its line), as columns.
Series readProbes(const std::string& path);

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

CellTable readFieldsCsv(const std::string& path);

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
    void runAll(const std::vector<Run>& runs, int jobs = 1);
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
    void writeJobs(const std::vector<Run>& runs, const std::string& file) const;
    void requireCached(const std::vector<Run>& runs) const;
    // A run that diverged is a result (the studies of stability report it);
    // one that did not converge without solver.allow_unconverged is not
    // cached and counts as failed: a study sets that key where it measures
    // the loops' splitting error.
    void runOne(const Run& r) const;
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
    std::string madeHere(const std::string& name) const;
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
void locateUnifsi(const std::string& self);
// True if argv[i] is one of them (i then past its value).
bool jobListArgument(int argc, char** argv, int& i);
// jobListArgument with its refusal as a message and status 2 in rc (-1: none).
bool jobListArgumentOr2(int argc, char** argv, int& i, const char* name, int& rc);
// 2 (with the message) if they conflict, else -1.
int checkJobListArguments(const char* name);

int parseStudyArgs(int argc, char** argv, const char* name, const char* usage, StudyArgs& a);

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
Convergence converge(std::vector<double> v);
// Richardson extrapolation from meshes h and h/2 with a known order p.
double richardson(double coarse, double fine, double p);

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
TipSignal tipSignal(const std::vector<double>& t, const std::vector<double>& y,
                           double until = std::numeric_limits<double>::infinity());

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
std::string fillTemplate(const std::string& path, const std::map<std::string, std::string>& values);

std::string fmt(double x, int digits = 4);

// A report's field picture (unifsi plot --kind field): the runs side by side
// on one colour scale, quiet.
PlotOptions fieldPicture(const std::string& field, std::vector<std::string> runs, std::vector<std::string> labels);
// Drawn as outStem.png and outStem.svg.
void drawPicture(PlotOptions o, const std::string& outStem);

// Run gnuplot on a script with variables set; a missing gnuplot is reported, not fatal.
// A figure is written whole or not at all: a script's "out" goes to a
// temporary file beside it, renamed when gnuplot succeeds and removed when it
// fails (a failed plot used to leave an empty figure behind).
bool gnuplot(const std::string& script, std::vector<std::pair<std::string, std::string>> vars);

// The inputs a study's report depends on besides the library sources and the
// build (which the runs' cache key holds): the shipped scenes, the prose
// templates, the studies' library (study.hpp, study.cpp) and the study's own driver -- hashed (FNV-1a, 64
// bits, over the files' names and contents in name order), so that `make
// reports-status` can say whether a committed report is still current.
std::vector<std::string> studyInputs(const std::string& study);
std::string inputsHash(const std::vector<std::string>& files);
// reports/<study>/STAMP: the program, library sources, build and inputs that made it.
void writeStamp(const std::string& reports, const std::string& study);

// reports/index.md lists every table and figure: each study writes its own
// captions (reports/<study>/CAPTIONS.md, one "- `file`: caption" line each)
// and the index is rebuilt from all of them.
// Only for a report written where it is committed (out = reports/<study>): a
// study run into another folder (--out) leaves the committed report's
// captions, STAMP and the index alone (its STAMP would call a report current
// that was not regenerated).
void writeIndex(const std::string& out, const std::string& reports, const std::string& study, const std::string& command,
                       const std::vector<std::pair<std::string, std::string>>& captions);

}  // namespace unifsi::study
