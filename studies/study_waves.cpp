// study_waves: pressure waves in compliant conduits (issue 21).  So far the
// planar channel with elastic walls: the speed of a long pressure pulse in
// water between walls whose outer faces are held, against the long-wave
// formula 1/c^2 = rho_f (1/K_f + e/(a M)) (analytic/compliant_channel.hpp),
// across a sweep of wall compliance that slows the wave from 1x to 3x, and
// where the formula stops holding: a shorter pulse (the liquid's transverse
// inertia: dispersion), a heavy wall and a thick wall (wall inertia).
// The axisymmetric pipe (water hammer): the speed of the pulse in water in an
// elastic pipe against Korteweg's formula and the thick-wall form
// (analytic/compliant_pipe.hpp), Joukowsky's pressure-velocity relation, the
// wall's hoop strain, and the paper's plastic-pipe and artery claims.
// And the added-mass test of the paper's robustness claim: on a short channel,
// the conventional partitioned (Dirichlet-Neumann) coupling on the same
// discrete equations, with fixed and Aitken relaxation, against the unified
// strategies, over the density ratio, the time step and the liquid's
// compressibility.
#include "compliant_channel.hpp"
#include "compliant_pipe.hpp"
#include "study.hpp"
#include <cmath>
#include <map>

using namespace unifsi;
using namespace unifsi::study;
namespace an = unifsi::analytic;

namespace {

const char* usage = R"(study_waves - pressure waves in compliant conduits against the long-wave formula (issue 21)

Usage: study_waves [--out DIR] [--quick] [--jobs N]
  --out DIR   where to write (default reports/waves)
  --quick     three coarse runs (for the tests)
  --jobs N    N runs at a time, each in its own process (default 1)
Writes channel.csv/.md/.tex, pipe.csv/.md/.tex, added_mass.csv/.md/.tex, added_mass_slenderness.csv/.md/.tex, fig_channel_speed, fig_channel_signals, fig_channel_xt
fig_pipe_speed, fig_pipe_xt, fig_added_mass and fig_added_mass_region (.png, .svg), their data (channel_speed.csv,
channel_signals.csv, channel_xt.csv, pipe_speed.csv, pipe_xt.csv, added_mass_cost.csv, added_mass_region.csv),
README.md and the runs under DIR/runs/;
regenerates reports/index.md.  Runs whose scene and program version are unchanged are not rerun.
)";

// One run of the channel: the wall's compliance K_f e/(a M), the pulse's
// duration, the wall's density and thickness over the half-width, the mesh
// refinement and the interface's pressure condition.
struct Channel {
    std::string id, what;
    double compliance, pulse, rhoS, eOverA;
    int refine;
    std::string interfaceBC;
};

// One run of the pipe: the liquid in r < a, the wall a < r < a + e, free
// outside; a pulse at z = 0 (on the liquid and the wall's end), the far end
// closed and held; the speed between two probes on the axis.
struct Pipe {
    std::string id, what;
    double a, e, E, nu, rhoS, rhoF;
    double pulse, length, z1, z2;
    double dr, dz, dt;  // cells [m] and step [s]
    an::CompliantPipe exact(double Kf) const { return {rhoF, Kf, a, e, E, nu}; }
    an::CompliantPipe anchored(double Kf) const { return {rhoF, Kf, a, e, E, nu, an::AxialRestraint::anchored}; }
    an::CompliantPipe closedEnds(double Kf) const { return {rhoF, Kf, a, e, E, nu, an::AxialRestraint::closedEnds}; }
};

constexpr double kA = 0.01, kRhoF = 1000, kKf = 2.2e9, kNu = 0.3, kX1 = 0.4, kX2 = 1.0, kLength = 1.5, kInlet = 0.05;
constexpr double kDt = 1.6875e-6;  // water Courant number 0.5 on 5 mm cells

