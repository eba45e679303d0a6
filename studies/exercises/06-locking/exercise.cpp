// Exercise 06: volumetric locking as nu -> 0.5 -- the displacement formulation
// against the velocity-pressure one (pressure as an unknown), on a coarse and
// a fine mesh, each against beam theory in plane strain (the paper's Eq. 19
// with E' = E/(1-nu^2), nu' = nu/(1-nu)).
#include "beam.hpp"
#include "exercise.hpp"
#include <cmath>

using namespace unifsi;
using namespace unifsi::exercise;
namespace an = unifsi::analytic;

namespace {
const char* usage = R"(exercise-06 - volumetric locking as nu -> 0.5, and the velocity-pressure formulation

Usage: build/exercises/06-locking [--out DIR] [--quick] [--answers] [--set key=value ...] [--scene FILE]
  (make exercise-06 [SET='key=value ...'] [SCENE=my.json] [ANSWERS=1])

Runs the static plane-strain cantilever (studies/exercises/06-locking/beam.json, or --scene) for nu = 0.3,
0.45, 0.49, 0.499, 0.4999 in the displacement and the velocity-pressure (traction balance) formulations, on
the scene's mesh and on one refined 4 times (--quick: nu = 0.3, 0.499 and the scene's mesh only).  Writes
into DIR (default reports/exercises/06-locking): locking.md and .csv (tip deflection over beam theory),
fig_locking.png, and with --answers the key answers.md.  --set applies to every run, last.
)";
}  // namespace

