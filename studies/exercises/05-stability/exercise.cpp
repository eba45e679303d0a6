// Exercise 05: stability and the Courant number -- the paper's segregated
// PISO loops (2 correctors, 4 outer loops) against the block-coupled solve of
// the same equations, from small time steps to large ones: the splitting
// error of the loops, their residuals, and where they stop converging or grow.
#include "beam.hpp"
#include "exercise.hpp"
#include <cmath>

using namespace unifsi;
using namespace unifsi::exercise;
namespace an = unifsi::analytic;

namespace {
const char* usage = R"(exercise-05 - stability and the Courant number: segregated PISO loops against the coupled solve

Usage: build/exercises/05-stability [--out DIR] [--quick] [--answers] [--set key=value ...] [--scene FILE]
  (make exercise-05 [SET='key=value ...'] [SCENE=my.json] [ANSWERS=1])

Runs the beam's step response in the paper's velocity-pressure settings (studies/exercises/05-stability/
beam.json, or --scene) at Courant numbers c dt/dx of about 0.4, 1.2, 3.9 and 11.6 (dt = 1e-4, 3e-4, 1e-3,
3e-3 s; --quick: 1e-3 and 3e-3 s), each with the segregated loops (2 x 4) and with the coupled solve, and
writes into DIR (default reports/exercises/05-stability): stability.md and .csv (maximum end deflection,
the loops' splitting error, their worst residual and unconverged steps, divergence), and with --answers the
key answers.md.  --set applies to every run, last.
)";
}  // namespace

