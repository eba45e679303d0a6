// What every exercise driver needs (studies/exercises/NN-name/exercise.cpp):
// the command line `make exercise-NN` passes (--out, --quick, --answers,
// --set, --scene), the exercise's scenes with a student's overrides applied
// last, and the answer key written only when asked for.
#pragma once
#include <set>
#include "study.hpp"
#include <cmath>
#include <cstdio>
#include <iostream>

namespace unifsi::exercise {

using study::Run;
using study::Runner;
using study::fmt;
using study::observedOrder;

struct Args {
    std::string out;                 // reports/exercises/NN-name
    std::string scene;               // --scene: the student's own base scene (else the exercise's)
    std::vector<std::string> sets;   // --set key=value, applied to every run, last
    bool quick = false;              // small and short: what the tests run
    bool answers = false;            // also write answers.md (the teacher's key)
};

// -1 to go on, or the exit status (0 after --help, 2 for a bad argument).
inline int parseArgs(int argc, char** argv, const char* name, const char* usage, Args& a) {
    study::locateUnifsi(argv[0]);
    std::set<std::string> seen;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc || std::string(argv[i + 1]).rfind("--", 0) == 0) {
                std::fprintf(stderr, "%s: %s needs a value\n", name, arg.c_str());
                return {};
            }
            return argv[++i];
        };
        if (arg == "--help" || arg == "-h") {
            std::fputs(usage, stdout);
            std::fputs(study::kJobListUsage, stdout);
            return 0;
        } else if (int rc = -1; study::jobListArgumentOr2(argc, argv, i, name, rc)) {
            if (rc >= 0) return rc;
        } else if ((arg == "--out" || arg == "--scene") && !seen.insert(arg).second) {
            std::fprintf(stderr, "%s: %s given twice (once is the most)\n", name, arg.c_str());
            return 2;
        } else if (arg == "--out") {
            if ((a.out = value()).empty()) return 2;
        } else if (arg == "--scene") {
            if ((a.scene = value()).empty()) return 2;
        } else if (arg == "--set") {
            const std::string v = value();
            if (v.empty()) return 2;
            a.sets.push_back(v);
        } else if (arg == "--quick") {
            a.quick = true;
        } else if (arg == "--answers") {
            a.answers = true;
        } else {
            std::fprintf(stderr, "%s: unknown argument %s (see --help)\n", name, arg.c_str());
            return 2;
        }
    }
    return study::checkJobListArguments(name);
}

// The tip probe at the loaded end's centre, wherever --set puts that end (a
// longer, shorter or thicker beam; a probe left where it was would read
// another point, or lie outside the beam); added if the scene has none.
inline void tipProbeAtEnd(json& scene) {
    const json& m = scene["mesh"];
    const json origin = m.contains("origin") ? m["origin"] : json::array({0.0, 0.0});
    const double x = origin[0].get<double>() + m["length"].get<double>(), y = origin[1].get<double>() + m["height"].get<double>() / 2;
    bool found = false;
    if (!scene.contains("probes") || !scene["probes"].is_array()) scene["probes"] = json::array();
    for (json& p : scene["probes"])
        if (p.value("name", std::string()) == "tip") p["point"] = {x, y}, found = true;
    if (!found) scene["probes"].push_back({{"name", "tip"}, {"point", {x, y}}});
}

// The exercise's base scene: --scene if given, else its own file; with the
// student's --set applied, so that what an exercise derives from it (cells
// along from cells through the height...) follows the variant.
inline json baseScene(const Args& a, const std::string& ownScene) {
    json j = study::loadJson(a.scene.empty() ? ownScene : a.scene);
    for (const auto& s : a.sets) applyOverride(j, s);
    return j;
}

// A run of the exercise, the student's --set applied last (so that a
// variant needs no edited file).  A bad --set is an InputError naming it.
inline Run run(const Args& a, const std::string& name, json scene) {
    for (const auto& s : a.sets) applyOverride(scene, s);
    return {name, std::move(scene)};
}