class WavesStudy {
public:
    WavesStudy(std::string out, bool quick) : out(std::move(out)), quick(quick), runner(this->out + "/runs") {
        const std::string tb = "traction-balance";
        if (quick) {
            cases = {{"q-b0.001", "near rigid", 1e-3, 8e-4, 1000, 0.5, 0, tb}, {"q-b3", "sweep", 3, 8e-4, 1000, 0.5, 0, tb},
                     {"q-b8", "sweep", 8, 8e-4, 1000, 0.5, 0, tb}};
            // D/e = 40 on 0.5 mm x 10 mm cells (the wall one cell), twice the step
            pipes = {{"q-b8", "sweep", kA, 5e-4, pipeModulus(8, 5e-4), 0.0, 1400, kRhoF, 8e-4, kLength, 0.4, 1.0, 5e-4, 0.01, 2 * kDt}};
            return;
        }
        // The thin wall, D/e = 40 (e = 0.5 mm, one cell of 0.5 mm; 5 mm along), nu = 0: psi = 1
        for (double b : {1e-3, 0.3, 1.0, 3.0, 8.0})
            pipes.push_back({"b" + fmt(b), b == 1e-3 ? "near rigid" : "sweep", kA, 5e-4, pipeModulus(b, 5e-4), 0.0, 1400, kRhoF, 8e-4,
                             kLength, 0.4, 1.0, 5e-4, 0.005, kDt});
        pipes.push_back({"b8-fine", "mesh and step halved", kA, 5e-4, pipeModulus(8, 5e-4), 0.0, 1400, kRhoF, 8e-4, kLength, 0.4, 1.0,
                         2.5e-4, 0.0025, kDt / 2});
        pipes.push_back({"b8-nu0.3", "nu = 0.3 (Poisson coupling)", kA, 5e-4, pipeModulus(8, 5e-4), 0.3, 1400, kRhoF, 8e-4, kLength,
                         0.4, 1.0, 5e-4, 0.005, kDt});
        // Thicker walls at the same E as the thin one's K_f D/(E e) = 8 would need
        for (double e : {1e-3, 2.5e-3})
            pipes.push_back({"e" + fmt(1e3 * e) + "mm", "thicker wall, D/e = " + fmt(2 * kA / e), kA, e, pipeModulus(8, e), 0.0, 1400,
                             kRhoF, 8e-4, kLength, 0.4, 1.0, 5e-4, 0.005, kDt});
        // The paper's two claims (parameters: README.md of the report)
        pipes.push_back({"pvc", "water in a PVC pipe", kA, 2e-3, 3e9, 0.4, 1400, kRhoF, 8e-4, kLength, 0.4, 1.0, 5e-4, 0.005, kDt});
        pipes.push_back({"artery", "blood in an artery-like tube", 0.004, 8e-4, 5e5, 0.45, 1100, 1060, 0.02, 0.5, 0.15, 0.3, 4e-4, 0.0025,
                         5e-5});
        for (double b : {1e-3, 0.1, 1.0, 3.0, 8.0})
            cases.push_back({"b" + fmt(b), b == 1e-3 ? "near rigid" : "sweep", b, 8e-4, 1000, 0.5, 1, tb});
        cases.push_back({"b8-pulse0.4", "shorter pulse (dispersion)", 8, 4e-4, 1000, 0.5, 1, tb});
        cases.push_back({"b8-pulse0.2", "shorter pulse (dispersion)", 8, 2e-4, 1000, 0.5, 1, tb});
        cases.push_back({"b8-heavy", "heavy wall (rho_s 8000)", 8, 8e-4, 8000, 0.5, 1, tb});
        cases.push_back({"b8-thick", "thick wall (e = 2a)", 8, 8e-4, 1000, 2.0, 1, tb});
        cases.push_back({"b8-thick-cell-pressure", "thick wall, interface cell-pressure", 8, 8e-4, 1000, 2.0, 1, "cell-pressure"});
        cases.push_back({"b8-fine", "mesh and step halved", 8, 8e-4, 1000, 0.5, 2, tb});
        cases.push_back({"b8-cell-pressure", "interface cell-pressure", 8, 8e-4, 1000, 0.5, 1, "cell-pressure"});
    }

    void run(int jobs) {
        std::vector<Run> runs;
        for (const Channel& c : cases) runs.push_back({"channel-" + c.id, scene(c)});
        runs.push_back({"channel-xt", xtScene()});
        for (const Pipe& p : pipes) runs.push_back({"pipe-" + p.id, pipeScene(p)});
        runs.push_back({"pipe-xt", pipeXtScene()});
        for (const auto& liquid : liquids())
            for (double ratio : ratios())
                for (double h : steps())
                    for (const auto& st : addedStrategies) runs.push_back({addedName(liquid, ratio, h, st), addedScene(liquid, ratio, h, st)});
        for (double e : slendernesses())
            for (double ratio : slenderRatios)
                for (const auto& st : addedStrategies)
                    runs.push_back({addedName("incompressible", ratio, 1e-5, st, e), addedScene("incompressible", ratio, 1e-5, st, e)});
        runner.runAll(runs, jobs);
        writeChannel();
        writeXt();
        writePipe();
        writePipeXt();
        writeAddedMass();
        writeFigures();
        writeReadme();
    }

private:
    const std::string out;
    const bool quick;
    Runner runner;
    std::vector<Channel> cases;
    std::vector<Pipe> pipes;
    std::map<std::string, std::string> summary;

    // The wall's E for which Korteweg's formula gives K_f D/(E e) = beta (psi = 1)
    static double pipeModulus(double beta, double e) { return kKf * 2 * kA / (e * beta); }
    long pipeSteps(const Pipe& p) const {
        return std::lround(std::ceil((p.pulse + p.z2 / p.exact(kKf).thickSpeed()) * 1.05 / p.dt));
    }
    json pipeScene(const Pipe& p) const {
        json j = loadJson("studies/scenes/waves_pipe.json");
        const int nWater = static_cast<int>(std::lround(p.a / p.dr)), nWall = static_cast<int>(std::lround(p.e / p.dr));
        j["mesh"]["length"] = p.a + p.e;
        j["mesh"]["nx"] = nWater + nWall;
        j["mesh"]["height"] = p.length;
        j["mesh"]["ny"] = static_cast<int>(std::lround(p.length / p.dz));
        j["material"] = {{"E", p.E}, {"nu", p.nu}, {"rho", p.rhoS}};
        j["regions"][0]["fluid"]["rho"] = p.rhoF;
        j["regions"][0]["cells"]["box"] = {{0, 0}, {p.a, p.length}};
        j["boundaries"]["bottom"]["history"]["duration"] = p.pulse;
        j["time"]["dt"] = p.dt;
        j["time"]["end"] = pipeSteps(p) * p.dt;
        j["probes"][0]["point"] = {0.5 * p.dr, p.z1};
        j["probes"][1]["point"] = {0.5 * p.dr, p.z2};
        j["probes"][2]["point"] = {p.a + 0.5 * p.dr, p.z2};  // the wall's first cell centre
        return j;
    }