int main(int argc, char** argv) {
    return mainOf(argc, argv, "exercise-05", usage, "reports/exercises/05-stability", [](const Args& a) {
        const json base = baseScene(a, "studies/exercises/05-stability/beam.json");
        const std::vector<double> dts = a.quick ? std::vector<double>{1e-3, 3e-3} : std::vector<double>{1e-4, 3e-4, 1e-3, 3e-3};
        std::vector<Run> runs;
        for (double dt : dts)
            for (const char* strategy : {"segregated", "coupled"}) {
                json j = base;
                j["time"]["dt"] = dt;
                j["solver"] = study::solverOf(strategy);  // segregated: unconverged steps are the measurement, not a failure
                j["output"] = {{"probe_every", 1}};
                runs.push_back(run(a, std::string(strategy) + "-dt" + fmt(dt, 3), j));
            }
        Runner runner = runAll(a, runs);
        const Scene s0 = parseScene(runs[0].scene);
        const double c = s0.material.plane == Plane::strain
                             ? an::dilatationalSpeedPlaneStrain(s0.material.E, s0.material.nu, s0.material.rho)
                             : an::dilatationalSpeedPlaneStress(s0.material.E, s0.material.nu, s0.material.rho);
        const double dx = std::min(s0.mesh.length / s0.mesh.nx, s0.mesh.height / s0.mesh.ny);
        // The loops as run (task 4 sets piso.outer): "segregated 2x4" is the paper's 2 correctors x 4 outer loops.
        const Scene seg0 = parseScene(runs[0].scene);
        const std::string loops = "segregated " + std::to_string(seg0.solver.piso.correctors) + "x" + std::to_string(seg0.solver.piso.outer);
        double boundedUpTo = 0, divergesFrom = 0;  // Courant numbers of the segregated runs
        std::ostringstream csv, md, key;
        csv << "dt_s,courant,strategy,max_tip_m,splitting_error_pct,worst_residual,unconverged_steps,steps,diverged\n";
        md << "# Exercise 05: the segregated loops against the coupled solve\n\nCourant number c dt/dx with c = " << fmt(c, 5)
           << " m/s (the dilatational speed) and dx = " << dx << " m. Splitting error: the segregated run's maximum end "
              "deflection against the coupled run's at the same dt. A run that diverged (NaN, or a probe beyond 1000 domain "
              "sizes) stops there: its steps are those it took.\n\n| dt [s] | Courant | strategy | max tip [m] | splitting error [%] | "
              "worst residual | unconverged steps | diverged |\n|---|---|---|---|---|---|---|---|\n";
        for (size_t k = 0; k < runs.size(); k += 2) {
            const double dt = runs[k].scene["time"]["dt"].get<double>(), C = c * dt / dx;  // as run (after --set)
            const json seg = runner.summary(runs[k].name), cpl = runner.summary(runs[k + 1].name);
            const double maxC = cpl["probes"]["tip"]["y"]["max"].get<double>();
            for (const json* sj : {&seg, &cpl}) {
                const json& sum = *sj;
                const bool segregated = sj == &seg;
                const double mx = sum["probes"]["tip"]["y"]["max"].get<double>();
                const bool diverged = sum.contains("diverged");
                const long unconverged = sum["outer_iterations"]["unconverged"].get<long>(), steps = sum["steps"].get<long>();
                const std::string split = !segregated ? "-" : diverged ? "(diverged)" : fmt(100 * (mx / maxC - 1), 3);
                const std::string status = diverged ? "at step " + std::to_string(steps) : "no";
                const double residual = sum["outer_iterations"]["worst_residual"].get<double>();
                csv << dt << ',' << fmt(C, 4) << ',' << (segregated ? "segregated" : "coupled") << ',' << (diverged ? "" : fmt(mx, 6)) << ','
                    << (segregated && !diverged ? fmt(100 * (mx / maxC - 1), 4) : "") << ',' << fmt(residual, 3) << ',' << unconverged << ','
                    << steps << ',' << (diverged ? "yes" : "no") << '\n';
                if (segregated && !diverged) boundedUpTo = std::max(boundedUpTo, C);
                if (segregated && diverged) divergesFrom = divergesFrom > 0 ? std::min(divergesFrom, C) : C;
                md << "| " << dt << " | " << fmt(C, 3) << " | " << (segregated ? loops : std::string("coupled")) << " | "
                   << (diverged ? "-" : fmt(mx, 5)) << " | " << split << " | " << fmt(residual, 3) << " | " << unconverged << " of " << steps
                   << " | " << status << " |\n";
                if (segregated)
                    key << "| dt = " << dt << " s (Courant " << fmt(C, 3) << ") | " << split << (diverged ? "" : "%") << " | " << fmt(residual, 3)
                        << " | " << unconverged << " of " << steps << " | " << status << " |\n";
            }
        }
        writeTable(a, "stability", csv, md);
        std::ostringstream k;
        k << "# Exercise 05: answer key\n\nGenerated by `make exercise-05 ANSWERS=1` (unifsi " << unifsiVersion()
          << "); nothing here is typed by hand. The table is `stability.md`.\n\n**Central numbers** (the " << loops << " loops: "
          << seg0.solver.piso.correctors << " correctors, " << seg0.solver.piso.outer << " outer loops).\n\n"
             "| time step | splitting error of the maximum | worst residual | unconverged steps | diverged |\n|---|---|---|---|---|\n"
          << key.str()
          << "\n**Predict before you run.** An implicit scheme's step is unconditionally stable when its equations are solved; the "
             "segregated loops solve them only approximately (a fixed 2 correctors and 4 outer loops), and the coupling they "
             "leave out -- between velocity and pressure, across the components -- grows with the Courant number: pressure "
             "waves cross more cells per step than the loops can pass information. So the splitting error and the residual "
             "grow with c dt/dx, and beyond some Courant number the loops stop converging or the run grows, while the coupled "
             "solve stays stable at every step.\n\n"
          << "**Tasks 3 and 4: where the limit lies.** With these loops (" << loops << ") the segregated runs "
          << (boundedUpTo > 0 ? "stay bounded up to Courant number " + fmt(boundedUpTo, 3) : std::string("stay bounded at none of these steps"))
          << (divergesFrom > 0 ? std::string(" and diverge from Courant number ") + fmt(divergesFrom, 3)
                               : std::string(" and none of them diverges"))
          << "; the coupled runs stay bounded at every step. Task 4 (`SET='piso.outer=20'`) reruns the table with 20 outer "
             "loops: compare its limit with the 2x4 loops' (the stability study, reports/stability, maps both: more loops "
             "widen the range but no fixed count is stable at every Courant number).\n";
        writeAnswers(a, k.str());
    });
}
