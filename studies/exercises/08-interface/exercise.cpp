// Exercise 08: the Lame cylinder and the pressure jump at a fluid-solid
// interface -- the solid's pressure p_s = -tr(sigma)/3 against the gas
// pressure p_fi for tubes from thin (h/r_i = 0.01) to thick (2), and the mean
// hoop stress against the thin-wall formula p r_i / h.
#include "exercise.hpp"
#include "lame.hpp"
#include <cmath>

using namespace unifsi;
using namespace unifsi::exercise;
namespace an = unifsi::analytic;

namespace {
const char* usage = R"(exercise-08 - the pressure jump at a fluid-solid interface (the Lame cylinder)

Usage: build/exercises/08-interface [--out DIR] [--quick] [--answers] [--set key=value ...] [--scene FILE]
  (make exercise-08 [SET='key=value ...'] [SCENE=my.json] [ANSWERS=1])

Runs the quarter tube under internal pressure (studies/exercises/08-interface/tube.json, or --scene) for
h/r_i = 0.01, 0.05, 0.1, 0.5, 1, 2 (--quick: 0.05, 0.5, 2) in the displacement and the velocity-pressure
(traction balance) formulations, with the scene's radial cells and cells about 2:1 along the arc, and
writes into DIR (default reports/exercises/08-interface): interface.md and .csv (p_s/p_fi and the mean
hoop stress over p r_i/h, computed and exact), fig_interface.png, and with --answers the key answers.md.
--set applies to every run, last.
)";
}  // namespace