// Runs them (cached by scene and program), one at a time.
inline Runner runAll(const Args& a, const std::vector<Run>& runs) {
    makeDirectories(a.out + "/runs");
    Runner r(a.out + "/runs");
    r.runAll(runs, 1);
    return r;
}

// The exercise's table as CSV and Markdown: DIR/stem.csv and DIR/stem.md.
inline void writeTable(const Args& a, const std::string& stem, const std::ostringstream& csv, const std::ostringstream& md) {
    writeFileAtomically(a.out + "/" + stem + ".csv", csv.str());
    writeFileAtomically(a.out + "/" + stem + ".md", md.str());
}

// A figure by the exercise's own gnuplot script (studies/exercises/NAME/plot.gp)
// with its variables, as DIR/figStem.png and .svg.
inline void drawFigure(const Args& a, const std::string& exercise, const std::string& figStem,
                       std::vector<std::pair<std::string, std::string>> vars) {
    for (const char* term : {"png", "svg"}) {
        auto v = vars;
        v.push_back({"out", a.out + "/" + figStem + "." + term});
        v.push_back({"term", term});
        study::gnuplot("studies/exercises/" + exercise + "/plot.gp", v);
    }
}

// The first time a sampled series reaches `level` (linear between the samples), or NaN.
inline double firstCrossing(const std::vector<double>& t, const std::vector<double>& s, double level) {
    for (size_t k = 1; k < t.size(); ++k)
        if ((s[k] - level) * (s[k - 1] - level) <= 0 && s[k] != s[k - 1])
            return t[k - 1] + (t[k] - t[k - 1]) * (level - s[k - 1]) / (s[k] - s[k - 1]);
    return NAN;
}

// The key, only with --answers (make answers / ANSWERS=1).
inline void writeAnswers(const Args& a, const std::string& text) {
    if (a.answers) writeFileAtomically(a.out + "/answers.md", text);
}

// reports/index.md lists every exercise that has results in reports/exercises/
// (its worksheet's title, its tables, its key when generated).
inline void indexExercises() {
    namespace fs = std::filesystem;
    std::vector<std::pair<std::string, std::string>> captions;
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator("reports/exercises", ec))
        if (e.is_directory()) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    for (const auto& n : names) {
        std::ifstream w("studies/exercises/" + n + "/worksheet.md");
        std::string title;
        std::getline(w, title);
        if (title.rfind("# ", 0) == 0) title = title.substr(2);
        for (const auto& f : fs::directory_iterator("reports/exercises/" + n, ec)) {
            const std::string file = f.path().filename().string();
            if (f.path().extension() == ".md" || f.path().extension() == ".png")
                captions.push_back({n + "/" + file, title + (file == "answers.md" ? ": the answer key" : ": " + file.substr(0, file.size() - 3))});
        }
    }
    std::sort(captions.begin(), captions.end());
    study::writeIndex("reports/exercises", "reports", "exercises", "make exercises (make answers: with the keys)", captions);
}

// The exercise's main, with its errors reported as the studies report theirs.
template <class Body>
int mainOf(int argc, char** argv, const char* name, const char* usage, std::string defaultOut, Body body) {
    Args a;
    a.out = std::move(defaultOut);
    if (int rc = parseArgs(argc, argv, name, usage, a); rc >= 0) return rc;
    try {
        makeDirectories(a.out);
        body(a);
        if (a.out.rfind("reports/exercises/", 0) == 0) indexExercises();
        std::fprintf(stderr, "%s: results in %s/%s\n", name, a.out.c_str(), a.answers ? " (with answers.md)" : "");
        return 0;
    } catch (const study::JobsWritten& e) {
        std::fprintf(stderr, "%s: %s\n", name, e.what());
        return 0;
    } catch (const InputError& e) {
        std::fprintf(stderr, "%s: error: %s\n", name, e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: error: %s\n", name, e.what());
        return 1;
    }
}

}  // namespace unifsi::exercise
