// The studies' shared library (study.hpp), compiled once and linked into
// every study driver, the exercises and the tests.
#include "study.hpp"
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace unifsi::study {

void Runner::runAll(const std::vector<Run>& runs, int jobs) {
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

void Runner::writeJobs(const std::vector<Run>& runs, const std::string& file) const {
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

void Runner::requireCached(const std::vector<Run>& runs) const {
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

void Runner::runOne(const Run& r) const {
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

std::string Runner::madeHere(const std::string& name) const {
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

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

json solverOf(const std::string& strategy) {
    json j = {{"strategy", strategy}};
    if (strategy == "segregated") j["allow_unconverged"] = true;
    return j;
}

json loadJson(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError("cannot read " + path);
    return json::parse(in);
}

double csvNumber(const std::string& v, const std::string& path) {
    char* end = nullptr;
    const double x = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || (*end != '\0' && *end != '\r')) throw InputError(path + ": \"" + v + "\" is not a number");
    return x;
}

Series readProbes(const std::string& path) {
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

CellTable readFieldsCsv(const std::string& path) {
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

void locateUnifsi(const std::string& self) {
    if (self.find('/') == std::string::npos) return;
    const std::string dir = self.substr(0, self.find_last_of('/') + 1);
    runPlace().unifsi = std::filesystem::exists(dir + "unifsi") || !std::filesystem::exists(dir + "../unifsi") ? dir + "unifsi"
                                                                                                          : dir + "../unifsi";
}

bool jobListArgument(int argc, char** argv, int& i) {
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

bool jobListArgumentOr2(int argc, char** argv, int& i, const char* name, int& rc) {
    try {
        return jobListArgument(argc, argv, i);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", name, e.what());
        rc = 2;
        return true;
    }
}

int checkJobListArguments(const char* name) {
    if (!runPlace().emitJobs.empty() && runPlace().collect) {
        std::fprintf(stderr, "%s: --emit-jobs and --collect exclude each other\n", name);
        return 2;
    }
    return -1;
}

int parseStudyArgs(int argc, char** argv, const char* name, const char* usage, StudyArgs& a) {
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

Convergence converge(std::vector<double> v) {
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

double richardson(double coarse, double fine, double p) { return fine + (fine - coarse) / (std::pow(2.0, p) - 1); }

TipSignal tipSignal(const std::vector<double>& t, const std::vector<double>& y,
                           double until) {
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

std::string fillTemplate(const std::string& path, const std::map<std::string, std::string>& values) {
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

std::string fmt(double x, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    return buf;
}

PlotOptions fieldPicture(const std::string& field, std::vector<std::string> runs, std::vector<std::string> labels) {
    PlotOptions o;
    o.quiet = true;
    o.kind = "field";
    o.field = field;
    o.runs = std::move(runs);
    o.labels = std::move(labels);
    return o;
}

void drawPicture(PlotOptions o, const std::string& outStem) {
    for (const char* format : {"png", "svg"}) {
        o.format = format;
        o.out = outStem + "." + format;
        plotRuns(o);
    }
}

bool gnuplot(const std::string& script, std::vector<std::pair<std::string, std::string>> vars) {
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

std::vector<std::string> studyInputs(const std::string& study) {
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
        // The driver's text, and its cases' (studies/<study>/*.cpp) where it has them.
        std::stringstream text;
        text << readFile(driver);
        std::error_code caseError;
        for (const auto& e : fs::directory_iterator("studies/" + study, caseError))
            if (e.is_regular_file()) text << readFile(e.path().string());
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
    files.push_back("studies/study.cpp");
    if (study == "exercises") add("studies/exercises", true);
    else if (study == "bench" || study == "output") files.push_back(study == "bench" ? "studies/bench.cpp" : "studies/bench_output.cpp");
    else files.push_back("studies/study_" + study + ".cpp");
    // A study's cases in files of their own (studies/<study>/, e.g. fsi).
    if (study != "exercises") add("studies/" + study, false);
    std::sort(files.begin(), files.end());
    return files;
}

std::string inputsHash(const std::vector<std::string>& files) {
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

void writeStamp(const std::string& reports, const std::string& study) {
    std::ostringstream o;
    o << "program " << unifsiVersion() << "\nsource_hash " << unifsiSourceHash() << "\nbuild " << unifsiBuild()
      << "\ninputs " << inputsHash(studyInputs(study)) << "\n";
    writeFileAtomically(reports + "/" + study + "/STAMP", o.str());
}

void writeIndex(const std::string& out, const std::string& reports, const std::string& study, const std::string& command,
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