    an::CompliantChannel exact(const Channel& c) const {
        const double e = c.eOverA * kA;
        return {kRhoF, kKf, kA, e, kKf * e / (kA * c.compliance)};
    }
    // Mesh: 5 mm along (quick: 10 mm), the water's half-width in 8 rows (quick: 4), the wall in rows of the same height.
    int rowsWater(const Channel& c) const { return (quick ? 4 : 8) * std::max(c.refine, 1); }
    double dy(const Channel& c) const { return kA / rowsWater(c); }
    double dt(const Channel& c) const { return quick ? 2 * kDt : kDt / std::max(c.refine, 1); }
    // To the pulse's end passing x2 at the formula's speed (within the window before the far end's reflection returns)
    long steps(const Channel& c) const { return std::lround(std::ceil((c.pulse + kX2 / exact(c).speed()) / dt(c))); }

    json scene(const Channel& c) const {
        json j = loadJson("studies/scenes/waves_channel.json");
        const an::CompliantChannel ex = exact(c);
        const double e = ex.e, E = ex.M * (1 + kNu) * (1 - 2 * kNu) / (1 - kNu);
        const int rowsWall = static_cast<int>(std::lround(e / dy(c)));
        j["mesh"]["height"] = kA + e;
        j["mesh"]["ny"] = rowsWater(c) + rowsWall;
        j["mesh"]["nx"] = static_cast<int>(std::lround(kLength / (quick ? 0.01 : 0.005 / std::max(c.refine, 1))));
        j["material"]["E"] = E;
        j["material"]["rho"] = c.rhoS;
        j["regions"][0]["cells"]["box"] = {{0, 0}, {kLength, kA}};
        j["regions"][1]["cells"]["box"] = {{0, kA}, {kInlet, kA + e}};
        j["boundaries"]["left"]["history"]["duration"] = c.pulse;
        j["interface_pressure_bc"] = c.interfaceBC;
        j["time"]["dt"] = dt(c);
        j["time"]["end"] = steps(c) * dt(c);
        j["probes"][0]["point"] = {kX1, 0.5 * dy(c)};
        j["probes"][1]["point"] = {kX2, 0.5 * dy(c)};
        return j;
    }

    // The time of a probe's largest pressure before t_max, refined by the
    // parabola through the three samples around it.
    static double peakTime(const Series& s, const std::string& probe, double tMax) {
        const std::vector<double>& p = s.column(probe + "_p");
        size_t k = 1;
        for (size_t i = 1; i + 1 < p.size() && s.t[i] <= tMax; ++i)
            if (p[i] > p[k]) k = i;
        const double a = p[k - 1], b = p[k], c = p[k + 1];
        return s.t[k] + 0.5 * (a - c) / (a - 2 * b + c) * (s.t[k + 1] - s.t[k]);
    }

    void writeChannel() {
        Table t({"case", "what", "compliance", "pulse_ms", "rho_s", "e_over_a", "c_exact_ms", "c_ms", "error_pct", "slowing", "wall_s"},
                {"case", "what", "K_f e/(a M)", "pulse [ms]", "rho_s [kg/m3]", "e/a", "c formula [m/s]", "c computed [m/s]",
                 "error %", "c_water/c", "wall [s]"});
        std::ostringstream speeds, signals;
        speeds << "compliance,c_over_cwater,c_exact_over_cwater\n";
        double worstSweep = 0, slowest = 0;
        for (const Channel& c : cases) {
            const std::string name = "channel-" + c.id;
            const an::CompliantChannel ex = exact(c);
            const json sm = runner.summary(name);
            if (sm.value("verdict", "") == "failed") {  // it diverged: no speed to read
                t.add({c.id, c.what, fmt(c.compliance, 3), fmt(1e3 * c.pulse, 3), fmt(c.rhoS), fmt(c.eOverA), fmt(ex.speed(), 5),
                       "diverged", "", "", fmt(sm["wall_time_s"].get<double>(), 3)});
                summary[key(c.id)] = "diverged";
                if (c.what == "sweep" || c.what == "near rigid") summary["sweep_diverged"] += c.id + " ";
                continue;
            }
            const Series s = runner.probes(name);
            // Peaks before the far end's reflection could return to the probe
            const double t1 = peakTime(s, "x1", (2 * kLength - kX1) / ex.speed());
            const double t2 = peakTime(s, "x2", (2 * kLength - kX2) / ex.speed());
            const double speed = (kX2 - kX1) / (t2 - t1), err = 100 * (speed / ex.speed() - 1);
            t.add({c.id, c.what, fmt(c.compliance, 3), fmt(1e3 * c.pulse, 3), fmt(c.rhoS), fmt(c.eOverA), fmt(ex.speed(), 5),
                   fmt(speed, 5), fmt(err, 3), fmt(ex.liquidSpeed() / speed, 4),
                   fmt(runner.summary(name)["wall_time_s"].get<double>(), 3)});
            if (c.what == "sweep" || c.what == "near rigid") {
                worstSweep = std::max(worstSweep, std::abs(err));
                slowest = std::max(slowest, ex.liquidSpeed() / speed);
                speeds << fmt(c.compliance, 6) << ',' << fmt(speed / ex.liquidSpeed(), 8) << ',' << fmt(ex.speed() / ex.liquidSpeed(), 8) << '\n';
            }
            summary[key(c.id)] = fmt(err, 3);
        }
        // The signals of the slowest sweep case and of the near-rigid one
        const std::string slow = quick ? "channel-q-b8" : "channel-b8", rigid = quick ? "channel-q-b0.001" : "channel-b0.001";
        const Series a = runner.probes(slow), b = runner.probes(rigid);
        signals << "t_ms,p_x1_kpa,p_x2_kpa,p_rigid_x1_kpa,p_rigid_x2_kpa\n";
        for (size_t i = 0; i < a.t.size(); ++i) {
            const size_t k = std::min(i, b.t.size() - 1);
            const bool rigidOn = i < b.t.size();
            signals << fmt(1e3 * a.t[i], 6) << ',' << fmt(a.column("x1_p")[i] / 1e3, 6) << ',' << fmt(a.column("x2_p")[i] / 1e3, 6) << ','
                    << (rigidOn ? fmt(b.column("x1_p")[k] / 1e3, 6) : "nan") << ','
                    << (rigidOn ? fmt(b.column("x2_p")[k] / 1e3, 6) : "nan") << '\n';
        }
        t.write(out + "/channel");
        writeFileAtomically(out + "/channel_speed.csv", speeds.str());
        writeFileAtomically(out + "/channel_signals.csv", signals.str());
        summary["channel_rows"] = t.markdown();
        summary["worst_sweep"] = fmt(worstSweep, 3);
        if (summary["sweep_diverged"].empty()) summary["sweep_diverged"] = "none";
        summary["slowest"] = fmt(slowest, 3);
    }

