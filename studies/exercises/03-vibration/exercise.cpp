// Exercise 03: vibration -- the first bending frequency from a free vibration
// (the beam released from its static deflection) and from the eigen-solve of
// the same mesh, for slenderness L/h from 2 to 40, against Euler-Bernoulli and
// Timoshenko beam theory; and the first axial mode of the stubbiest beam.
#include "beam.hpp"
#include "exercise.hpp"
#include <cmath>

using namespace unifsi;
using namespace unifsi::exercise;
namespace an = unifsi::analytic;

namespace {
const char* usage = R"(exercise-03 - vibration: the first frequency against slenderness, two beam theories, the axial mode

Usage: build/exercises/03-vibration [--out DIR] [--quick] [--answers] [--set key=value ...] [--scene FILE]
  (make exercise-03 [SET='key=value ...'] [SCENE=my.json] [ANSWERS=1])

For L/h = 2, 5, 10, 20, 40 (--quick: 2, 10, 40) the cantilever of studies/exercises/03-vibration/beam.json
(or --scene), 8 cells through the height, is solved for its fundamental frequency (the mesh's eigenproblem)
and released from its static deflection (a free vibration over 5 periods, BDF2, 200 steps per period); the
L/h = 2 beam is also released from an axial stretch.  Writes into DIR (default reports/exercises/03-vibration):
frequency.md and .csv (both frequencies beside Euler-Bernoulli and Timoshenko), fig_frequency.png, and with
--answers the key answers.md.  --set applies to every run, last.
)";
}  // namespace

