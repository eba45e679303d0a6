// Exercise 01: finite volumes on a cantilever -- static deflection under mesh
// refinement, the observed order, Richardson extrapolation, and the 1D beam
// theories beside the 2D answer.  Worksheet: worksheet.md beside this file.
#include "beam.hpp"
#include "exercise.hpp"
#include <cmath>

using namespace unifsi;
using namespace unifsi::exercise;
namespace an = unifsi::analytic;

namespace {
const char* usage = R"(exercise-01 - the cantilever: deflection, mesh refinement, observed order, Richardson

Usage: build/exercises/01-cantilever [--out DIR] [--quick] [--answers] [--set key=value ...] [--scene FILE]
  (make exercise-01 [SET='key=value ...'] [SCENE=my.json] [ANSWERS=1])

Runs the static cantilever (studies/exercises/01-cantilever/cantilever.json, or --scene) on meshes
refined by 2 (ny = 2, 4, 8, 16, 32 cells through the height, 10 ny along; --quick: 8, 16, 32) and writes
into DIR (default reports/exercises/01-cantilever): deflection.md and .csv (tip deflection per mesh,
its change, the observed order), fig_convergence.png (the error against the cell size), and with
--answers the teacher's key answers.md.  --set applies to every run, after the exercise's settings.
)";
}  // namespace