    // The x-t diagram: the three-times-slower channel with the pressure probed
    // on the centreline every 5 cm (quick: every 10 cm), every 4th step.
    Channel xtCase() const { return quick ? cases.back() : cases[4]; }  // K_f e/(a M) = 8
    std::vector<double> xtPoints() const {
        std::vector<double> x;
        const double dx = quick ? 0.1 : 0.05;
        for (int i = 1; i * dx < kLength - 1e-9; ++i) x.push_back(i * dx);
        return x;
    }
    json xtScene() const {
        const Channel c = xtCase();
        json j = scene(c);
        json probes = json::array();
        for (double x : xtPoints()) probes.push_back({{"name", "x" + fmt(x)}, {"point", {x, 0.5 * dy(c)}}, {"quantity", {"p"}}});
        j["probes"] = probes;
        j["output"] = {{"probe_every", 4}};
        return j;
    }
    // An x-t (z-t) diagram's data: the pressure of a run's probes <axis><x> at xtPoints(), one block per time
    // (gnuplot's image), into file under out.
    void writeXtCsv(const std::string& run, const std::string& axis, const std::string& file) const {
        const Series s = runner.probes(run);
        std::ostringstream o;
        o << "t_ms," << axis << "_m,p_kpa\n";
        for (size_t i = 0; i < s.t.size(); ++i) {
            for (double x : xtPoints()) o << fmt(1e3 * s.t[i], 6) << ',' << fmt(x) << ',' << fmt(s.column(axis + fmt(x) + "_p")[i] / 1e3, 5) << '\n';
            o << '\n';
        }
        writeFileAtomically(out + "/" + file, o.str());
    }
    // channel_xt.csv: p(x, t) on the grid of probes, one block per time (gnuplot's image), and the peak's path at the
    // formula's speed: through the rigid inlet at the water's speed, then at c.
    void writeXt() {
        const Channel c = xtCase();
        const an::CompliantChannel ex = exact(c);
        writeXtCsv("channel-xt", "x", "channel_xt.csv");
        summary["xt_speed"] = fmt(ex.speed(), 4);
        xtPath_ = {1e3 * (0.5 * c.pulse + kInlet / ex.liquidSpeed()), kInlet, 1e3 / ex.speed()};
    }
    std::vector<double> xtPath_;  // t0 [ms] at x0 [m], dt/dx [ms/m] of the peak at the formula's speed

