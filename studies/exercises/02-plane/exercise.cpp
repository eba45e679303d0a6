// Exercise 02: plane stress or plane strain?  The paper's Table 2 rebuilt
// from static solves (the maximum of a suddenly applied, held load is twice
// the static deflection; the frequency from the mesh's own eigenproblem), in
// both planes, against the paper's predicted and analytic columns: where its
// 9-15% gap comes from.
#include "beam.hpp"
#include "exercise.hpp"
#include <cmath>

using namespace unifsi;
using namespace unifsi::exercise;
namespace an = unifsi::analytic;

namespace {
const char* usage = R"(exercise-02 - plane stress or plane strain? The paper's Table 2 rebuilt

Usage: build/exercises/02-plane [--out DIR] [--quick] [--answers] [--set key=value ...] [--scene FILE]
  (make exercise-02 [SET='key=value ...'] [SCENE=my.json] [ANSWERS=1])

Solves the three cantilevers of the paper's Table 2 (studies/exercises/02-plane/beams.json with L = 10,
20, 40 m and 2 cells per metre; --quick: the same) statically in plane stress and in plane strain, with
the mesh's fundamental frequency, and writes into DIR (default reports/exercises/02-plane): table2.md and
.csv (twice the static deflection and the frequency beside the paper's predicted and analytic columns and
beam theory in each plane), and with --answers the key answers.md.  --set applies to every run, last.
)";

struct Beam { double L, paperMax, paperFreq; };
}  // namespace

