// unifsi: the command-line program.  `unifsi --help` documents it.
#include "plot/plot.hpp"
#include "run/run.hpp"
#include <cmath>
#include <cstring>
#include <regex>
#include <set>
#include <iostream>

const char* unifsiVersion();

namespace {

const char* usage = R"(unifsi - finite-volume solid mechanics for checking the unified FSI method

Usage:
  unifsi run SCENE.json [--set dotted.key=value ...] [--out DIR] [--max-memory SIZE] [--quiet]
  unifsi check SCENE.json [--set dotted.key=value ...] [--max-memory SIZE]
  unifsi plot RUN_DIR [RUN_DIR ...] [--kind field|probes|animation|all] [--field NAME]
              [--scale S] [--time T] [--format png|svg] [--out PATH] [--label TEXT ...]
              [--difference] [--frames N] [--quiet]
  unifsi --help | --version

Commands:
  run     Validate the scene, run it, and write into DIR (default: runs/<scene name>):
            summary.json  the scene as run (every default filled in), program version,
                          the strategy used and why, steps, wall time, outer iterations
                          (unconverged steps, worst residual), warnings, and for each
                          probe the min, max, mean, final value and dominant frequency
                          of each component (x, y); each result file's size and
                          checksum, and its own (plot and the studies check them)
            probes.csv    t and each probe's components, one row per recorded step
            fields.csv    final cell fields, one row per cell, a blank line after each
                          grid row (gnuplot pm3d): x, y, Dx, Dy [m], (Ux, Uy [m/s]),
                          sxx, syy, sxy, szz, p, vonmises [Pa], (annulus: Dr, Dt, srr,
                          stt, srt); the first line gives the time and the units
            fields.pvd    the VTK frames for ParaView (fields/step_N.vts: cell fields,
                          D at the undeformed nodes for Warp By Vector): the final one,
                          and every output.fields_every steps from step 0 if set
          Every file is written whole or not at all; summary.json is written last,
          and the previous result set in DIR (with the pictures in DIR/plots/) is
          removed before the run starts
          (DIR is locked: a second run into it at the same time is refused).
          Progress (step, time, %, time left) goes to stderr when it is a terminal.
          At the end, on stdout, a result block: each probe's final value of each
          recorded component with its unit (a transient run's largest magnitude and
          when), and where the scene is a case with an analytic answer (the
          cantilever's deflection, Lame's cylinder, a plane pulse through a
          fluid-solid interface) that answer and the difference in percent.
  check   Validate the scene, estimate its memory, and exit (0 if valid); allocates
          no solver matrices.
  plot    Pictures of finished runs, with gnuplot, into RUN_DIR/plots/ (or --out):
            field      the deformed mesh coloured by --field, with the undeformed
                       outline and a colour bar in units; several RUN_DIRs are drawn
                       side by side on one colour scale (e.g. two formulations)
            probes     each probe's recorded components against time, with units,
                       and the analytic reference where the scene has one (the
                       cantilever's static deflection and 2x it, Lame's cylinder);
                       a static run's values as points beside the reference
            animation  an animated GIF of the deformed mesh over the VTK frames
            all        (default) each of them that the run allows
          --field      Dx Dy Dmag Dr Dt Ux Uy sxx syy sxy szz p vonmises srr stt srt
                       (default vonmises; Dr Dt srr stt srt on an annulus, U for the
                       velocity-pressure formulation)
          --scale S    displacement magnification (default: the largest displacement
                       drawn as a tenth of the domain, rounded to 1, 2 or 5 x 10^k)
          --time T     the frame nearest time T [s] (default: the last); once per
                       RUN_DIR for side-by-side panels at different times
          --format     png (default) or svg; animations are GIF
          --out PATH   the file (one --kind) or the directory (all)
          --label TEXT the title of each side-by-side panel, in order
          --difference two runs on one mesh: a third panel, the second's field
                       minus the first's (on its own colour scale)
          --frames N   an animation's most frames, evenly picked (default 150)

Options:
  --set key=value   Override a scene key before validation, e.g.
                    --set mesh.nx=80 --set time.scheme=bdf2 --set time.end=0.5
                    (a value that starts like JSON -- a digit, -, ", [, {, true,
                    false, null -- must be valid JSON; anything else is a string)
  --out DIR         Output directory (created if missing)
  --max-memory SIZE The most memory the run may need, e.g. 4G, 500M (default: half
                    of this machine's memory); a scene whose estimate is above it
                    is refused before anything is allocated
  --quiet           No progress, no strategy line, no result block and no closing
                    line (warnings and failures are still printed)

Exit status:
  0  success
  1  the run failed: it diverged, or a step (or the static solve) did not converge
     and the scene does not set solver.allow_unconverged; the results up to there
     are written and summary.json says "verdict": "failed"
  2  bad input: the scene or the command line (the message names the key and the
     reason), or a scene whose memory estimate is above --max-memory
  3  the results cannot be written: DIR cannot be created or written, is in use
     by another run, or the disk is full

Scene keys are documented in solver/scene/keys.md.
)";

std::string stem(const std::string& path) {
    std::string s = path.substr(path.find_last_of('/') + 1);
    return s.substr(0, s.rfind('.'));
}

// The length of the decimal number text starts with ("12", "1.5", "2e3"):
// no hexadecimal (std::stod reads "0x10" as 16), no "inf" or "nan"; 0 if none.
size_t decimalPrefix(const std::string& text) {
    static const std::regex number(R"(^[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?)");
    std::smatch m;
    if (!std::regex_search(text, m, number)) return 0;
    // "0x10": the number "0" followed by x, a hexadecimal: refused as a whole.
    const size_t n = m.length(0);
    if (n < text.size() && (text[n] == 'x' || text[n] == 'X')) return 0;
    return n;
}

// "4G", "500M", "2048" (MB), "1.5G": bytes, or InputError.
double parseSize(const std::string& text) {
    size_t used = decimalPrefix(text);
    const double x = used ? std::strtod(text.substr(0, used).c_str(), nullptr) : 0.0;
    std::string unit = text.substr(used);
    double scale = unit.empty() || unit == "M" || unit == "MB" ? 1048576.0 : unit == "G" || unit == "GB" ? 1073741824.0
                   : unit == "K" || unit == "KB"                ? 1024.0
                                                                : -1;
    if (used == 0 || scale < 0 || !(x > 0) || !std::isfinite(x * scale))
        throw unifsi::InputError("--max-memory: expected a size such as 4G or 500M, got \"" + text + "\"");
    return x * scale;
}

// An option's value is the next word, and never another option.
std::string optionValue(int argc, char** argv, int& i, const char* opt) {
    if (i + 1 >= argc) throw unifsi::InputError(std::string(opt) + " needs a value");
    std::string v = argv[++i];
    if (v.rfind("--", 0) == 0) throw unifsi::InputError(std::string(opt) + " needs a value, got the option \"" + v + "\"");
    if (v.empty()) throw unifsi::InputError(std::string(opt) + " needs a value, got an empty one");
    return v;
}

double nonNegative(const std::string& text, const char* opt) {
    const size_t used = decimalPrefix(text);
    const double x = used ? std::strtod(text.c_str(), nullptr) : -1.0;
    if (used != text.size() || !(x >= 0) || !std::isfinite(x))
        throw unifsi::InputError(std::string(opt) + ": expected a number >= 0, got \"" + text + "\"");
    return x;
}

int plotCommand(int argc, char** argv) {
    using namespace unifsi;
    PlotOptions o;
    std::set<std::string> seen;  // the options given once at most (--time and --label: once per run)
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (a != "--time" && a != "--label" && a.rfind("--", 0) == 0 && !seen.insert(a).second)
            throw InputError(a + " given twice (once is the most)");
        if (a == "--kind") o.kind = optionValue(argc, argv, i, "--kind");
        else if (a == "--field") o.field = optionValue(argc, argv, i, "--field");
        else if (a == "--format") o.format = optionValue(argc, argv, i, "--format");
        else if (a == "--out") o.out = optionValue(argc, argv, i, "--out");
        else if (a == "--label") o.labels.push_back(optionValue(argc, argv, i, "--label"));
        else if (a == "--scale") o.scale = nonNegative(optionValue(argc, argv, i, "--scale"), "--scale");
        else if (a == "--time") o.times.push_back(nonNegative(optionValue(argc, argv, i, "--time"), "--time"));
        else if (a == "--frames") {
            const double n = nonNegative(optionValue(argc, argv, i, "--frames"), "--frames");
            if (n < 2 || n > 10000 || n != std::floor(n)) throw InputError("--frames: expected an integer in [2, 10000]");
            o.maxFrames = static_cast<int>(n);
        } else if (a == "--quiet") o.quiet = true;
        else if (a == "--difference") o.difference = true;
        else if (!a.empty() && a[0] == '-') throw InputError("unknown option \"" + a + "\" for plot (see unifsi --help)");
        else o.runs.push_back(a);
    }
    plotRuns(o);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace unifsi;
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
        std::cout << usage;
        return argc < 2 ? 2 : 0;
    }
    if (!std::strcmp(argv[1], "--version")) {
        if (argc > 2) {
            std::cerr << "unifsi: error: --version takes no arguments, got \"" << argv[2] << "\"\n";
            return 2;
        }
        std::cout << "unifsi " << unifsiVersion() << "\n";
        return 0;
    }
    std::string cmd = argv[1];
    try {
        if (cmd == "plot") return plotCommand(argc, argv);
        if (cmd != "run" && cmd != "check") throw InputError("unknown command \"" + cmd + "\" (see unifsi --help)");
        std::string scenePath, out;
        bool quiet = false;
        std::vector<std::string> sets;
        Limits limits;
        std::set<std::string> seen;  // every option but --set once at most
        for (int i = 2; i < argc; ++i) {
            std::string a = argv[i];
            if (a != "--set" && a.rfind("--set=", 0) != 0 && a.rfind("--", 0) == 0 && !seen.insert(a).second)
                throw InputError(a + " given twice (once is the most)");
            // An option's value is the next word, and never another option.
            auto value = [&](const char* opt) -> std::string {
                if (i + 1 >= argc) throw InputError(std::string(opt) + " needs a value");
                std::string v = argv[++i];
                if (v.rfind("--", 0) == 0) throw InputError(std::string(opt) + " needs a value, got the option \"" + v + "\"");
                if (v.empty()) throw InputError(std::string(opt) + " needs a value, got an empty one");
                return v;
            };
            if (a == "--set") sets.push_back(value("--set"));
            else if (a.rfind("--set=", 0) == 0) sets.push_back(a.substr(6));
            else if (a == "--out" && cmd == "run") out = value("--out");  // never empty (value refuses it)
            else if (a == "--max-memory") limits.maxMemoryBytes = parseSize(value("--max-memory"));
            else if (a == "--quiet" && cmd == "run") quiet = true;
            else if (!a.empty() && a[0] == '-') throw InputError("unknown option \"" + a + "\" for " + cmd + " (see unifsi --help)");
            else if (scenePath.empty()) scenePath = a;
            else throw InputError("only one scene file, got \"" + scenePath + "\" and \"" + a + "\"");
        }
        if (scenePath.empty()) throw InputError(cmd + ": no scene file given");
        Scene scene = loadScene(scenePath, sets, limits);
        const std::string choice =
            scene.strategyReason.empty() ? std::string(scene.solver.partitioned.on ? "partitioned"
                                                       : scene.solver.strategy == Strategy::coupled ? "coupled" : "segregated")
                                         : "auto, " + scene.strategyReason;
        if (cmd == "check") {
            std::cout << scenePath << ": valid (" << long(scene.mesh.nx) * scene.mesh.ny << " cells, "
                      << (scene.time.steady ? std::string("static") : std::to_string(scene.time.steps) + " steps")
                      << "; strategy " << choice << "; about " << long(scene.memoryEstimateBytes / 1048576.0 + 1)
                      << " MB)\n";
            for (const auto& w : scene.warnings) std::cerr << "unifsi: warning: " << w << "\n";
            return 0;
        }
        if (out.empty()) out = "runs/" + stem(scenePath);
        ResultDir dir(out);  // before the run: unwritable or busy is found now
        if (!quiet) std::cerr << "unifsi: strategy " << choice << "\n";
        RunResult r = runScene(scene, !quiet, &dir);
        writeResults(dir, scene, r);
        const Verdict v = verdictOf(scene, r);
        for (const auto& line : v.lines) std::cerr << "unifsi: " << line << "\n";
        if (v.failed) {
            std::cerr << "unifsi: the results up to there are in " << out << "/ (summary.json: \"verdict\": \"failed\")\n";
            return 1;
        }
        if (!quiet) std::cout << resultBlock(scene, r) << std::flush;
        if (!quiet)
            std::cerr << "unifsi: " << (scene.time.steady ? 0 : r.steps) << " steps in " << r.wallSeconds
                      << " s; results in " << out << "/\n";
        return 0;
    } catch (const InputError& e) {
        std::cerr << "unifsi: error: " << e.what() << "\n";
        return 2;
    } catch (const IoError& e) {
        std::cerr << "unifsi: cannot write the results: " << e.what() << "\n";
        return 3;
    } catch (const std::bad_alloc&) {
        std::cerr << "unifsi: run failed: out of memory (the estimate was too low: please report the scene)\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "unifsi: run failed: " << e.what() << "\n";
        return 1;
    }
}