    // The pipe's table: the speed against Korteweg's formula and the thick-wall
    // form (free axially; anchored too where nu > 0), Joukowsky's p = rho c v
    // at z2 (the peaks of p and of the axial velocity on the axis, c the
    // thick-wall form's), and the
    // wall's hoop strain there at the pressure's peak against D dp/(2 E e) and
    // Lame's thick tube at that radius.
    void writePipe() {
        Table t({"case", "what", "D_over_e", "E_pa", "nu", "c_korteweg_ms", "c_thick_ms", "c_ms", "error_korteweg_pct",
                 "error_korteweg_mean_pct", "error_thick_pct", "error_anchored_pct", "error_closed_pct", "slowing", "joukowsky_pct", "hoop_thin_pct",
                 "hoop_lame_pct", "wall_s"},
                {"case", "what", "D/e", "E [Pa]", "nu", "Korteweg [m/s]", "thick wall [m/s]", "computed [m/s]", "vs Korteweg %",
                 "vs Korteweg, mean D %", "vs thick %", "vs anchored %", "vs closed ends %", "c_rigid/c", "p/(rho c_thick v) - 1 %", "hoop vs D dp/(2Ee) %",
                 "hoop vs Lame %", "wall [s]"});
        std::ostringstream speeds;
        speeds << "beta,c_over_crigid,korteweg_over_crigid\n";
        double worst = 0, worstJ = 0, slowest = 0;
        for (const Pipe& p : pipes) {
            const std::string name = "pipe-" + p.id;
            const an::CompliantPipe ex = p.exact(kKf), anch = p.anchored(kKf);
            const json sm = runner.summary(name);
            if (sm.value("verdict", "") == "failed") {
                t.add({p.id, p.what, fmt(2 * p.a / p.e, 3), fmt(p.E, 3), fmt(p.nu), fmt(ex.kortewegSpeed(), 5), fmt(ex.thickSpeed(), 5), "diverged",
                       "", "", "", "", "", "", "", "", "", fmt(sm["wall_time_s"].get<double>(), 3)});
                pipeResults_[p.id] = {"diverged", "-", "-", "-", "-", "-", "-", "-", "-", "-", "-", "-"};
                continue;
            }
            const Series s = runner.probes(name);
            const double c0 = ex.thickSpeed();
            const double t1 = peakTime(s, "z1", (2 * p.length - p.z1) / c0), t2 = peakTime(s, "z2", (2 * p.length - p.z2) / c0);
            const double c = (p.z2 - p.z1) / (t2 - t1);
            // The peaks of p, of the axial velocity, and the wall's hoop strain at z2 at the pressure's peak sample
            const std::vector<double>& pz = s.column("z2_p");
            const std::vector<double>& vz = s.column("z2_Uy");
            const std::vector<double>& ur = s.column("wall_x");
            size_t k = 0;
            for (size_t i = 0; i < pz.size() && s.t[i] <= (2 * p.length - p.z2) / c0; ++i)
                if (pz[i] > pz[k]) k = i;
            double vmax = 0;
            for (size_t i = 0; i < vz.size() && s.t[i] <= (2 * p.length - p.z2) / c0; ++i) vmax = std::max(vmax, vz[i]);
            const double rWall = p.a + 0.5 * p.dr, hoop = ur[k] / rWall;
            const double errK = 100 * (c / ex.kortewegSpeed() - 1), errT = 100 * (c / c0 - 1);
            const double errA = 100 * (c / anch.thickSpeed() - 1), errC = 100 * (c / p.closedEnds(kKf).thickSpeed() - 1);
            // Korteweg's formula read with the wall's mean diameter D + e (the other convention of the thin-wall theory)
            an::CompliantPipe mean = ex;
            mean.a = p.a + 0.5 * p.e;
            const double errM = 100 * (c / mean.kortewegSpeed() - 1);
            // Joukowsky with the exact speed of the form the scene models (the free thick-wall tube), not
            // the computed one: with the computed c it would not test the speed (issue 40)
            const double joukowsky = 100 * (pz[k] / ex.joukowsky(c0, vmax) - 1);
            const double hoopThin = 100 * (hoop / ex.thinHoopStrain(pz[k]) - 1), hoopLame = 100 * (hoop / ex.hoopStrain(pz[k], rWall) - 1);
            t.add({p.id, p.what, fmt(2 * p.a / p.e, 3), fmt(p.E, 3), fmt(p.nu), fmt(ex.kortewegSpeed(), 5), fmt(c0, 5), fmt(c, 5), fmt(errK, 3),
                   fmt(errM, 3), fmt(errT, 3), p.nu > 0 ? fmt(errA, 3) : "(= thick)",
                   p.nu > 0 ? fmt(errC, 3) : "(= thick)", fmt(ex.rigidSpeed() / c, 4), fmt(joukowsky, 3), fmt(hoopThin, 3),
                   fmt(hoopLame, 3), fmt(sm["wall_time_s"].get<double>(), 3)});
            pipeResults_[p.id] = {fmt(errT, 3), fmt(errK, 3), fmt(errA, 3), fmt(errC, 3), fmt(c, 4), fmt(ex.rigidSpeed() / c, 4),
                                  fmt(ex.rigidSpeed() / c0, 4), fmt(joukowsky, 3), fmt(hoopThin, 3), fmt(hoopLame, 3),
                                  // the hoop strain of a surge that stops a flow of 1 m/s: rho c (1 m/s) times the strain per pascal
                                  fmt(100 * hoop / pz[k] * ex.joukowsky(c, 1.0), 3), fmt(ex.joukowsky(c, 1.0) / 1e6, 3)};
            if (p.id == "e1mm") summary["pipe_m_e1mm"] = fmt(errM, 3);
            if (p.what == "sweep" || p.what == "near rigid") {
                worst = std::max(worst, std::abs(errK));
                worstJ = std::max(worstJ, std::abs(joukowsky));
                slowest = std::max(slowest, ex.rigidSpeed() / c);
                const double beta = kKf * ex.D() / (p.E * p.e);
                speeds << fmt(beta, 6) << ',' << fmt(c / ex.rigidSpeed(), 8) << ',' << fmt(ex.kortewegSpeed() / ex.rigidSpeed(), 8) << '\n';
            }
        }
        t.write(out + "/pipe");
        writeFileAtomically(out + "/pipe_speed.csv", speeds.str());
        summary["pipe_rows"] = t.markdown();
        summary["pipe_worst"] = fmt(worst, 3);
        summary["pipe_worst_joukowsky"] = fmt(worstJ, 3);
        summary["pipe_slowest"] = fmt(slowest, 3);
    }

    // The pipe's x-t diagram: the three-times-slower thin pipe, the pressure on the axis every 5 cm (quick: 10 cm).
    const Pipe& pipeXtCase() const { return quick ? pipes.front() : pipes[4]; }  // K_f D/(E e) = 8
    json pipeXtScene() const {
        const Pipe& p = pipeXtCase();
        json j = pipeScene(p);
        json probes = json::array();
        for (double z : xtPoints()) probes.push_back({{"name", "z" + fmt(z)}, {"point", {0.5 * p.dr, z}}, {"quantity", {"p"}}});
        j["probes"] = probes;
        j["output"] = {{"probe_every", 4}};
        return j;
    }
    void writePipeXt() {
        const Pipe& p = pipeXtCase();
        const an::CompliantPipe ex = p.exact(kKf);
        writeXtCsv("pipe-xt", "z", "pipe_xt.csv");
        summary["pipe_xt_speed"] = fmt(ex.kortewegSpeed(), 4);
        // The peak leaves z = 0 at half the pulse and runs at Korteweg's speed
        pipeXtPath_ = {1e3 * 0.5 * p.pulse, 0.0, 1e3 / ex.kortewegSpeed()};
    }
    std::vector<double> pipeXtPath_;
    // Per pipe case, for the README: the error against the thick form, Korteweg's and the anchored thick form [%],
    // the speed, c_rigid/c computed and by the formula, Joukowsky's and the hoop strain's errors [%], and the strain [%]
    // and pressure [MPa] of a surge stopping 1 m/s.
    struct PipeResult { std::string thick, korteweg, anchored, closed, c, slowing, slowingFormula, joukowsky, hoopThin, hoopLame, strain1, surge1; };
    std::map<std::string, PipeResult> pipeResults_;