int main(int argc, char** argv) {
    return mainOf(argc, argv, "exercise-01", usage, "reports/exercises/01-cantilever", [](const Args& a) {
        json base = baseScene(a, "studies/exercises/01-cantilever/cantilever.json");
        // Task 4 makes the beam longer: a probe left at x = 10 m would read the midpoint.
        tipProbeAtEnd(base);
        const std::vector<int> nys = a.quick ? std::vector<int>{8, 16, 32} : std::vector<int>{2, 4, 8, 16, 32};
        std::vector<Run> runs;
        for (int ny : nys) {
            json j = base;
            j["mesh"]["ny"] = ny;
            j["mesh"]["nx"] = ny * static_cast<int>(std::lround(j["mesh"]["length"].get<double>() / j["mesh"]["height"].get<double>()));
            runs.push_back(run(a, "ny" + std::to_string(ny), j));
        }
        Runner runner = runAll(a, runs);
        // The scene as run (after --set): the geometry and material of the references.
        const Scene s = parseScene(runs[0].scene);
        const double L = s.mesh.length, h = s.mesh.height, E = s.material.E, nu = s.material.nu;
        const double tau = s.boundaries[1].traction.y();
        const an::PlaneMaterial m = s.material.plane == Plane::strain ? an::planeStrainEquivalent(E, nu) : an::PlaneMaterial{E, nu};
        const double eb = 4 * tau * std::pow(L, 3) / (m.E * h * h);                      // Euler-Bernoulli
        const double tim = an::cantileverEndDeflection(tau, L, h, m.E, m.nu);           // Eq. 19 (with shear)
        std::vector<double> d, dx;
        for (const Run& r : runs) {
            d.push_back(runner.summary(r.name)["probes"]["tip"]["y"]["final"].get<double>());
            dx.push_back(h / r.scene["mesh"]["ny"].get<int>());
        }
        const size_t n = d.size();
        const double order = observedOrder(d[n - 2] - d[n - 3], d[n - 1] - d[n - 2]);
        const double richardson = d[n - 1] + (d[n - 1] - d[n - 2]) / (std::pow(2.0, order) - 1);
        std::ostringstream csv, md, data;
        csv << "ny,nx,cells,dx_m,tip_deflection_m,change_pct,observed_order,error_vs_richardson_pct\n";
        md << "# Exercise 01: tip deflection under mesh refinement\n\n"
           << "Static, plane " << planeName(s.material.plane) << ", L = " << L << " m, h = " << h << " m, end shear " << tau
           << " Pa, E = " << E << " Pa, nu = " << nu << ".\n\n| ny | nx | cells | dx [m] | tip deflection [m] | change [%] | "
              "observed order |\n|---|---|---|---|---|---|---|\n";
        data << "# dx_m error_vs_richardson_m\n";
        for (size_t k = 0; k < n; ++k) {
            const int ny = runs[k].scene["mesh"]["ny"].get<int>(), nx = runs[k].scene["mesh"]["nx"].get<int>();
            const std::string change = k ? fmt(100 * (d[k] - d[k - 1]) / d[k], 3) : "";
            // Changes of opposite sign: not yet in the asymptotic range (no order).
            const bool monotone = k >= 2 && (d[k - 1] - d[k - 2]) * (d[k] - d[k - 1]) > 0;
            const std::string p = k < 2 ? "" : monotone ? fmt(observedOrder(d[k - 1] - d[k - 2], d[k] - d[k - 1]), 3) : "(changes of opposite sign)";
            csv << ny << ',' << nx << ',' << nx * ny << ',' << dx[k] << ',' << fmt(d[k], 8) << ',' << change << ',' << p << ','
                << fmt(100 * (d[k] - richardson) / richardson, 4) << '\n';
            md << "| " << ny << " | " << nx << " | " << nx * ny << " | " << dx[k] << " | " << fmt(d[k], 6) << " | " << change
               << " | " << p << " |\n";
            data << dx[k] << ' ' << std::abs(d[k] - richardson) << '\n';
        }
        md << "\nRichardson extrapolation from the last three meshes: " << fmt(richardson, 6) << " m (observed order "
           << fmt(order, 3) << ").\n";
        writeTable(a, "deflection", csv, md);
        writeFileAtomically(a.out + "/convergence.dat", data.str());
        drawFigure(a, "01-cantilever", "fig_convergence", {{"data", a.out + "/convergence.dat"}});
        std::ostringstream k;
        k << "# Exercise 01: answer key\n\nGenerated by `make exercise-01 ANSWERS=1` (unifsi " << unifsiVersion()
          << ") from the runs in this folder; nothing here is typed by hand.\n\n"
          << "**Central numbers.**\n\n| quantity | value |\n|---|---|\n"
          << "| tip deflection, finest mesh (" << runs.back().scene["mesh"]["nx"].get<int>() << "x" << runs.back().scene["mesh"]["ny"].get<int>()
          << ") | " << fmt(d.back(), 6) << " m |\n"
          << "| observed order (last three meshes) | " << fmt(order, 3) << " |\n"
          << "| Richardson extrapolation | " << fmt(richardson, 6) << " m |\n"
          << "| Euler-Bernoulli, 4 tau L^3 / (E h^2) | " << fmt(eb, 6) << " m (" << fmt(100 * (eb - richardson) / richardson, 3) << "% from Richardson) |\n"
          << "| Timoshenko (the paper's Eq. 19, with shear) | " << fmt(tim, 6) << " m (" << fmt(100 * (tim - richardson) / richardson, 3) << "% from Richardson) |\n"
          << "| coarsest mesh against Richardson | " << fmt(100 * (d[0] - richardson) / richardson, 3) << "% |\n\n"
          << "**Approach.** " << (d.size() >= 3 && (d[1] - d[0]) * (d[2] - d[1]) < 0
                                        ? "The deflection is not monotone in the mesh: the coarsest mesh is too stiff, the next too "
                                          "flexible, and only from there on does it converge steadily (from above here). The observed "
                                          "order is meaningful only on meshes in that asymptotic range: the last three.\n\n"
                                        : "The deflection converges monotonically on these meshes.\n\n")
          << "**Predict before you run.** (1) The shear term of Eq. 19 adds 3/4 (1 + nu) (h/L)^2 = "
          << fmt(100 * 0.75 * (1 + m.nu) * h * h / (L * L), 3) << "% to Euler-Bernoulli here. (2) A second-order method on a smooth "
          << "problem divides the error by 4 per halving of dx; the table shows by how much it really falls.\n\n"
          << "**Why the order is not 2.** The clamped corners (x = 0, y = +-h/2) hold a fixed edge against a free one: the exact "
             "2D stress there is singular (it grows without bound towards the corner), so the error near the corners falls more "
             "slowly than h^2 and pulls the observed order of the tip deflection below 2 on coarse meshes, towards 2 as the "
             "singular region's share of the deflection shrinks.\n\n"
          << "**Why the 2D answer differs from Eq. 19.** Eq. 19 comes from the 2D elasticity solution with the end section "
             "free to warp and only the centreline held; the scene clamps the whole end (D = 0 on x = 0), which is stiffer: "
             "the Richardson value is below Eq. 19 by the amount in the table, and the difference shrinks like (h/L)^2 for "
             "slender beams (extension question).\n\n"
          << "Figure: `fig_convergence.png`, the error against the cell size on log-log axes.\n";
        writeAnswers(a, k.str());
    });
}
