// study_waves: pressure waves in compliant conduits (issue 21).  So far the
// planar channel with elastic walls: the speed of a long pressure pulse in
// water between walls whose outer faces are held, against the long-wave
// formula 1/c^2 = rho_f (1/K_f + e/(a M)) (analytic/compliant_channel.hpp),
// across a sweep of wall compliance that slows the wave from 1x to 3x, and
// where the formula stops holding: a shorter pulse (the liquid's transverse
// inertia: dispersion), a heavy wall and a thick wall (wall inertia).
// And the added-mass test of the paper's robustness claim: on a short channel,
// the conventional partitioned (Dirichlet-Neumann) coupling on the same
// discrete equations, with fixed and Aitken relaxation, against the unified
// strategies, over the density ratio, the time step and the liquid's
// compressibility.
#include "compliant_channel.hpp"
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
Writes channel.csv/.md/.tex, added_mass.csv/.md/.tex, added_mass_slenderness.csv/.md/.tex, fig_channel_speed, fig_channel_signals, fig_channel_xt
and fig_added_mass (.png, .svg), their data (channel_speed.csv, channel_signals.csv, channel_xt.csv,
added_mass_cost.csv),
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

constexpr double kA = 0.01, kRhoF = 1000, kKf = 2.2e9, kNu = 0.3, kX1 = 0.4, kX2 = 1.0, kLength = 1.5, kInlet = 0.05;
constexpr double kDt = 1.6875e-6;  // water Courant number 0.5 on 5 mm cells

class WavesStudy {
public:
    WavesStudy(std::string out, bool quick) : out(std::move(out)), quick(quick), runner(this->out + "/runs") {
        const std::string tb = "traction-balance";
        if (quick) {
            cases = {{"q-b0.001", "near rigid", 1e-3, 8e-4, 1000, 0.5, 0, tb}, {"q-b3", "sweep", 3, 8e-4, 1000, 0.5, 0, tb},
                     {"q-b8", "sweep", 8, 8e-4, 1000, 0.5, 0, tb}};
            return;
        }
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
        writeAddedMass();
        writeFigures();
        writeReadme();
    }

private:
    const std::string out;
    const bool quick;
    Runner runner;
    std::vector<Channel> cases;
    std::map<std::string, std::string> summary;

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
    // channel_xt.csv: p(x, t) on the grid of probes, one block per time (gnuplot's image), and the peak's path at the
    // formula's speed: through the rigid inlet at the water's speed, then at c.
    void writeXt() {
        const Channel c = xtCase();
        const an::CompliantChannel ex = exact(c);
        const Series s = runner.probes("channel-xt");
        std::ostringstream o;
        o << "t_ms,x_m,p_kpa\n";
        for (size_t i = 0; i < s.t.size(); ++i) {
            for (double x : xtPoints()) o << fmt(1e3 * s.t[i], 6) << ',' << fmt(x) << ',' << fmt(s.column("x" + fmt(x) + "_p")[i] / 1e3, 5) << '\n';
            o << '\n';
        }
        writeFileAtomically(out + "/channel_xt.csv", o.str());
        summary["xt_speed"] = fmt(ex.speed(), 4);
        xtPath_ = {1e3 * (0.5 * c.pulse + kInlet / ex.liquidSpeed()), kInlet, 1e3 / ex.speed()};
    }
    std::vector<double> xtPath_;  // t0 [ms] at x0 [m], dt/dx [ms/m] of the peak at the formula's speed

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
        Table t({"liquid", "rho_f_over_rho_s", "dt_s", "fixed_iterations", "aitken_iterations", "segregated_loops", "coupled_ms",
                 "fixed_ms", "aitken_ms", "segregated_ms"},
                {"liquid", "rho_f/rho_s", "dt [s]", "partitioned, fixed 0.5: iterations/step", "partitioned, Aitken: iterations/step",
                 "segregated PISO: loops/step", "coupled [ms/step]", "fixed [ms/step]", "Aitken [ms/step]", "segregated [ms/step]"});
        std::ostringstream cost;
        cost << "liquid,ratio,dt_s,fixed,aitken\n";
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
                        if (k < 3) row.push_back(v);
                        if (!ok) (k == 0 ? fixedFail : k == 1 ? aitkenFail : segFail) += 1;
                        if (k == 0 && !ok && liquid == "incompressible" && !(ratio >= fixedFirstFail)) fixedFirstFail = ratio;
                        ms.push_back(ok ? fmt(1e3 * runner.summary(name)["wall_time_s"].get<double>() / 20, 3) : "-");
                    }
                    ++total;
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
            gnuplot("studies/plot_waves.gp", {{"what", "signals"}, {"data", out + "/channel_signals.csv"},
                                              {"out", out + "/fig_channel_signals." + term}, {"term", term}});
            gnuplot("studies/plot_waves.gp", {{"what", "added"}, {"data", out + "/added_mass_cost.csv"},
                                              {"out", out + "/fig_added_mass." + term}, {"term", term}});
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
        writeFileAtomically(out + "/README.md", fillTemplate("studies/templates/waves.md", v));
        if (quick) return;
        writeIndex("reports", "waves", "make study-waves",
                   {{"channel.md", "a pressure pulse in water between elastic walls: the computed speed against the long-wave formula across the wall's compliance, and where the formula stops holding (also .csv, .tex)"},
                    {"fig_channel_speed.png", "c/c_water against the wall's compliance K_f e/(a M): computed and the formula (data channel_speed.csv)"},
                    {"fig_channel_signals.png", "the pulse on the centreline at x = 0.4 and 1.0 m, walls three times slower and nearly rigid (data channel_signals.csv)"},
                    {"fig_channel_xt.png", "x-t diagram of the centreline pressure in the three-times-slower channel, the long-wave path drawn on it (data channel_xt.csv)"},
                    {"added_mass.md", "the added-mass test: the partitioned coupling (fixed and Aitken relaxation) against the unified strategies over density ratio, time step and compressibility (also .csv, .tex)"},
                    {"added_mass_slenderness.md", "the added-mass test over the wall's slenderness e/a at one compliance (also .csv, .tex)"},
                    {"fig_added_mass.png", "the partitioned coupling's iterations per step against the density ratio (data added_mass_cost.csv)"},
                    {"README.md", "what the compliant channel and the added-mass test show, with numbers"}});
    }
};

}  // namespace

int main(int argc, char** argv) { return studyMain<WavesStudy>(argc, argv, "study_waves", usage, "reports/waves"); }