    // The added-mass test: a channel 0.2 m long (40 x 6 cells), water 10 mm,
    // walls 5 mm (M as K_f e/(a M) = 8), 20 steps of the pulse; the wall's
    // density sets rho_f/rho_s.
    const std::vector<std::string> addedStrategies = {"partitioned-fixed", "partitioned-aitken", "segregated", "coupled"};
    std::vector<std::string> liquids() const { return quick ? std::vector<std::string>{"incompressible"} : std::vector<std::string>{"incompressible", "water"}; }
    std::vector<double> ratios() const { return quick ? std::vector<double>{0.01, 10} : std::vector<double>{0.01, 0.1, 1, 10, 100}; }
    std::vector<double> steps() const { return quick ? std::vector<double>{1e-5} : std::vector<double>{1e-6, 1e-5, 1e-4}; }
    // The wall's slenderness: e/a other than 0.5 at the same compliance (M
    // scaled with e), incompressible liquid, dt = 1e-5 s.
    std::vector<double> slendernesses() const { return quick ? std::vector<double>{} : std::vector<double>{0.25, 1, 2}; }
    const std::vector<double> slenderRatios = {0.01, 1, 100};
    static std::string addedName(const std::string& liquid, double ratio, double h, const std::string& st, double eOverA = 0.5) {
        return "added-" + liquid + "-r" + fmt(ratio) + "-dt" + fmt(h) + "-" + st + (eOverA == 0.5 ? "" : "-e" + fmt(eOverA));
    }
    json addedScene(const std::string& liquid, double ratio, double h, const std::string& st, double eOverA = 0.5) const {
        // (cell-pressure at the interface: with traction balance the segregated
        // PISO diverged in the first step with the incompressible liquid)
        Channel c{"", "", 8, 8e-4, kRhoF / ratio, eOverA, 1, "cell-pressure"};
        json j = scene(c);
        // 2.5 mm rows: 4 across the water, e / 2.5 mm across the wall
        j["mesh"]["length"] = 0.2, j["mesh"]["nx"] = 40, j["mesh"]["ny"] = 4 + std::lround(eOverA * kA / 0.0025);
        j["regions"][0]["cells"]["box"] = {{0, 0}, {0.2, kA}};
        if (liquid == "incompressible")
            for (int r = 0; r < 2; ++r) j["regions"][r]["fluid"]["bulk_modulus"] = "incompressible";
        j["time"]["dt"] = h;
        j["time"]["end"] = 20 * h;
        j["probes"] = json::array({{{"name", "x1"}, {"point", {0.1, 0.001}}, {"quantity", {"p"}}}});
        j["solver"] = {{"strategy", st.rfind("partitioned", 0) == 0 ? "partitioned" : st}, {"allow_unconverged", true}};
        if (st == "partitioned-fixed") j["solver"]["aitken"] = false;
        if (st.rfind("partitioned", 0) == 0) j["solver"]["partitioned_max_iterations"] = 200;
        if (st == "segregated") j["piso"] = {{"outer", 200}, {"tolerance", 1e-8}};
        return j;
    }
    // A run's verdict: its mean iterations per step, "no convergence" or "diverged"
    std::string addedVerdict(const std::string& name, double& mean, bool& ok) const {
        const json sm = runner.summary(name);
        mean = NAN, ok = false;
        if (sm.value("verdict", "") == "failed" || !sm.contains("outer_iterations")) return "diverged";
        const json& o = sm["outer_iterations"];
        mean = o["mean"].get<double>();
        ok = o["unconverged"].get<long>() == 0;
        return ok ? fmt(mean, 3) : "no convergence (" + std::to_string(o["unconverged"].get<long>()) + "/20 steps)";
    }
    void writeAddedMass() {
        Table t({"liquid", "rho_f_over_rho_s", "dt_s", "fixed_iterations", "aitken_iterations", "segregated_loops", "lambda",
                 "relaxation_limit", "factor_predicted", "factor_measured", "coupled_ms", "fixed_ms", "aitken_ms", "segregated_ms"},
                {"liquid", "rho_f/rho_s", "dt [s]", "partitioned, fixed 0.5: iterations/step", "partitioned, Aitken: iterations/step",
                 "segregated PISO: loops/step", "interface operator's lambda", "fixed relaxation converges below",
                 "factor at 0.5: predicted", "measured", "coupled [ms/step]", "fixed [ms/step]", "Aitken [ms/step]",
                 "segregated [ms/step]"});
        std::ostringstream cost, region;
        cost << "liquid,ratio,dt_s,fixed,aitken\n";
        // The stability region: per setting and strategy (1 fixed, 2 Aitken, 3 segregated, 4 coupled) whether
        // every step converged, and its cost per step
        region << "liquid,ratio,dt_s,strategy,converged,ms_per_step\n";
        int fixedFail = 0, aitkenFail = 0, segFail = 0, total = 0;
        double fixedFirstFail = NAN;
        for (const auto& liquid : liquids())
            for (double h : steps())
                for (double ratio : ratios()) {
                    std::vector<std::string> row{liquid, fmt(ratio), fmt(h)};
                    std::vector<std::string> ms;
                    double means[4];
                    for (size_t k = 0; k < addedStrategies.size(); ++k) {
                        const std::string name = addedName(liquid, ratio, h, addedStrategies[k]);
                        bool ok;
                        const std::string v = addedVerdict(name, means[k], ok);
                        if (!ok) means[k] = NAN;  // the figure: no marker for a run with an unconverged step (its mean is the cap)
                        if (k < 3) row.push_back(v);
                        if (!ok) (k == 0 ? fixedFail : k == 1 ? aitkenFail : segFail) += 1;
                        if (k == 0 && !ok && liquid == "incompressible" && !(ratio >= fixedFirstFail)) fixedFirstFail = ratio;
                        ms.push_back(ok ? fmt(1e3 * runner.summary(name)["wall_time_s"].get<double>() / 20, 3) : "-");
                        region << liquid << ',' << fmt(ratio) << ',' << fmt(h) << ',' << k + 1 << ',' << (ok ? 1 : 0) << ','
                               << fmt(1e3 * runner.summary(name)["wall_time_s"].get<double>() / 20, 4) << '\n';
                    }
                    ++total;
                    // The fixed relaxation's interface operator (partitioned_step.hpp) on the run's
                    // last system (the first step's where it diverged there): its dominant eigenvalue,
                    // the limit it sets, and the factor per iteration at 0.5 it predicts against the
                    // one measured in that system's first step
                    const json pj = runner.summary(addedName(liquid, ratio, h, "partitioned-fixed"))["strategy"].value("partitioned", json::object());
                    auto num = [&](const char* k, int digits) {
                        return pj.contains(k) && pj[k].is_number() ? fmt(pj[k].get<double>(), digits) : std::string("-");
                    };
                    row.push_back(pj.contains("dominant_eigenvalue") ? fmt(pj["dominant_eigenvalue"][0].get<double>(), 4) : "-");
                    row.push_back(num("relaxation_limit", 3));
                    row.push_back(num("predicted_factor", 4));
                    row.push_back(num("measured_factor_first_step", 4));
                    row.push_back(ms[3]);
                    row.push_back(ms[0]);
                    row.push_back(ms[1]);
                    row.push_back(ms[2]);
                    t.add(row);
                    cost << liquid << ',' << fmt(ratio) << ',' << fmt(h) << ',' << (std::isfinite(means[0]) ? fmt(means[0], 4) : "nan") << ','
                         << (std::isfinite(means[1]) ? fmt(means[1], 4) : "nan") << '\n';
                }
        t.write(out + "/added_mass");
        // The slenderness rows (e/a = 0.5 from the table above)
        Table sl({"e_over_a", "rho_f_over_rho_s", "fixed_iterations", "aitken_iterations", "segregated_loops", "coupled_ms"},
                 {"e/a", "rho_f/rho_s", "partitioned, fixed 0.5", "partitioned, Aitken", "segregated PISO", "coupled [ms/step]"});
        std::vector<double> es = slendernesses();
        if (!es.empty()) es.insert(es.begin() + 1, 0.5);
        for (double e : es)
            for (double ratio : slenderRatios) {
                std::vector<std::string> row{fmt(e), fmt(ratio)};
                for (const auto& st : addedStrategies) {
                    const std::string name = addedName("incompressible", ratio, 1e-5, st, e);
                    double mean;
                    bool ok;
                    const std::string v = addedVerdict(name, mean, ok);
                    row.push_back(st == "coupled" ? fmt(1e3 * runner.summary(name)["wall_time_s"].get<double>() / 20, 3) : v);
                }
                sl.add(row);
            }
        if (!es.empty()) sl.write(out + "/added_mass_slenderness");
        summary["slender_rows"] = es.empty() ? std::string("(not in the quick study)") : sl.markdown();
        writeFileAtomically(out + "/added_mass_cost.csv", cost.str());
        writeFileAtomically(out + "/added_mass_region.csv", region.str());
        summary["added_rows"] = t.markdown();
        summary["added_settings"] = std::to_string(total);
        summary["added_fixed_fail"] = std::to_string(fixedFail);
        summary["added_aitken_fail"] = std::to_string(aitkenFail);
        summary["added_segregated_fail"] = std::to_string(segFail);
        summary["added_fixed_first_fail"] = std::isfinite(fixedFirstFail) ? fmt(fixedFirstFail) : "none";
    }

