// Exercise 09: stress waves -- the arrival of the dilatational front along a
// strip pushed at one end (sides on rollers: uniaxial strain, so the front
// travels at c = sqrt((lambda + 2 mu)/rho)), and how a coarse mesh, a large
// time step or a first-order scheme smear and delay it.
#include "beam.hpp"
#include "exercise.hpp"
#include <cmath>

using namespace unifsi;
using namespace unifsi::exercise;
namespace an = unifsi::analytic;

namespace {
const char* usage = R"(exercise-09 - stress waves: the dilatational front, its speed, and its smearing

Usage: build/exercises/09-waves [--out DIR] [--quick] [--answers] [--set key=value ...] [--scene FILE]
  (make exercise-09 [SET='key=value ...'] [SCENE=my.json] [ANSWERS=1])

Runs the strip pushed at its left end (studies/exercises/09-waves/bar.json, or --scene) on 25, 50, 100
and 200 cells along at a Courant number c dt/dx of 0.5, on 100 cells at Courant numbers 0.25, 1 and 4,
and with Euler instead of BDF2 (--quick: 50 and 100 cells, Courant 0.5 and 4), and writes into DIR
(default reports/exercises/09-waves): waves.md and .csv (arrival times at x = 2.5, 5, 7.5 m, the
measured speed, the front's width), fig_fronts.png (the stress at x = 5 m against time), and with
--answers the key answers.md.  --set applies to every run, last.
)";

}  // namespace

