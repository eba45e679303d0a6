// Exercise 10: a speed-versus-accuracy budget -- reach 1% error in the least
// wall time.  The quantity: the arrival time of the stress front at x = 5 m
// in the strip of exercise 09, whose exact value is x/c; the choices: cells
// along, Courant number, time scheme.  The Pareto front of wall time against
// error, in small.
#include "beam.hpp"
#include "exercise.hpp"
#include <algorithm>
#include <cmath>

using namespace unifsi;
using namespace unifsi::exercise;
namespace an = unifsi::analytic;

namespace {
const char* usage = R"(exercise-10 - a speed-versus-accuracy budget: 1% error in the least wall time

Usage: build/exercises/10-budget [--out DIR] [--quick] [--answers] [--set key=value ...] [--scene FILE]
  (make exercise-10 [SET='key=value ...'] [SCENE=my.json] [ANSWERS=1])

Runs the strip pushed at one end (studies/exercises/10-budget/bar.json, or --scene) on 50, 100, 200, 400
cells along at Courant numbers 0.25, 0.5, 1, 2 with Euler and BDF2 (--quick: 50 and 200 cells, Courant 0.5
and 2), measures the arrival of half the applied stress at x = 5 m against x/c, and writes into DIR (default
reports/exercises/10-budget): budget.md and .csv (error and wall time of every run, the Pareto front, the
cheapest run under 1%), fig_pareto.png, and with --answers the key answers.md.  --set applies to every run.
Wall times are this machine's, one run at a time.
)";

}  // namespace