int main(int argc, char** argv) {
    return mainOf(argc, argv, "exercise-02", usage, "reports/exercises/02-plane", [](const Args& a) {
        const json base = baseScene(a, "studies/exercises/02-plane/beams.json");
        const std::vector<Beam> beams = {{10, 0.0866, 11.64}, {20, 0.62, 3.32}, {40, 4.72, 0.86}};  // Table 2, "Predicted"
        std::vector<Run> runs;
        for (const Beam& b : beams)
            for (const char* plane : {"stress", "strain"}) {
                json j = base;
                const double h = j["mesh"]["height"].get<double>();
                j["mesh"]["length"] = b.L;
                j["mesh"]["nx"] = static_cast<int>(std::lround(j["mesh"]["ny"].get<int>() * b.L / h));
                j["plane"] = plane;
                j["probes"] = {{{"name", "tip"}, {"point", {b.L, j["mesh"]["origin"][1].get<double>() + h / 2}}}};
                runs.push_back(run(a, "L" + fmt(b.L, 3) + "-" + plane, j));
            }
        Runner runner = runAll(a, runs);
        std::ostringstream csv, md;
        csv << "beam,plane,twice_static_m,paper_predicted_max_m,diff_pct,eq19_analytic_plane_stress_m,eq19_this_plane_m,"
               "frequency_hz,paper_predicted_hz,freq_diff_pct,eq20_plane_stress_hz,eq20_this_plane_hz\n";
        md << "# Exercise 02: Table 2 in both planes\n\nMaximum: twice the static end deflection (the peak of an undamped "
              "response to a load applied at once and held). Frequency: the mesh's fundamental (no time-step error). "
              "Differences against the paper's predicted column. Eq. 19 and 20 as the paper prints them (plane stress), and "
              "with E' = E/(1-nu^2), nu' = nu/(1-nu) for plane strain.\n\n"
              "| beam | plane | 2 x static [m] | paper [m] | diff [%] | Eq. 19 x 2, plane stress | Eq. 19 x 2, this plane | f [Hz] "
              "| paper [Hz] | diff [%] | Eq. 20, plane stress | Eq. 20, this plane |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        std::ostringstream key;
        double worstStrain = 0, worstStress = 0, paperGap = 0;
        for (size_t i = 0; i < runs.size(); ++i) {
            const Beam& b = beams[i / 2];
            const Scene s = parseScene(runs[i].scene);
            const json sum = runner.summary(runs[i].name);
            const double twice = 2 * sum["probes"]["tip"]["y"]["final"].get<double>(), f = sum["fundamental_frequency_hz"].get<double>();
            const double E = s.material.E, nu = s.material.nu, h = s.mesh.height, tau = s.boundaries[1].traction.y();
            const an::PlaneMaterial m = s.material.plane == Plane::strain ? an::planeStrainEquivalent(E, nu) : an::PlaneMaterial{E, nu};
            const double eq19 = 2 * an::cantileverEndDeflection(tau, b.L, h, E, nu), eq19p = 2 * an::cantileverEndDeflection(tau, b.L, h, m.E, m.nu);
            const double eq20 = an::eulerBernoulliFrequency(E, s.material.rho, b.L, h), eq20p = an::eulerBernoulliFrequency(m.E, s.material.rho, b.L, h);
            const double dMax = 100 * (twice / b.paperMax - 1), dF = 100 * (f / b.paperFreq - 1);
            (s.material.plane == Plane::strain ? worstStrain : worstStress) =
                std::max(s.material.plane == Plane::strain ? worstStrain : worstStress, std::abs(dMax));
            paperGap = std::max(paperGap, 100 * std::abs(b.paperMax - eq19) / eq19);
            const std::string beam = fmt(b.L, 3) + "x" + fmt(h, 3);
            csv << beam << ',' << planeName(s.material.plane) << ',' << fmt(twice, 6) << ',' << b.paperMax << ',' << fmt(dMax, 4) << ','
                << fmt(eq19, 6) << ',' << fmt(eq19p, 6) << ',' << fmt(f, 6) << ',' << b.paperFreq << ',' << fmt(dF, 4) << ','
                << fmt(eq20, 6) << ',' << fmt(eq20p, 6) << '\n';
            md << "| " << beam << " | " << planeName(s.material.plane) << " | " << fmt(twice, 4) << " | " << b.paperMax << " | "
               << fmt(dMax, 3) << " | " << fmt(eq19, 4) << " | " << fmt(eq19p, 4) << " | " << fmt(f, 4) << " | " << b.paperFreq
               << " | " << fmt(dF, 3) << " | " << fmt(eq20, 4) << " | " << fmt(eq20p, 4) << " |\n";
            key << "| " << beam << ", plane " << planeName(s.material.plane) << " | " << fmt(twice, 4) << " m (" << fmt(dMax, 3)
                << "%) | " << fmt(f, 4) << " Hz (" << fmt(dF, 3) << "%) |\n";
        }
        writeTable(a, "table2", csv, md);
        const double nu = parseScene(runs[0].scene).material.nu;
        std::ostringstream k;
        k << "# Exercise 02: answer key\n\nGenerated by `make exercise-02 ANSWERS=1` (unifsi " << unifsiVersion()
          << "); nothing here is typed by hand. The table is `table2.md`.\n\n**Central numbers** (against the paper's predicted "
             "column).\n\n| beam, plane | maximum (2 x static) | frequency |\n|---|---|---|\n"
          << key.str() << "\nWorst maximum difference to the paper: " << fmt(worstStrain, 3) << "% in plane strain, " << fmt(worstStress, 3)
          << "% in plane stress. The paper's own gap between its predicted maxima and its analytic column (Eq. 19 x 2, plane stress): "
             "up to " << fmt(paperGap, 3) << "%.\n\n"
          << "**Where the gap comes from.** The paper's predicted values are plane-strain values (they match plane strain, not plane "
             "stress), but its analytic column uses the plane-stress formulas. Plane strain is stiffer by 1/(1 - nu^2) = "
          << fmt(1 / (1 - nu * nu), 4) << ": it lowers the deflection by " << fmt(100 * nu * nu, 3) << "%, most of the paper's 9-15%. "
             "The rest is the 1D theory's own error (shear and the clamp: large for the stubby 10 m beam) and the mesh error of "
             "2 cells per metre. With the formulas taken in the same plane as the computation, the differences shrink to the "
             "columns 'this plane'.\n";
        writeAnswers(a, k.str());
    });
}