int main(int argc, char** argv) {
    return mainOf(argc, argv, "exercise-09", usage, "reports/exercises/09-waves", [](const Args& a) {
        const json base = baseScene(a, "studies/exercises/09-waves/bar.json");
        const Scene s0 = parseScene(base);
        // The front's speed for the strip's sides (task 4 frees one): on rollers (symmetry) it is in uniaxial
        // strain, c = sqrt((lambda + 2 mu)/rho); free to contract in the plane, it carries the long-wave speed
        // of a plate, sqrt(E/(rho (1 - nu^2))), in plane strain, and of a bar, sqrt(E/rho), in plane stress.
        auto freeSide = [&](Side side) {
            const BoundarySpec& b = s0.boundaries[static_cast<int>(side)];
            return b.type == "traction" && b.traction.norm() == 0 && b.pressure == 0;
        };
        const bool sidesFree = freeSide(Side::top) || freeSide(Side::bottom), strain = s0.material.plane == Plane::strain;
        const double E = s0.material.E, nu = s0.material.nu, rho = s0.material.rho;
        const double c = sidesFree ? (strain ? an::dilatationalSpeedPlaneStress(E, nu, rho) : an::barWaveSpeed(E, rho))
                                   : (strain ? an::dilatationalSpeedPlaneStrain(E, nu, rho) : an::dilatationalSpeedPlaneStress(E, nu, rho));
        const std::string cName = sidesFree ? (strain ? "sqrt(E/(rho (1 - nu^2))) (a side free: the plate speed)" : "sqrt(E/rho) (a side free: the bar speed)")
                                            : (strain ? "sqrt((lambda + 2 mu)/rho)" : "sqrt(E/(rho (1 - nu^2)))");
        const double L = s0.mesh.length, sigma0 = -s0.boundaries[0].traction.x();  // the applied s_xx (compression: < 0)
        struct Case { int nx; double courant; std::string scheme; };
        std::vector<Case> cases;
        if (a.quick) cases = {{50, 0.5, "bdf2"}, {100, 0.5, "bdf2"}, {100, 4, "bdf2"}};
        else cases = {{25, 0.5, "bdf2"}, {50, 0.5, "bdf2"}, {100, 0.5, "bdf2"}, {200, 0.5, "bdf2"},
                      {100, 0.25, "bdf2"}, {100, 1, "bdf2"}, {100, 4, "bdf2"}, {100, 0.5, "euler"}};
        std::vector<Run> runs;
        for (const Case& k : cases) {
            json j = base;
            j["mesh"]["nx"] = k.nx;
            const double dt = k.courant * (L / k.nx) / c;
            const double end = 0.85 * L / c + 0.15 * L / c;  // until the front nears the far end (x = 8.5 m .. 10 m)
            j["time"] = {{"scheme", k.scheme}, {"dt", dt}, {"end", end}};
            runs.push_back(run(a, k.scheme + "-nx" + std::to_string(k.nx) + "-C" + fmt(k.courant, 3), j));
        }
        Runner runner = runAll(a, runs);
        for (size_t k = 0; k < cases.size(); ++k) {  // as run (after --set)
            const json& j = runs[k].scene;
            cases[k].nx = j["mesh"]["nx"].get<int>(), cases[k].scheme = j["time"]["scheme"].get<std::string>();
            cases[k].courant = c * j["time"]["dt"].get<double>() / (j["mesh"]["length"].get<double>() / cases[k].nx);
        }
        std::ostringstream csv, md, fronts;
        csv << "scheme,nx,dx_m,courant,dt_s,arrival_2.5_s,arrival_5_s,arrival_7.5_s,exact_5_s,delay_5_pct,measured_speed_m_s,"
               "speed_error_pct,front_width_m,overshoot_pct\n";
        md << "# Exercise 09: the dilatational front\n\nc = " << cName << " = " << fmt(c, 5) << " m/s (plane " << planeName(s0.material.plane) << ", "
           << "E = " << s0.material.E << " Pa, nu = " << s0.material.nu << ", rho = " << s0.material.rho << " kg/m3). Arrival: the "
           << "first time s_xx reaches half the applied stress. Speed: 5 m over the arrivals at x = 2.5 and 7.5 m. Front width: c "
              "times the time from 10% to 90% of the applied stress at x = 5 m. Overshoot: the largest |s_xx| at x = 5 m above the "
              "applied stress.\n\n| scheme | cells along | Courant number | arrival at 5 m [ms] | exact [ms] | delay [%] | speed [m/s] "
              "| speed error [%] | front width [m] | overshoot [%] |\n|---|---|---|---|---|---|---|---|---|---|\n";
        std::map<std::string, double> central;
        for (size_t r = 0; r < cases.size(); ++r) {
            const study::Series p = runner.probes(runs[r].name);
            const auto &s25 = p.column("x2.5_sxx"), &s5 = p.column("x5_sxx"), &s75 = p.column("x7.5_sxx");
            const double t25 = firstCrossing(p.t, s25, 0.5 * sigma0), t5 = firstCrossing(p.t, s5, 0.5 * sigma0), t75 = firstCrossing(p.t, s75, 0.5 * sigma0);
            const double t10 = firstCrossing(p.t, s5, 0.1 * sigma0), t90 = firstCrossing(p.t, s5, 0.9 * sigma0);
            double peak = 0;
            for (double v : s5) peak = std::max(peak, std::abs(v));
            const double exact5 = 5 / c, speed = 5 / (t75 - t25), width = c * (t90 - t10), over = 100 * (peak / std::abs(sigma0) - 1);
            const Case& k = cases[r];
            const double dt = runs[r].scene["time"]["dt"].get<double>();
            csv << k.scheme << ',' << k.nx << ',' << L / k.nx << ',' << k.courant << ',' << fmt(dt, 5) << ',' << fmt(t25, 6) << ','
                << fmt(t5, 6) << ',' << fmt(t75, 6) << ',' << fmt(exact5, 6) << ',' << fmt(100 * (t5 / exact5 - 1), 4) << ','
                << fmt(speed, 6) << ',' << fmt(100 * (speed / c - 1), 4) << ',' << fmt(width, 4) << ',' << fmt(over, 3) << '\n';
            md << "| " << k.scheme << " | " << k.nx << " | " << k.courant << " | " << fmt(1e3 * t5, 4) << " | " << fmt(1e3 * exact5, 4)
               << " | " << fmt(100 * (t5 / exact5 - 1), 3) << " | " << fmt(speed, 5) << " | " << fmt(100 * (speed / c - 1), 3) << " | "
               << fmt(width, 3) << " | " << fmt(over, 3) << " |\n";
            for (size_t i = 0; i < p.t.size(); ++i) fronts << r << ' ' << 1e3 * p.t[i] << ' ' << s5[i] / std::abs(sigma0) << '\n';
            fronts << "\n\n";
            const std::string id = k.scheme + "-" + std::to_string(k.nx) + "-" + fmt(k.courant, 3);
            central[id + " speed"] = speed, central[id + " width"] = width, central[id + " delay"] = 100 * (t5 / exact5 - 1);
        }
        writeTable(a, "waves", csv, md);
        writeFileAtomically(a.out + "/fronts.dat", fronts.str());
        std::string titles;
        for (const Case& k : cases) titles += (titles.empty() ? "" : " ") + k.scheme + "," + std::to_string(k.nx) + "-cells,C=" + fmt(k.courant, 3);
        drawFigure(a, "09-waves", "fig_fronts", {{"data", a.out + "/fronts.dat"}, {"titles", titles}, {"n", std::to_string(cases.size())}, {"exact", fmt(1e3 * 5 / c, 6)}});
        std::ostringstream k;
        k << "# Exercise 09: answer key\n\nGenerated by `make exercise-09 ANSWERS=1` (unifsi " << unifsiVersion()
          << "); nothing here is typed by hand. The table is `waves.md`.\n\n**Central numbers.**\n\n| quantity | value |\n|---|---|\n"
          << "| c = " << cName << " | " << fmt(c, 5) << " m/s |\n"
          << "| exact arrival at x = 5 m | " << fmt(1e3 * 5 / c, 4) << " ms |\n";
        for (const auto& [key, v] : central) k << "| " << key << " | " << fmt(v, 4) << " |\n";
        k << "\n**Predict before you run.** With the sides on rollers the strip cannot contract sideways (uniaxial strain), so "
             "the stiffness of the front is lambda + 2 mu, not E: c = " << fmt(c, 5) << " m/s, against sqrt(E/rho) = "
          << fmt(std::sqrt(s0.material.E / s0.material.rho), 5) << " m/s for a free bar. The front reaches 5 m after "
          << fmt(1e3 * 5 / c, 4) << " ms.\n\n"
          << "**Task 4 (a side free).** The strip can then contract sideways in its plane: in plane strain the front carries "
             "the plate speed sqrt(E/(rho (1 - nu^2))) = "
          << fmt(an::dilatationalSpeedPlaneStress(E, nu, rho), 5) << " m/s, not sqrt(E/rho) = " << fmt(an::barWaveSpeed(E, rho), 5)
          << " m/s (a bar free in both directions: plane stress) nor the rollers' " << fmt(an::dilatationalSpeedPlaneStrain(E, nu, rho), 5)
          << " m/s. That speed is the long-wave limit: a front is made of waves down to a few cells long, and in a strip "
             "as wide as those waves are long the short ones travel slower (the strip disperses them), so the measured speeds "
             "scatter below it and the front spreads more than on rollers" << (sidesFree ? " (this run: the speed column)" : "") << ".\n\n"
          << "**What the numerics do.** A finite-volume mesh cannot carry a front sharper than a few cells, and an implicit "
             "scheme damps the short waves the front is made of, the more the larger omega dt: so the front is smeared over a "
             "width that grows with dx and with the Courant number c dt/dx, and the half-amplitude arrival shifts. The speed "
             "measured between two probes stays close to c on every mesh: smearing widens the front but moves its middle "
             "little. Euler smears far more than BDF2 at the same step (first order) but does not ring: BDF2's front "
             "overshoots the applied stress (the overshoot column: the dispersion of a second-order scheme, whose short "
             "waves lag behind the front instead of being damped), Euler's hardly at all.\n";
        writeAnswers(a, k.str());
    });
}
