// make largest-runs: the largest static and the largest transient run of every
// study, each as `unifsi run` runs it, so that the largest meshes' solve path
// (the factorisation auto picks at that size, its memory, the static solve
// that once stalled) is exercised on every CI run and not only when a study is
// regenerated. Each study writes its full job list (--emit-jobs: the scenes
// exactly as the study would run them); of its scenes the one with the most
// cells (ties: the larger memory estimate, then the name) is taken for each of
// static and transient. A static run is run whole (it is one solve); a
// transient one for its first --steps steps (time.end = steps x dt), which
// builds and factorises the same matrices as the whole run. Any failure (exit
// status, "verdict": "failed") fails the command, after every run has been
// tried.
#include "study.hpp"
#include <cstdio>
#include <iostream>
#include <tuple>

using namespace unifsi;
using namespace unifsi::study;
namespace fs = std::filesystem;

namespace {

constexpr const char* kUsage =
    "usage: largest_runs [--steps K] [--work DIR] [--max-memory SIZE] [STUDY ...]\n"
    "Runs the largest static and the largest transient run (most cells) of each STUDY\n"
    "(default: beam cylinder dissipation layered fsi waves stability tradeoff) as\n"
    "`unifsi run` runs it: the study's job list is written into DIR/STUDY.txt (default\n"
    "DIR build/largest), a static run is run whole, a transient one for its first K steps\n"
    "(default 5). Prints one line a run (cells, the coupled solve used, peak memory, wall\n"
    "time); exit 1 if any run fails, 2 on a bad argument.\n";

struct Candidate {
    std::string name, path;
    long cells = 0;
    double estimateBytes = 0;
    double dt = 0;
    long steps = 0;
};

// Ordered by cells, then memory estimate, then name (the larger wins; a fixed pick).
bool larger(const Candidate& a, const Candidate& b) {
    return std::tie(a.cells, a.estimateBytes, a.name) > std::tie(b.cells, b.estimateBytes, b.name);
}

std::string shellQuoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

int shell(const std::string& cmd) {
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

int main(int argc, char** argv) {
    int steps = 5;
    std::string work = "build/largest", maxMemory;
    std::vector<std::string> studies;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (a == "--steps" && i + 1 < argc) {
            try {
                steps = std::stoi(argv[++i]);
            } catch (const std::exception&) {
                steps = 0;
            }
            if (steps < 1 || steps > 1000) {
                std::fprintf(stderr, "largest_runs: --steps needs a whole number from 1 to 1000\n");
                return 2;
            }
        } else if (a == "--work" && i + 1 < argc) {
            work = argv[++i];
        } else if (a == "--max-memory" && i + 1 < argc) {
            maxMemory = argv[++i];
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "largest_runs: unknown argument %s (see --help)\n", a.c_str());
            return 2;
        } else {
            studies.push_back(a);
        }
    }
    if (studies.empty()) studies = {"beam", "cylinder", "dissipation", "layered", "fsi", "waves", "stability", "tradeoff"};
    const std::string self = argv[0];
    const std::string bin = self.find('/') == std::string::npos ? std::string("./") : self.substr(0, self.find_last_of('/') + 1);
    for (const auto& s : studies)
        if (!fs::exists(bin + "study_" + s)) {
            std::fprintf(stderr, "largest_runs: no study %s (%sstudy_%s not found)\n", s.c_str(), bin.c_str(), s.c_str());
            return 2;
        }

