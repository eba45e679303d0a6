// Exercise 07: the pressure on a traction boundary -- the velocity-pressure
// formulation's two pressure conditions (the paper's normal projection of the
// momentum equation, and the traction balance) against the displacement
// formulation, whose pressure is derived from the stress; with pictures of
// the pressure field and of the two conditions' difference.
#include "exercise.hpp"
#include <cmath>

using namespace unifsi;
using namespace unifsi::exercise;

namespace {
const char* usage = R"(exercise-07 - the pressure on a traction boundary: the two pressure conditions

Usage: build/exercises/07-pressure [--out DIR] [--quick] [--answers] [--set key=value ...] [--scene FILE]
  (make exercise-07 [SET='key=value ...'] [SCENE=my.json] [ANSWERS=1])

Solves the beam statically (studies/exercises/07-pressure/beam.json, or --scene) in the velocity-pressure
formulation with the normal-momentum and the traction-balance conditions, and in the displacement
formulation, on the scene's mesh and on one refined 2 times (--quick: the scene's mesh only), and writes
into DIR (default reports/exercises/07-pressure): pressure.md and .csv (tip deflection, the pressure of the
boundary cells against the displacement formulation's, the drift from the constitutive pressure),
fig_pressure.png (the two conditions' pressure fields and their difference), fig_pressure_displacement.png,
and with --answers the key answers.md.  --set applies to every run, last.
)";
}  // namespace

