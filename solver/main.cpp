// unifsi: the command-line program.  `unifsi --help` documents it.
#include "run.hpp"
#include <cstring>
#include <iostream>

const char* unifsiVersion();

namespace {

const char* usage = R"(unifsi - finite-volume solid mechanics for checking the unified FSI method

Usage:
  unifsi run SCENE.json [--set dotted.key=value ...] [--out DIR] [--quiet]
  unifsi check SCENE.json [--set dotted.key=value ...]
  unifsi --help | --version

Commands:
  run     Validate the scene, run it, and write into DIR (default: runs/<scene name>):
            summary.json  the scene as run (every default filled in), program version,
                          steps, wall time, outer iterations, and for each probe the
                          min, max, mean, final value and dominant frequency of each
                          component (x, y)
            probes.csv    t and each probe's components, one row per recorded step
            fields.csv    final cell fields: x, y, Dx, Dy, sxx, syy, sxy, szz, p
          Every file is written whole or not at all; summary.json is written last.
          Progress (step, time, %, time left) goes to stderr when it is a terminal.
  check   Validate the scene and exit (0 if valid).

Options:
  --set key=value  Override a scene key before validation, e.g.
                   --set mesh.nx=80 --set time.scheme=bdf2 --set time.end=0.5
                   (the value is read as JSON, or as a string if it is not JSON)
  --out DIR        Output directory (created if missing)
  --quiet          No progress and no closing line

Exit status: 0 success; 1 the run failed (diverged, solver failure); 2 bad input
(the message names the scene key and the reason).

Scene keys are documented in README.md, section "Scene keys".
)";

std::string stem(const std::string& path) {
    std::string s = path.substr(path.find_last_of('/') + 1);
    return s.substr(0, s.rfind('.'));
}

}  // namespace

int main(int argc, char** argv) {
    using namespace unifsi;
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
        std::cout << usage;
        return argc < 2 ? 2 : 0;
    }
    if (!std::strcmp(argv[1], "--version")) {
        std::cout << "unifsi " << unifsiVersion() << "\n";
        return 0;
    }
    std::string cmd = argv[1];
    try {
        if (cmd != "run" && cmd != "check") throw InputError("unknown command \"" + cmd + "\" (see unifsi --help)");
        std::string scenePath, out;
        std::vector<std::string> sets;
        bool quiet = false;
        for (int i = 2; i < argc; ++i) {
            std::string a = argv[i];
            auto value = [&](const char* opt) -> std::string {
                if (i + 1 >= argc) throw InputError(std::string(opt) + " needs a value");
                return argv[++i];
            };
            if (a == "--set") sets.push_back(value("--set"));
            else if (a.rfind("--set=", 0) == 0) sets.push_back(a.substr(6));
            else if (a == "--out" && cmd == "run") out = value("--out");
            else if (a == "--quiet" && cmd == "run") quiet = true;
            else if (!a.empty() && a[0] == '-') throw InputError("unknown option \"" + a + "\" for " + cmd);
            else if (scenePath.empty()) scenePath = a;
            else throw InputError("only one scene file, got \"" + scenePath + "\" and \"" + a + "\"");
        }
        if (scenePath.empty()) throw InputError(cmd + ": no scene file given");
        Scene scene = loadScene(scenePath, sets);
        if (cmd == "check") {
            std::cout << scenePath << ": valid (" << scene.mesh.nx * scene.mesh.ny << " cells, "
                      << (scene.time.steady ? std::string("static") : std::to_string(scene.time.steps) + " steps")
                      << ")\n";
            return 0;
        }
        if (out.empty()) out = "runs/" + stem(scenePath);
        RunResult r = runScene(scene, !quiet);
        writeResults(out, scene, r);
        if (!r.divergence.empty()) {
            std::cerr << "unifsi: run failed: " << r.divergence << " (the results up to there are in " << out << "/)\n";
            return 1;
        }
        if (!quiet)
            std::cerr << "unifsi: " << (scene.time.steady ? 0 : r.steps) << " steps in " << r.wallSeconds
                      << " s; results in " << out << "/\n";
        return 0;
    } catch (const InputError& e) {
        std::cerr << "unifsi: error: " << e.what() << "\n";
        return 2;
    } catch (const DivergenceError& e) {
        std::cerr << "unifsi: run failed: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "unifsi: run failed: " << e.what() << "\n";
        return 1;
    }
}