    // A case's README value: err_ and its id with '-' and '.' as '_'
    static std::string key(std::string id) {
        for (char& ch : id)
            if (ch == '-' || ch == '.') ch = '_';
        return "err_" + id;
    }

    void writeFigures() const {
        for (const char* term : {"png", "svg"}) {
            gnuplot("studies/plot_waves.gp", {{"what", "speed"}, {"data", out + "/channel_speed.csv"},
                                              {"out", out + "/fig_channel_speed." + term}, {"term", term}});
            gnuplot("studies/plot_waves.gp", {{"what", "xt"}, {"data", out + "/channel_xt.csv"}, {"out", out + "/fig_channel_xt." + term},
                                              {"term", term}, {"t0", fmt(xtPath_[0], 8)}, {"x0", fmt(xtPath_[1], 8)},
                                              {"slope", fmt(xtPath_[2], 8)}});
            gnuplot("studies/plot_waves.gp", {{"what", "pipespeed"}, {"data", out + "/pipe_speed.csv"},
                                              {"out", out + "/fig_pipe_speed." + term}, {"term", term}});
            gnuplot("studies/plot_waves.gp", {{"what", "pipext"}, {"data", out + "/pipe_xt.csv"}, {"out", out + "/fig_pipe_xt." + term},
                                              {"term", term}, {"t0", fmt(pipeXtPath_[0], 8)}, {"x0", fmt(pipeXtPath_[1], 8)},
                                              {"slope", fmt(pipeXtPath_[2], 8)}});
            gnuplot("studies/plot_waves.gp", {{"what", "signals"}, {"data", out + "/channel_signals.csv"},
                                              {"out", out + "/fig_channel_signals." + term}, {"term", term}});
            // (the quick study has one time step and one liquid: too few for these two figures' curves and panels)
            if (quick) continue;
            gnuplot("studies/plot_waves.gp", {{"what", "added"}, {"data", out + "/added_mass_cost.csv"},
                                              {"out", out + "/fig_added_mass." + term}, {"term", term}});
            gnuplot("studies/plot_waves.gp", {{"what", "region"}, {"data", out + "/added_mass_region.csv"},
                                              {"out", out + "/fig_added_mass_region." + term}, {"term", term}});
        }
    }