int main(int argc, char** argv) {
    return mainOf(argc, argv, "exercise-03", usage, "reports/exercises/03-vibration", [](const Args& a) {
        const json base = baseScene(a, "studies/exercises/03-vibration/beam.json");
        const std::vector<double> slender = a.quick ? std::vector<double>{2, 10, 40} : std::vector<double>{2, 5, 10, 20, 40};
        const Scene s0 = parseScene(base);
        const double E = s0.material.E, nu = s0.material.nu, rho = s0.material.rho, h = s0.mesh.height;
        const an::PlaneMaterial m = s0.material.plane == Plane::strain ? an::planeStrainEquivalent(E, nu) : an::PlaneMaterial{E, nu};
        const double kappa = an::cowperShearCoefficient(m.nu);
        std::vector<Run> runs;
        for (double r : slender) {
            const double L = r * h;
            json j = base;
            j["mesh"]["length"] = L;
            j["mesh"]["nx"] = static_cast<int>(std::lround(r * j["mesh"]["ny"].get<int>()));
            j["probes"] = {{{"name", "tip"}, {"point", {L, s0.mesh.origin.y() + h / 2}}}};
            json eig = j;
            eig["time"] = {{"scheme", "static"}};
            eig.erase("initial");
            eig["boundaries"]["right"].erase("history");
            eig["output"] = {{"fundamental_frequency", true}};
            runs.push_back(run(a, "eigen-L" + fmt(r, 3), eig));
            // Free vibration: 200 steps per period of the (lower) Timoshenko estimate, 5 periods.
            const double T = 1 / an::timoshenkoFrequency(m.E, m.nu, rho, L, h, kappa), dt = T / 200;
            j["time"] = {{"scheme", "bdf2"}, {"dt", dt}, {"end", 1000 * dt}};
            runs.push_back(run(a, "free-L" + fmt(r, 3), j));
        }
        // The axial mode of the stubbiest beam: released from an end tension.
        json ax = runs[1].scene;
        ax["boundaries"]["right"]["traction"] = {s0.boundaries[1].traction.norm(), 0};
        const double Lax = slender[0] * h, cbar = std::sqrt(m.E / rho), fax = cbar / (4 * Lax);  // clamped-free bar
        ax["time"] = {{"scheme", "bdf2"}, {"dt", 1 / fax / 200}, {"end", 1000 / fax / 200}};
        runs.push_back(run(a, "axial-L" + fmt(slender[0], 3), ax));
        Runner runner = runAll(a, runs);
        std::ostringstream csv, md, dat, key;
        csv << "L_over_h,eigen_hz,free_vibration_hz,euler_bernoulli_hz,timoshenko_hz,eigen_vs_eb_pct,eigen_vs_timoshenko_pct\n";
        md << "# Exercise 03: the first bending frequency\n\nh = " << h << " m, 8 cells through the height, plane "
           << planeName(s0.material.plane) << ". Eigen: the mesh's semi-discrete eigenproblem (no time step). Free vibration: "
              "the beam released from its static deflection, frequency from the end deflection's up-crossings over 5 periods. "
              "Euler-Bernoulli: Eq. 20. Timoshenko: shear and rotary inertia (Cowper's kappa = " << fmt(kappa, 4) << ").\n\n"
              "| L/h | eigen [Hz] | free vibration [Hz] | Euler-Bernoulli [Hz] | Timoshenko [Hz] | eigen / EB - 1 [%] | eigen / "
              "Timoshenko - 1 [%] |\n|---|---|---|---|---|---|---|\n";
        dat << "# L_over_h eigen_over_eb free_over_eb timoshenko_over_eb\n";
        for (size_t k = 0; k < slender.size(); ++k) {
            const double L = slender[k] * h;
            const double fe = runner.summary(runs[2 * k].name)["fundamental_frequency_hz"].get<double>();
            const json fy = runner.summary(runs[2 * k + 1].name)["probes"]["tip"]["y"]["frequency_hz"];
            const double ff = fy.is_number() ? fy.get<double>() : NAN;
            const double feb = an::eulerBernoulliFrequency(m.E, rho, L, h), ft = an::timoshenkoFrequency(m.E, m.nu, rho, L, h, kappa);
            csv << slender[k] << ',' << fmt(fe, 6) << ',' << fmt(ff, 6) << ',' << fmt(feb, 6) << ',' << fmt(ft, 6) << ','
                << fmt(100 * (fe / feb - 1), 4) << ',' << fmt(100 * (fe / ft - 1), 4) << '\n';
            md << "| " << slender[k] << " | " << fmt(fe, 5) << " | " << fmt(ff, 5) << " | " << fmt(feb, 5) << " | " << fmt(ft, 5) << " | "
               << fmt(100 * (fe / feb - 1), 3) << " | " << fmt(100 * (fe / ft - 1), 3) << " |\n";
            dat << slender[k] << ' ' << fe / feb << ' ' << ff / feb << ' ' << ft / feb << '\n';
            key << "| L/h = " << slender[k] << " | " << fmt(fe, 5) << " Hz | " << fmt(100 * (ff / fe - 1), 2) << "% | "
                << fmt(100 * (fe / feb - 1), 3) << "% | " << fmt(100 * (fe / ft - 1), 3) << "% |\n";
        }
        double offset = 0;
        int counted = 0;
        for (size_t k = 0; k < slender.size(); ++k)
            if (slender[k] >= 5) {
                const double L = slender[k] * h;
                offset += 100 * (runner.summary(runs[2 * k].name)["fundamental_frequency_hz"].get<double>() /
                                     an::timoshenkoFrequency(m.E, m.nu, rho, L, h, kappa) - 1);
                ++counted;
            }
        offset /= std::max(1, counted);
        const json axy = runner.summary(runs.back().name)["probes"]["tip"]["x"]["frequency_hz"];
        const double fa = axy.is_number() ? axy.get<double>() : NAN;
        md << "\nThe first axial mode of the L/h = " << slender[0] << " beam (released from an end tension): " << fmt(fa, 5)
           << " Hz; a clamped-free bar, c/(4L) with c = sqrt(E/rho): " << fmt(fax, 5) << " Hz (" << fmt(100 * (fa / fax - 1), 3) << "%).\n";
        writeTable(a, "frequency", csv, md);
        writeFileAtomically(a.out + "/frequency.dat", dat.str());
        drawFigure(a, "03-vibration", "fig_frequency", {{"data", a.out + "/frequency.dat"}});
        std::ostringstream k;
        k << "# Exercise 03: answer key\n\nGenerated by `make exercise-03 ANSWERS=1` (unifsi " << unifsiVersion()
          << "); nothing here is typed by hand. The table is `frequency.md`.\n\n**Central numbers.**\n\n"
             "| slenderness | eigen-solve | free vibration against the eigen-solve | against Euler-Bernoulli | against Timoshenko |\n"
             "|---|---|---|---|---|\n" << key.str()
          << "| axial mode, L/h = " << slender[0] << " | " << fmt(fa, 5) << " Hz | | bar theory c/(4L) = " << fmt(fax, 5) << " Hz: "
          << fmt(100 * (fa / fax - 1), 3) << "% | |\n\n"
          << "**Predict before you run.** Euler-Bernoulli ignores shear deformation and rotary inertia, both of which lower the "
             "frequency, by a relative amount of order (h/L)^2: negligible at L/h = 40, large at L/h = 2. Timoshenko's beam "
             "includes both and should follow the 2D answer much further down in slenderness; at L/h = 2 no beam theory is "
             "reliable (the section does not stay plane). The free vibration and the eigen-solve measure the same thing (the "
             "semi-discrete system's lowest mode), one in time, one directly: they differ by the time scheme's period error "
             "and by how well a few periods of a multi-mode signal give one frequency.\n\n"
          << "**The constant offset.** From L/h = 5 up the eigen-solve sits " << fmt(offset, 3) << "% from Timoshenko at every "
             "slenderness: that is the mesh's own error with " << s0.mesh.ny << " cells through the height, not a failure of "
             "the beam theory (exercise 01 finds the static deflection of such a mesh a few percent too large, and the "
             "frequency goes as one over its square root); task 4 refines it.\n\n"
          << "**The axial mode** of the stubby beam is far above its bending mode: a bar's longitudinal waves travel at "
             "sqrt(E/rho); the 2D block is not a slender bar (its lateral contraction and the clamp matter), which is the "
             "difference in the table.\n";
        writeAnswers(a, k.str());
    });
}