int main(int argc, char** argv) {
    return mainOf(argc, argv, "exercise-07", usage, "reports/exercises/07-pressure", [](const Args& a) {
        json base = baseScene(a, "studies/exercises/07-pressure/beam.json");
        tipProbeAtEnd(base);  // task 4 shortens the beam

        const std::vector<int> refine = a.quick ? std::vector<int>{1} : std::vector<int>{1, 2};
        struct Case { std::string id, formulation, condition; int refine; };
        std::vector<Case> cases;
        std::vector<Run> runs;
        for (int r : refine)
            for (const auto& [id, f, c] : std::vector<std::tuple<std::string, std::string, std::string>>{
                     {"normal-momentum", "velocity-pressure", "normal-momentum"},
                     {"traction-balance", "velocity-pressure", "traction-balance"},
                     {"displacement", "displacement", ""}}) {
                json j = base;
                j["formulation"] = f;
                if (c.empty()) j.erase("pressure_bc");
                else j["pressure_bc"] = c;
                j["mesh"]["nx"] = j["mesh"]["nx"].get<int>() * r;
                j["mesh"]["ny"] = j["mesh"]["ny"].get<int>() * r;
                const std::string name = id + "-" + std::to_string(j["mesh"]["nx"].get<int>()) + "x" + std::to_string(j["mesh"]["ny"].get<int>());
                cases.push_back({id, f, c, r});
                runs.push_back(run(a, name, j));
            }
        Runner runner = runAll(a, runs);
        std::ostringstream csv, md;
        csv << "case,mesh,tip_deflection_m,boundary_p_diff_rel,interior_p_diff_rel,pressure_drift_rel\n";
        md << "# Exercise 07: the pressure on the traction boundaries\n\nStatic. Boundary and interior: the largest difference of "
              "the cells' pressure from the displacement formulation's on the same mesh, over its largest |p|, for the cells "
              "next to a traction side and for the others (the clamp's column left out: its corners are singular). Drift: max |p + K tr grad D| over max |p|, how far the solved pressure "
              "is from the one Hooke's law gives (velocity-pressure only).\n\n| case | mesh | tip deflection [m] | boundary cells | "
              "interior cells | drift |\n|---|---|---|---|---|---|\n";
        std::map<std::string, double> key;
        for (size_t k = 0; k < cases.size(); ++k) {
            const Scene s = parseScene(runs[k].scene);
            const std::string mesh = std::to_string(s.mesh.nx) + "x" + std::to_string(s.mesh.ny);
            const size_t ref = (k / 3) * 3 + 2;  // the displacement run on the same mesh
            const study::CellTable t = study::readFieldsCsv(runner.folder(runs[k].name) + "/fields.csv");
            const study::CellTable d = study::readFieldsCsv(runner.folder(runs[ref].name) + "/fields.csv");
            const auto &p = t.column("p"), &pd = d.column("p");
            double scale = 0, bnd = 0, in = 0;
            for (double v : pd) scale = std::max(scale, std::abs(v));
            for (int j = 0; j < s.mesh.ny; ++j)
                for (int i = 0; i < s.mesh.nx; ++i) {
                    const size_t c = i + size_t(s.mesh.nx) * j;
                    // The clamp's column is left out: its corners are singular (exercise 01).
                    if (i == 0) continue;
                    const bool boundary = j == 0 || j == s.mesh.ny - 1 || i == s.mesh.nx - 1;  // next to a traction side
                    (boundary ? bnd : in) = std::max(boundary ? bnd : in, std::abs(p[c] - pd[c]) / scale);
                }
            const json sum = runner.summary(runs[k].name);
            const double tip = sum["probes"]["tip"]["y"]["final"].get<double>();
            const std::string drift = sum.contains("pressure_drift") ? fmt(sum["pressure_drift"]["relative"].get<double>(), 3) : "";
            csv << cases[k].id << ',' << mesh << ',' << fmt(tip, 6) << ',' << fmt(bnd, 4) << ',' << fmt(in, 4) << ',' << drift << '\n';
            md << "| " << cases[k].id << " | " << mesh << " | " << fmt(tip, 5) << " | " << (k == ref ? "-" : fmt(bnd, 3)) << " | "
               << (k == ref ? "-" : fmt(in, 3)) << " | " << (drift.empty() ? "-" : drift) << " |\n";
            key[cases[k].id + " " + mesh + " tip"] = tip;
            if (k != ref) key[cases[k].id + " " + mesh + " boundary"] = bnd, key[cases[k].id + " " + mesh + " interior"] = in;
        }
        writeTable(a, "pressure", csv, md);
        PlotOptions conditions = study::fieldPicture("p", {runner.folder(runs[1].name), runner.folder(runs[0].name)},
                                                     {"traction balance", "normal momentum (the paper's)"});
        conditions.difference = true;
        study::drawPicture(conditions, a.out + "/fig_pressure");
        study::drawPicture(study::fieldPicture("p", {runner.folder(runs[2].name)}, {"displacement formulation (p derived from the stress)"}),
                           a.out + "/fig_pressure_displacement");
        std::ostringstream k;
        k << "# Exercise 07: answer key\n\nGenerated by `make exercise-07 ANSWERS=1` (unifsi " << unifsiVersion()
          << "); nothing here is typed by hand. The table is `pressure.md`.\n\n**Central numbers.**\n\n| quantity | value |\n|---|---|\n";
        for (const auto& [name, v] : key) k << "| " << name << " | " << fmt(v, 4) << " |\n";
        k << "\n**Predict before you run.** On a traction boundary the momentum equation needs the pressure on the face, and "
             "nothing prescribes it: the traction t = sigma n fixes only the combination of the deviatoric stress and p. The "
             "paper takes p from the momentum equation projected on the face normal (normal momentum); the alternative takes it "
             "from the normal traction itself, p_b = n.(dev sigma) n - t.n (traction balance). Both are consistent, so both "
             "converge to the same answer, but they differ on coarse meshes, and most in the cells next to the boundary.\n\n"
          << "**What the table shows.** ";
        for (const std::string c : {"normal-momentum", "traction-balance"}) {
            const std::string m0 = std::to_string(runs[0].scene["mesh"]["nx"].get<int>()) + "x" + std::to_string(runs[0].scene["mesh"]["ny"].get<int>());
            const double b = key[c + " " + m0 + " boundary"], i = key[c + " " + m0 + " interior"];
            k << "With " << c << " the boundary cells' pressure departs from the displacement formulation's by " << fmt(100 * b, 3)
              << "% of max |p|, the interior's by " << fmt(100 * i, 3) << "% (" << (b > i ? "the boundary is worse" : "the interior is worse") << "). ";
        }
        if (refine.size() > 1) {
            auto meshOf = [&](size_t r) { return std::to_string(runs[r].scene["mesh"]["nx"].get<int>()) + "x" + std::to_string(runs[r].scene["mesh"]["ny"].get<int>()); };
            k << "Refined from " << meshOf(0) << " to " << meshOf(3) << ": ";
            for (const std::string c : {"normal-momentum", "traction-balance"})
                k << c << " boundary " << fmt(100 * key[c + " " + meshOf(0) + " boundary"], 3) << "% -> " << fmt(100 * key[c + " " + meshOf(3) + " boundary"], 3)
                  << "%, interior " << fmt(100 * key[c + " " + meshOf(0) + " interior"], 3) << "% -> " << fmt(100 * key[c + " " + meshOf(3) + " interior"], 3) << "%; ";
            k << "(the displacement formulation's own pressure has a mesh error too: it is the reference here, not the exact answer). ";
        }
        k << "The drift column says how far each keeps its solved pressure from Hooke's law's p = -K tr grad D.\n";
        writeAnswers(a, k.str());
    });
}