    std::vector<std::string> failed;
    int ran = 0;
    for (const auto& s : studies) {
        // A fresh output folder: the study's cache is empty, so every run is listed.
        const std::string out = work + "/" + s, list = work + "/" + s + ".txt";
        std::error_code ec;
        fs::remove_all(out, ec);
        fs::remove_all(list + ".d", ec);
        fs::create_directories(work);
        if (shell(shellQuoted(bin + "study_" + s) + " --emit-jobs " + shellQuoted(list) + " --out " + shellQuoted(out) + " > /dev/null 2>&1") != 0) {
            std::fprintf(stderr, "largest_runs: %s: study_%s --emit-jobs failed\n", s.c_str(), s.c_str());
            failed.push_back(s + " (job list)");
            continue;
        }
        Candidate best[2];  // [0] static, [1] transient
        bool have[2] = {false, false};
        std::vector<fs::path> scenes;
        for (const auto& e : fs::directory_iterator(list + ".d", ec))
            if (e.path().extension() == ".json") scenes.push_back(e.path());
        std::sort(scenes.begin(), scenes.end());
        for (const auto& p : scenes) {
            Candidate c;
            c.name = p.stem().string();
            c.path = p.string();
            try {
                const Scene sc = loadScene(c.path);
                c.cells = long(sc.mesh.nx) * sc.mesh.ny;
                c.estimateBytes = sc.memoryEstimateBytes;
                c.dt = sc.time.dt;
                c.steps = sc.time.steps;
                const int k = sc.time.steady ? 0 : 1;
                if (!have[k] || larger(c, best[k])) best[k] = c, have[k] = true;
            } catch (const std::exception& e) {
                std::fprintf(stderr, "largest_runs: %s: %s: %s\n", s.c_str(), c.path.c_str(), e.what());
                failed.push_back(s + "/" + c.name + " (scene)");
            }
        }
        for (int k = 0; k < 2; ++k) {
            if (!have[k]) continue;
            const Candidate& c = best[k];
            const std::string dir = work + "/largest-" + s + "-" + c.name;
            std::string cmd = shellQuoted(bin + "unifsi") + " run " + shellQuoted(c.path) + " --out " + shellQuoted(dir) + " --quiet";
            long n = 0;
            if (k == 1) {
                n = std::min<long>(steps, c.steps);
                char end[64];
                std::snprintf(end, sizeof end, "%.17g", double(n) * c.dt);
                cmd += std::string(" --set time.end=") + end;
            }
            if (!maxMemory.empty()) cmd += " --max-memory " + shellQuoted(maxMemory);
            const int rc = shell(cmd + " 2> " + shellQuoted(dir + ".err"));
            ++ran;
            std::string solve = "?", verdict = "none";
            double peak = 0, wall = 0;
            try {
                const json sum = parseJsonText(readFile(dir + "/summary.json"), dir + "/summary.json");
                verdict = sum.value("verdict", std::string("?"));
                peak = sum.value("peak_memory_mb", 0.0);
                wall = sum.value("wall_time_s", 0.0);
                if (sum.contains("strategy")) solve = sum["strategy"].value("coupled_solve", sum["strategy"].value("used", std::string("?")));
            } catch (const std::exception&) {
            }
            const bool ok = rc == 0 && verdict == "ok";
            std::printf("%-11s %-9s %-52s %7ld cells  %s  %s, peak %.0f MB, %.1f s: %s\n", s.c_str(), k ? "transient" : "static",
                        c.name.c_str(), c.cells, k ? (std::to_string(n) + " of " + std::to_string(c.steps) + " steps").c_str() : "whole",
                        solve.c_str(), peak, wall, ok ? "ok" : ("FAILED (exit " + std::to_string(rc) + ", verdict " + verdict + "; " + dir + ".err)").c_str());
            std::fflush(stdout);
            if (!ok) {
                failed.push_back(s + "/" + c.name);
                std::fprintf(stderr, "%s", readFile(dir + ".err").substr(0, 2000).c_str());
            }
        }
    }
    if (!failed.empty()) {
        std::fprintf(stderr, "largest_runs: %zu failed:", failed.size());
        for (const auto& f : failed) std::fprintf(stderr, " %s", f.c_str());
        std::fprintf(stderr, "\n");
        return 1;
    }
    std::fprintf(stderr, "largest_runs: all %d runs passed\n", ran);
    return 0;
}