    void writeReadme() {
        std::map<std::string, std::string> v = summary;
        v["version"] = unifsiVersion();
        // The sweep's rows are in the table; the README names the other cases' errors
        if (quick) {
            for (const char* k : {"b8-pulse0.4", "b8-pulse0.2", "b8-heavy", "b8-thick", "b8-thick-cell-pressure", "b8-fine", "b8-cell-pressure"})
                v[key(k)] = "-";
            v[key("b8")] = v[key("q-b8")];
            for (const char* k : {"q-b8", "q-b3", "q-b0.001"}) v.erase(key(k));
        } else {
            for (const char* k : {"b0.001", "b0.1", "b1", "b3"}) v.erase(key(k));
        }
        // The pipe cases the README names (quick: none of them ran)
        auto pipe = [&](const char* id) {
            const auto it = pipeResults_.find(id);
            return it == pipeResults_.end() ? PipeResult{"-", "-", "-", "-", "-", "-", "-", "-", "-", "-", "-", "-"} : it->second;
        };
        if (!v.count("pipe_m_e1mm")) v["pipe_m_e1mm"] = "-";
        v["pipe_b8_fine"] = pipe("b8-fine").thick, v["pipe_k_b8_fine"] = pipe("b8-fine").korteweg;
        v["pipe_k_b8_nu0_3"] = pipe("b8-nu0.3").korteweg, v["pipe_a_b8_nu0_3"] = pipe("b8-nu0.3").anchored,
        v["pipe_z_b8_nu0_3"] = pipe("b8-nu0.3").closed;
        v["pipe_e1mm"] = pipe("e1mm").thick, v["pipe_k_e1mm"] = pipe("e1mm").korteweg;
        v["pipe_e2_5mm"] = pipe("e2.5mm").thick, v["pipe_k_e2_5mm"] = pipe("e2.5mm").korteweg;
        for (const char* id : {"pvc", "artery"}) {
            const PipeResult r = pipe(id);
            const std::string k = id;
            v["pipe_" + k] = r.thick, v["pipe_a_" + k] = r.anchored, v["pipe_z_" + k] = r.closed, v["pipe_c_" + k] = r.c, v["pipe_s_" + k] = r.slowing,
            v["pipe_sf_" + k] = r.slowingFormula;
        }
        v["pipe_k_artery"] = pipe("artery").korteweg;
        v["pipe_strain1_pvc"] = pipe("pvc").strain1, v["pipe_surge1_pvc"] = pipe("pvc").surge1;
        writeFileAtomically(out + "/README.md", fillTemplate("studies/templates/waves.md", v));
        if (quick) return;
        writeIndex(out, "reports", "waves", "make study-waves",
                   {{"channel.md", "a pressure pulse in water between elastic walls: the computed speed against the long-wave formula across the wall's compliance, and where the formula stops holding (also .csv, .tex)"},
                    {"fig_channel_speed.png", "c/c_water against the wall's compliance K_f e/(a M): computed and the formula (data channel_speed.csv)"},
                    {"fig_channel_signals.png", "the pulse on the centreline at x = 0.4 and 1.0 m, walls three times slower and nearly rigid (data channel_signals.csv)"},
                    {"fig_channel_xt.png", "x-t diagram of the centreline pressure in the three-times-slower channel, the long-wave path drawn on it (data channel_xt.csv)"},
                    {"pipe.md", "water hammer in an elastic pipe (axisymmetric): the speed against Korteweg's formula and the thick-wall form, Joukowsky's relation, the hoop strain, and the paper's PVC-pipe and artery claims (also .csv, .tex)"},
                    {"fig_pipe_speed.png", "c/c_rigid against K_f D/(E e) in the thin-walled pipe: computed and Korteweg's formula (data pipe_speed.csv)"},
                    {"fig_pipe_xt.png", "z-t diagram of the pressure on the pipe's axis, the surge three times slower, with Korteweg's slope drawn on it (data pipe_xt.csv)"},
                    {"added_mass.md", "the added-mass test: the partitioned coupling (fixed and Aitken relaxation) against the unified strategies over density ratio, time step and compressibility (also .csv, .tex)"},
                    {"added_mass_slenderness.md", "the added-mass test over the wall's slenderness e/a at one compliance (also .csv, .tex)"},
                    {"fig_added_mass_region.png", "the stability region of each strategy over density ratio x time step (filled: every step converged; open: not), incompressible liquid and water, and the cost per step (data added_mass_region.csv)"},
                    {"fig_added_mass.png", "the partitioned coupling's iterations per step against the density ratio (data added_mass_cost.csv)"},
                    {"README.md", "what the compliant channel and the added-mass test show, with numbers"}});
    }
};

}  // namespace

int main(int argc, char** argv) { return studyMain<WavesStudy>(argc, argv, "study_waves", usage, "reports/waves"); }