int main(int argc, char** argv) {
    return mainOf(argc, argv, "exercise-10", usage, "reports/exercises/10-budget", [](const Args& a) {
        const json base = baseScene(a, "studies/exercises/10-budget/bar.json");
        const Scene s0 = parseScene(base);
        const double c = an::dilatationalSpeedPlaneStrain(s0.material.E, s0.material.nu, s0.material.rho);
        const double L = s0.mesh.length, sigma0 = -s0.boundaries[0].traction.x(), exact = 5 / c;
        const std::vector<int> nxs = a.quick ? std::vector<int>{50, 200} : std::vector<int>{50, 100, 200, 400};
        const std::vector<double> courants = a.quick ? std::vector<double>{0.5, 2} : std::vector<double>{0.25, 0.5, 1, 2};
        struct Case { std::string scheme; int nx; double courant; std::string name; double error = NAN, wall = NAN; };
        std::vector<Case> cases;
        std::vector<Run> runs;
        for (const char* scheme : {"euler", "bdf2"})
            for (int nx : nxs)
                for (double C : courants) {
                    json j = base;
                    j["mesh"]["nx"] = nx;
                    const double dt = C * (L / nx) / c;
                    const long steps = std::lround(std::ceil(0.8 * L / c / dt));  // until the front is near x = 8 m
                    j["time"] = {{"scheme", scheme}, {"dt", dt}, {"end", steps * dt}};
                    j["probes"] = {{{"name", "x5"}, {"point", {5.0, s0.mesh.origin.y() + s0.mesh.height / 2}}, {"quantity", {"sigma"}}}};
                    const std::string name = std::string(scheme) + "-nx" + std::to_string(nx) + "-C" + fmt(C, 3);
                    cases.push_back({scheme, nx, C, name});
                    runs.push_back(run(a, name, j));
                }
        Runner runner = runAll(a, runs);
        for (size_t k = 0; k < cases.size(); ++k) {  // as run (after --set)
            const json& j = runs[k].scene;
            cases[k].nx = j["mesh"]["nx"].get<int>(), cases[k].scheme = j["time"]["scheme"].get<std::string>();
            cases[k].courant = c * j["time"]["dt"].get<double>() / (j["mesh"]["length"].get<double>() / cases[k].nx);
        }
        for (Case& k : cases) {
            const study::Series p = runner.probes(k.name);
            k.error = 100 * std::abs(firstCrossing(p.t, p.column("x5_sxx"), 0.5 * sigma0) / exact - 1);
            k.wall = runner.summary(k.name)["wall_time_s"].get<double>();
        }
        // The Pareto front: no other run is both faster and more accurate.
        std::vector<const Case*> front;
        for (const Case& k : cases) {
            bool dominated = false;
            for (const Case& o : cases) dominated = dominated || (o.wall <= k.wall && o.error < k.error) || (o.wall < k.wall && o.error <= k.error);
            if (!dominated) front.push_back(&k);
        }
        std::sort(front.begin(), front.end(), [](const Case* x, const Case* y) { return x->wall < y->wall; });
        const Case* best = nullptr;
        for (const Case& k : cases)
            if (k.error < 1 && (!best || k.wall < best->wall)) best = &k;
        std::ostringstream csv, md, dat;
        csv << "scheme,nx,courant,arrival_error_pct,wall_s,pareto\n";
        md << "# Exercise 10: 1% error in the least wall time\n\nThe arrival of half the applied stress at x = 5 m against x/c = "
           << fmt(1e3 * exact, 5) << " ms. Wall time: this machine, one run at a time (`summary.json`).\n\n"
              "| scheme | cells along | Courant | error [%] | wall [s] | on the Pareto front |\n|---|---|---|---|---|---|\n";
        for (const Case& k : cases) {
            const bool onFront = std::find(front.begin(), front.end(), &k) != front.end();
            csv << k.scheme << ',' << k.nx << ',' << k.courant << ',' << fmt(k.error, 4) << ',' << fmt(k.wall, 4) << ',' << (onFront ? "yes" : "no") << '\n';
            md << "| " << k.scheme << " | " << k.nx << " | " << k.courant << " | " << fmt(k.error, 3) << " | " << fmt(k.wall, 3) << " | "
               << (onFront ? "yes" : "") << " |\n";
            dat << (k.scheme == "euler" ? 0 : 1) << ' ' << k.wall << ' ' << k.error << ' ' << (onFront ? 1 : 0) << '\n';
        }
        md << "\nThe cheapest run under 1%: " << (best ? best->scheme + ", " + std::to_string(best->nx) + " cells, Courant " + fmt(best->courant, 3) +
                                                                 " (" + fmt(best->error, 3) + "% in " + fmt(best->wall, 3) + " s)"
                                                           : std::string("none of these runs")) << ".\n";
        writeTable(a, "budget", csv, md);
        writeFileAtomically(a.out + "/budget.dat", dat.str());
        drawFigure(a, "10-budget", "fig_pareto", {{"data", a.out + "/budget.dat"}});
        std::ostringstream k;
        k << "# Exercise 10: answer key\n\nGenerated by `make exercise-10 ANSWERS=1` (unifsi " << unifsiVersion()
          << "); nothing here is typed by hand; the wall times are the machine's that made it. The table is `budget.md`.\n\n"
             "**Central numbers.**\n\n| quantity | value |\n|---|---|\n"
          << "| exact arrival at x = 5 m | " << fmt(1e3 * exact, 5) << " ms |\n"
          << "| the cheapest run under 1% | "
          << (best ? best->scheme + ", " + std::to_string(best->nx) + " cells, Courant " + fmt(best->courant, 3) + ": " + fmt(best->error, 3) +
                         "% in " + fmt(best->wall, 3) + " s"
                   : std::string("none")) << " |\n"
          << "| runs on the Pareto front | " << front.size() << " of " << cases.size() << " |\n\n"
          << "**Predict before you run.** The arrival of the half-amplitude point is delayed by the smearing of the front "
             "(exercise 09), which grows with the cell size and with the Courant number; the wall time grows with the number "
             "of cells times the number of steps, i.e. like nx^2 / Courant. A first-order scheme smears the front more, but "
             "symmetrically about the exact arrival, so its half-amplitude point can be more accurate than a second-order "
             "scheme's, whose front lags behind its overshoot: the measure chosen decides the winner.\n";
        writeAnswers(a, k.str());
    });
}