int main(int argc, char** argv) {
    return mainOf(argc, argv, "exercise-06", usage, "reports/exercises/06-locking", [](const Args& a) {
        json base = baseScene(a, "studies/exercises/06-locking/beam.json");
        tipProbeAtEnd(base);  // task 4 makes the beam thicker
        const std::vector<double> nus = a.quick ? std::vector<double>{0.3, 0.499} : std::vector<double>{0.3, 0.45, 0.49, 0.499, 0.4999};
        const std::vector<int> refine = a.quick ? std::vector<int>{1} : std::vector<int>{1, 4};
        struct Case { std::string formulation; double nu; int refine; std::string name; };
        std::vector<Case> cases;
        std::vector<Run> runs;
        for (int r : refine)
            for (const char* f : {"displacement", "velocity-pressure"})
                for (double nu : nus) {
                    json j = base;
                    j["formulation"] = f;
                    if (std::string(f) == "velocity-pressure") j["pressure_bc"] = "traction-balance";
                    j["material"]["nu"] = nu;
                    j["mesh"]["nx"] = j["mesh"]["nx"].get<int>() * r;
                    j["mesh"]["ny"] = j["mesh"]["ny"].get<int>() * r;
                    const std::string name = std::string(f == std::string("displacement") ? "disp" : "vp") + "-nu" + fmt(nu, 5) +
                                             "-" + std::to_string(j["mesh"]["nx"].get<int>()) + "x" + std::to_string(j["mesh"]["ny"].get<int>());
                    cases.push_back({f, nu, r, name});
                    runs.push_back(run(a, name, j));
                }
        Runner runner = runAll(a, runs);
        for (size_t k = 0; k < cases.size(); ++k) cases[k].nu = runs[k].scene["material"]["nu"].get<double>();  // as run
        std::ostringstream csv, md, dat;
        csv << "formulation,mesh,nu,tip_deflection_m,beam_theory_m,ratio\n";
        md << "# Exercise 06: volumetric locking\n\nStatic cantilever in plane strain; the ratio is the computed tip "
              "deflection over beam theory (Eq. 19 with E' = E/(1-nu^2), nu' = nu/(1-nu)).\n\n"
              "| formulation | mesh | nu | tip deflection [m] | beam theory [m] | ratio |\n|---|---|---|---|---|---|\n";
        dat << "# formulation_refine nu one_minus_2nu ratio\n";
        std::map<std::string, double> ratio;
        for (size_t k = 0; k < cases.size(); ++k) {
            const Scene s = parseScene(runs[k].scene);
            const an::PlaneMaterial m = an::planeStrainEquivalent(s.material.E, s.material.nu);
            const double theory = an::cantileverEndDeflection(s.boundaries[1].traction.y(), s.mesh.length, s.mesh.height, m.E, m.nu);
            const double d = runner.summary(runs[k].name)["probes"]["tip"]["y"]["final"].get<double>();
            const std::string mesh = std::to_string(s.mesh.nx) + "x" + std::to_string(s.mesh.ny);
            ratio[cases[k].name] = d / theory;
            csv << cases[k].formulation << ',' << mesh << ',' << cases[k].nu << ',' << fmt(d, 6) << ',' << fmt(theory, 6) << ','
                << fmt(d / theory, 4) << '\n';
            md << "| " << cases[k].formulation << " | " << mesh << " | " << cases[k].nu << " | " << fmt(d, 5) << " | " << fmt(theory, 5)
               << " | " << fmt(d / theory, 4) << " |\n";
            dat << (cases[k].formulation == "displacement" ? "d" : "v") << cases[k].refine << ' ' << cases[k].nu << ' '
                << 1 - 2 * cases[k].nu << ' ' << d / theory << '\n';
        }
        writeTable(a, "locking", csv, md);
        writeFileAtomically(a.out + "/locking.dat", dat.str());
        drawFigure(a, "06-locking", "fig_locking", {{"data", a.out + "/locking.dat"}});
        auto pick = [&](const std::string& f, double nu, int r) -> double {
            for (const Case& c : cases)
                if (c.formulation == f && c.nu == nu && c.refine == r) return ratio[c.name];
            return NAN;
        };
        std::ostringstream k;
        k << "# Exercise 06: answer key\n\nGenerated by `make exercise-06 ANSWERS=1` (unifsi " << unifsiVersion()
          << "); nothing here is typed by hand. The table is `locking.md`.\n\n"
          << "**Central numbers** (tip deflection over beam theory).\n\n| case | coarse mesh | refined mesh |\n|---|---|---|\n";
        for (double nu : nus)
            for (const char* f : {"displacement", "velocity-pressure"})
                k << "| " << f << ", nu = " << nu << " | " << fmt(pick(f, nu, 1), 4) << " | "
                  << (refine.size() > 1 ? fmt(pick(f, nu, 4), 4) : std::string("-")) << " |\n";
        k << "\n**Predict before you run.** As nu -> 0.5 the bulk modulus K = E/(3(1-2nu)) grows without bound while the shear "
             "modulus stays E/(2(1+nu)) (K/mu = " << fmt(2 * 1.3 / (3 * 0.4), 3) << " at nu = 0.3, " << fmt(2 * 1.499 / (3 * 0.002), 4)
          << " at 0.499): bending needs almost no volume change, but the displacement formulation's low-order cells cannot "
             "bend without changing their volume a little, and each such change costs K. The mesh therefore becomes far too "
             "stiff (it 'locks'): here the ratio falls to " << fmt(pick("displacement", nus.back(), 1), 3) << " at nu = "
          << nus.back() << " on the scene's mesh";
        if (refine.size() > 1)
            k << "; refining 4 times brings nu = 0.499 back to " << fmt(pick("displacement", 0.499, 4), 3) << " but nu = 0.4999 only to "
              << fmt(pick("displacement", 0.4999, 4), 3) << ": each factor of 10 in K/mu asks for a much finer mesh";
        k << ".\n\n"
          << "**The velocity-pressure formulation** carries p as its own unknown, with the constraint p = -K div D written as "
             "a pressure equation: the stiffness K no longer multiplies the bending field, and the ratio stays close to 1 "
             "at every nu (the paper's motivation for treating solids with a fluid's unknowns). What remains on the refined "
             "mesh is beam theory's own error: Eq. 19 lets the clamped section contract freely, the scene does not, and a "
             "nearly incompressible clamp restrains more.\n";
        writeAnswers(a, k.str());
    });
}