int main(int argc, char** argv) {
    return mainOf(argc, argv, "exercise-08", usage, "reports/exercises/08-interface", [](const Args& a) {
        const json base = baseScene(a, "studies/exercises/08-interface/tube.json");
        const std::vector<double> ratios = a.quick ? std::vector<double>{0.05, 0.5, 2} : std::vector<double>{0.01, 0.05, 0.1, 0.5, 1, 2};
        struct Case { std::string formulation; double ratio; };
        std::vector<Case> cases;
        std::vector<Run> runs;
        for (const char* f : {"displacement", "velocity-pressure"})
            for (double x : ratios) {
                json j = base;
                const double ri = j["mesh"]["inner_radius"].get<double>(), nr = j["mesh"]["nx"].get<int>();
                j["mesh"]["thickness"] = x * ri;
                // Cells about 2:1 along the arc (at mid-wall), at least 8.
                j["mesh"]["ny"] = std::max(8, static_cast<int>(std::lround(M_PI / 2 * ri * (1 + x / 2) / (2 * x * ri / nr))));
                j["formulation"] = f;
                if (std::string(f) == "velocity-pressure") j["pressure_bc"] = "traction-balance";
                cases.push_back({f, x});
                runs.push_back(run(a, std::string(f == std::string("displacement") ? "disp" : "vp") + "-h" + fmt(x, 3), j));
            }
        Runner runner = runAll(a, runs);
        for (size_t k = 0; k < cases.size(); ++k)  // as run (after --set)
            cases[k].ratio = runs[k].scene["mesh"]["thickness"].get<double>() / runs[k].scene["mesh"]["inner_radius"].get<double>();
        std::ostringstream csv, md, dat;
        csv << "formulation,h_over_ri,cells,ps_over_pfi_exact,ps_over_pfi,hoop_mean_over_thin_wall_exact,hoop_mean_over_thin_wall\n";
        md << "# Exercise 08: the solid's pressure at a pressurised tube\n\np_s = -(s_rr + s_tt + s_zz)/3, averaged over the wall "
              "(exactly uniform); the mean hoop stress over the wall thickness against the thin-wall formula p r_i/h (which "
              "equilibrium makes exact for the mean).\n\n| formulation | h/r_i | cells | p_s/p_fi exact | computed | mean s_tt / (p r_i/h) "
              "exact | computed |\n|---|---|---|---|---|---|---|\n";
        dat << "# formulation h_over_ri exact computed\n";
        double worstP = 0, worstHoop = 0;
        for (size_t k = 0; k < cases.size(); ++k) {
            const Scene s = parseScene(runs[k].scene);
            const double ri = s.mesh.innerRadius, h = s.mesh.thickness, pfi = s.boundaries[0].pressure;
            const study::CellTable t = study::readFieldsCsv(runner.folder(runs[k].name) + "/fields.csv");
            const auto &x = t.column("x"), &y = t.column("y"), &p = t.column("p"), &stt = t.column("stt");
            // Over the wall: p by area (it is uniform), s_tt by radial width (area / r) for its mean across the thickness.
            const Mesh mesh = buildMesh(s.mesh);
            double pa = 0, area = 0, sw = 0, w = 0;
            for (size_t i = 0; i < p.size(); ++i) {
                const double r = std::hypot(x[i], y[i]);
                pa += p[i] * mesh.V[i], area += mesh.V[i];
                sw += stt[i] * mesh.V[i] / r, w += mesh.V[i] / r;
            }
            const double ps = pa / area / pfi, exact = an::interfacePressureRatio(h / ri, s.material.nu);
            const double hoop = sw / w / (pfi * ri / h);
            worstP = std::max(worstP, std::abs(ps / exact - 1));
            worstHoop = std::max(worstHoop, std::abs(hoop - 1));
            csv << cases[k].formulation << ',' << cases[k].ratio << ',' << mesh.nCells() << ',' << fmt(exact, 6) << ',' << fmt(ps, 6)
                << ",1," << fmt(hoop, 6) << '\n';
            md << "| " << cases[k].formulation << " | " << cases[k].ratio << " | " << mesh.nCells() << " | " << fmt(exact, 5) << " | "
               << fmt(ps, 5) << " | 1 | " << fmt(hoop, 5) << " |\n";
            dat << (cases[k].formulation == "displacement" ? "d" : "v") << ' ' << cases[k].ratio << ' ' << exact << ' ' << ps << '\n';
        }
        writeTable(a, "interface", csv, md);
        writeFileAtomically(a.out + "/interface.dat", dat.str());
        drawFigure(a, "08-interface", "fig_interface", {{"data", a.out + "/interface.dat"}});
        const double nu = parseScene(runs[0].scene).material.nu;
        std::ostringstream k;
        k << "# Exercise 08: answer key\n\nGenerated by `make exercise-08 ANSWERS=1` (unifsi " << unifsiVersion()
          << "); nothing here is typed by hand. The table is `interface.md`.\n\n**Central numbers.**\n\n"
          << "| quantity | value |\n|---|---|\n"
          << "| p_s/p_fi, exact, h/r_i = 0.01 | " << fmt(an::interfacePressureRatio(0.01, nu), 4) << " |\n"
          << "| p_s/p_fi, exact, h/r_i = 2 | " << fmt(an::interfacePressureRatio(2, nu), 4) << " |\n"
          << "| worst computed p_s/p_fi against exact, all runs | " << fmt(100 * worstP, 3) << "% |\n"
          << "| worst mean hoop stress against p r_i/h, all runs | " << fmt(100 * worstHoop, 3) << "% |\n\n"
          << "**Predict before you run.** The gas pushes with p_fi; the wall answers mostly with a *tensile* hoop stress "
             "s_tt ~ p r_i/h, which for a thin tube is far larger than p_fi. The solid pressure is minus the mean of the three "
             "normal stresses, so it is dominated by that tension: negative, and large. Exactly (Lame, plane strain), "
             "p_s/p_fi = -(2/3)(1+nu) r_i^2/(r_o^2 - r_i^2), about -(1+nu)/(3 h/r_i) for thin tubes: -43 at h/r_i = 0.01.\n\n"
          << "**What it means for a unified solver.** At the interface one velocity is shared, the traction is continuous, "
             "but the pressure jumps from p_fi in the gas to p_s in the wall: a pressure equation over both media must "
             "allow that jump (the paper's interface challenge).\n";
        writeAnswers(a, k.str());
    });
}
