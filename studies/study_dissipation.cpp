// study_dissipation: the paper's Figures 4-7 -- the numerical dissipation of
// the velocity-pressure formulation, Euler against BDF2 and against smaller
// time steps -- with the loss of each run beside the paper's and beside the
// time-scheme theory (analytic/time_schemes).
//
// The 20x5 beam, 40x10, plane strain, the paper's normal-momentum pressure
// condition.  Figure 4 compares the formulations at the paper's settings
// (2 PISO correctors, 4 outer loops).  Figures 5-7 use the coupled strategy:
// the answer the PISO loops converge to, which is what the paper's losses
// correspond to (Euler 1e-4 s, 30 s: converged loops 15.2%, paper 14.7%, 4
// loops 35.1%; solver/README.md and the closing note of issue 3), and the
// only way to afford 3e7 steps; the 1e-5 and 1e-6 s runs take the steps
// between records at once (solver.propagate).
#include "io/signal.hpp"
#include "study.hpp"
#include <algorithm>
#include "time_schemes.hpp"
#include <cmath>
#include <cstring>
#include <iostream>

using namespace unifsi;
using namespace unifsi::study;
namespace an = unifsi::analytic;

namespace {

// The pressure closures of the runs: the paper's normal momentum (nm),
// traction balance (tb), the energy-stable cell pressure (cp).
const char* const kClosures[] = {"nm", "tb", "cp"};
std::string closureName(const std::string& id) {
    return id == "nm" ? "normal-momentum" : id == "tb" ? "traction-balance" : "cell-pressure";
}


const char* usage = R"(study_dissipation - the paper's Figures 4-7 (numerical dissipation)

Usage: study_dissipation [--out DIR] [--quick] [--jobs N]
  --out DIR   where to write (default reports/dissipation)
  --quick     a short, coarse version (for the tests): 20x5 cells, runs of 0.7-1.5 s
  --jobs N    N runs at a time, each in its own process (default 1)
Writes dissipation.csv/.md, fig4_formulations, fig5_euler_bdf2, fig6_time_step,
fig7_euler1e-5_bdf2 (.png, .svg and the .csv data), README.md, and the runs under
DIR/runs/; regenerates reports/index.md.  Runs whose scene and program version
are unchanged are not rerun.
)";

struct Case {
    std::string name, scheme, strategy;
    double dt, end;
    int probeEvery;
    bool propagate;
};

// The loss of one run over [0, T]: the paper's measure (the last peak below
// the first), that of the amplitude above the mean, and the theory's.
struct Loss {
    double T = 0, peakLoss = NAN, amplitudeLoss = NAN, predicted = NAN, frequency = NAN;
    Envelope env;
};

Loss lossOf(const Series& s, double T, an::SchemeKind kind, double dt) {
    const TipSignal tip = tipSignal(s.t, s.column("tip_y"), T + 1e-9);
    Loss l;
    l.env = tip.env;
    l.frequency = tip.stats.frequency;
    if (l.env.peak.size() < 2) return l;
    l.T = tip.peakSpan();
    l.peakLoss = tip.peakLoss();
    l.amplitudeLoss = tip.amplitudeLoss();
    // The fundamental's own damping by the scheme over the same span.
    l.predicted = 100 * an::stepResponsePeakLoss(kind, 2 * M_PI * tip.stats.frequency, dt, l.T);
    return l;
}

// One row of the table: a run's loss over a span.
struct Row {
    std::string run, scheme, strategy;
    double dt, T;
    Loss loss;
    double paper, wall;
    long steps;
    std::string diverged;  // the reason, if the run stopped early
};

std::string num(double x, int d) { return std::isfinite(x) ? fmt(x, d) : std::string(); }

// The study: plan the runs, run (or reuse) them, then the curves, the table
// (its prose in studies/templates/dissipation.md and
// dissipation_differences.md) and the figures.
class DissipationStudy {
public:
    DissipationStudy(std::string out, bool quick)
        : out(std::move(out)), quick(quick), runner(this->out + "/runs"), T30(quick ? 1.0 : 30), T100(quick ? 1.5 : 100),
          T4(quick ? 0.7 : 3) {}

    void run(int jobs) {
        runner.runAll(plan(), jobs);
        writeCurves();
        measure();
        writeTable();
        writeFigures();
    }

private:
    const std::string out;
    const bool quick;
    Runner runner;
    const double T30, T100, T4;  // the spans: the paper's 30 s and 100 s, Figure 4's 3 s
    json base;                   // the beam of every run
    std::vector<Row> rows;

    std::vector<Run> plan() {
        base = loadJson("studies/scenes/beam20x5.json");
        base["mesh"]["nx"] = quick ? 20 : 40;
        base["mesh"]["ny"] = quick ? 5 : 10;
        json vp = base;
        vp["formulation"] = "velocity-pressure";
        vp["pressure_bc"] = "normal-momentum";

        std::vector<Run> runs;
        // Figure 4: the two formulations at the paper's settings: the segregated
        // loops (displacement to solver.tolerance 1e-6; the paper's 2x4 PISO).
        json df4 = base;
        df4["time"]["end"] = T4;
        df4["solver"] = solverOf("segregated");
        runs.push_back({"fig4-displacement", df4});
        json vp4 = vp;
        vp4["time"]["end"] = T4;
        vp4["piso"] = {{"correctors", 2}, {"outer", 4}};
        vp4["solver"] = solverOf("segregated");
        runs.push_back({"fig4-vp-4loops", vp4});
        // Figures 5-7: converged (coupled) velocity-pressure runs, with the
        // paper's normal-momentum pressure condition (nm), with traction
        // balance (tb), and with the energy-stable cell-pressure closure (cp).
        std::vector<Case> cases;
        for (const char* bc : kClosures) {
            const std::string b = bc;
            cases.push_back({b + "-euler-1e-4", "euler", "coupled", 1e-4, b == "nm" ? T100 : T30, 10, false});
            cases.push_back({b + "-bdf2-1e-4", "bdf2", "coupled", 1e-4, T30, 10, false});
            cases.push_back({b + "-euler-1e-5", "euler", "coupled", 1e-5, T30, 100, true});
            cases.push_back({b + "-euler-1e-6", "euler", "coupled", 1e-6, T30, 1000, true});
        }
        for (const Case& c : cases) {
            json j = vp;
            j["pressure_bc"] = closureName(c.name.substr(0, 2));
            j["time"] = {{"scheme", c.scheme}, {"dt", c.dt}, {"end", c.end}};
            j["solver"] = solverOf(c.strategy);
            if (c.propagate) j["solver"]["propagate"] = true;
            j["output"] = {{"probe_every", c.probeEvery}};
            runs.push_back({c.name, j});
        }
        return runs;
    }

    bool diverged(const std::string& n) const { return runner.summary(n).contains("diverged"); }

    // The tip (or its envelope) of some runs up to T, as one CSV for a figure.
    // A run that diverged has no envelope to draw (its growth swamps the
    // others); the tables report it.
    void tipCsv(const std::vector<std::string>& names, const std::string& file, bool envelopes, double T) const {
        std::ostringstream o;
        o.precision(10);
        o << "run,t_s," << (envelopes ? "peak_m" : "tip_m") << "\n";
        for (const auto& n : names) {
            if (envelopes && diverged(n)) continue;
            Series s = runner.probes(n);
            const std::vector<double>& tip = s.column("tip_y");
            if (envelopes) {
                SignalStats st = analyseSignal(s.t, tip);
                Envelope e = envelope(s.t, tip, st.mean);
                // A run that diverged is drawn until its envelope has grown by half.
                for (size_t i = 0; i < e.t.size() && e.peak[i] < 1.5 * e.peak.front(); ++i)
                    if (e.t[i] <= T + 1e-9) o << n << ',' << e.t[i] << ',' << e.peak[i] << '\n';
            } else {
                for (size_t i = 0; i < s.t.size(); ++i)
                    if (s.t[i] <= T + 1e-9) o << n << ',' << s.t[i] << ',' << tip[i] << '\n';
            }
        }
        writeFileAtomically(out + "/" + file + ".csv", o.str());
    }

    void writeCurves() const {
        tipCsv({"fig4-displacement", "fig4-vp-4loops", "nm-euler-1e-4"}, "fig4_formulations", false, T4);
        tipCsv({"nm-euler-1e-4", "nm-bdf2-1e-4", "tb-euler-1e-4", "tb-bdf2-1e-4"}, "fig5_euler_bdf2", true, T100);
        tipCsv({"nm-euler-1e-4", "nm-euler-1e-5", "nm-euler-1e-6", "tb-euler-1e-4", "tb-euler-1e-5", "tb-euler-1e-6",
                "cp-euler-1e-4", "cp-euler-1e-5", "cp-euler-1e-6"},
               "fig6_time_step", true, T30);
        tipCsv({"nm-euler-1e-5", "nm-bdf2-1e-4", "tb-euler-1e-5", "tb-bdf2-1e-4"}, "fig7_euler1e-5_bdf2", true, T30);
    }

    void addRow(const std::string& run, const std::string& scheme, const std::string& strategy, double dt, double T,
                an::SchemeKind kind, double paper) {
        json sum = runner.summary(run);
        rows.push_back({run, scheme, strategy, dt, T, lossOf(runner.probes(run), T, kind, dt), paper,
                        sum["wall_time_s"].get<double>(), sum["steps"].get<long>(),
                        sum.contains("diverged") ? sum["diverged"].get<std::string>() : std::string()});
        Row& r = rows.back();
        if (!r.diverged.empty()) r.loss.peakLoss = r.loss.amplitudeLoss = NAN;  // growth, not loss
    }

    // The losses of the table's rows, beside the paper's (14.7% and 33.3%).
    void measure() {
        const auto E = an::SchemeKind::velocityPressureEuler, B = an::SchemeKind::velocityPressureBDF2;
        addRow("fig4-vp-4loops", "euler", "segregated (4 outer loops)", 1e-4, T4, E, NAN);
        for (const char* bc : kClosures) {
            const std::string b = bc;
            const bool nm = b == "nm";
            addRow(b + "-euler-1e-4", "euler", "coupled", 1e-4, T30, E, nm ? 14.7 : NAN);
            if (nm) addRow(b + "-euler-1e-4", "euler", "coupled", 1e-4, T100, E, 33.3);
            addRow(b + "-bdf2-1e-4", "bdf2", "coupled", 1e-4, T30, B, NAN);
            addRow(b + "-euler-1e-5", "euler", "coupled (propagated)", 1e-5, T30, E, NAN);
            addRow(b + "-euler-1e-6", "euler", "coupled (propagated)", 1e-6, T30, E, NAN);
        }
        for (const Row& r : rows)
            if (!std::isfinite(r.loss.peakLoss) && r.diverged.empty())
                throw std::runtime_error("run " + r.run + ": fewer than two peaks, no envelope loss");
    }

    const Row& rowOf(const std::string& run, double T) const {
        for (const Row& r : rows)
            if (r.run == run && std::abs(r.T - T) < 1e-9) return r;
        throw std::runtime_error("no row " + run);
    }

    // The paper's comparisons, in loss points over 30 s.
    std::string comparisons() const {
        std::ostringstream md;
        struct Cmp { const char* label; const char* a; const char* b; const char* paper; };
        for (const Cmp& c : {Cmp{"Euler 1e-4 → 1e-5 s", "euler-1e-4", "euler-1e-5", "~7.5"},
                             Cmp{"Euler 1e-5 → 1e-6 s", "euler-1e-5", "euler-1e-6", "0.62"},
                             Cmp{"Euler 1e-5 minus BDF2 1e-4", "euler-1e-5", "bdf2-1e-4", "1.2"}}) {
            md << "| " << c.label;
            for (const char* bc : kClosures) {
                const Row& a = rowOf(bc + std::string("-") + c.a, T30);
                const Row& b = rowOf(bc + std::string("-") + c.b, T30);
                md << " | " << (a.diverged.empty() && b.diverged.empty() ? num(a.loss.peakLoss - b.loss.peakLoss, 3) : "diverged")
                   << " | " << num(a.loss.predicted - b.loss.predicted, 3);
            }
            md << " | " << c.paper << " |\n";
        }
        return md.str();
    }

    // Where ours and the paper's differ, with this run's numbers.
    std::string differences() const {
        const Row &e4 = rowOf("nm-euler-1e-4", T30), &e4l = rowOf("nm-euler-1e-4", T100), &b4 = rowOf("nm-bdf2-1e-4", T30),
                  &e5 = rowOf("nm-euler-1e-5", T30), &tb5 = rowOf("tb-euler-1e-5", T30), &tb6 = rowOf("tb-euler-1e-6", T30),
                  &tbb = rowOf("tb-bdf2-1e-4", T30), &nm6 = rowOf("nm-euler-1e-6", T30), &f4 = rowOf("fig4-vp-4loops", T4),
                  &cp6 = rowOf("cp-euler-1e-6", T30), &cp5 = rowOf("cp-euler-1e-5", T30);
        const std::map<std::string, std::string> v = {
            {"e4_loss", num(e4.loss.peakLoss, 3)}, {"e4l_loss", num(e4l.loss.peakLoss, 3)},
            {"e4_theory", num(e4.loss.predicted, 3)}, {"e4l_theory", num(e4l.loss.predicted, 3)},
            {"f4_loss", num(f4.loss.peakLoss, 3)}, {"f4_span", num(f4.loss.T, 2)}, {"f4_theory", num(f4.loss.predicted, 3)},
            {"b4_loss", num(b4.loss.peakLoss, 3)}, {"tbb_loss", num(tbb.loss.peakLoss, 3)}, {"b4_theory", num(b4.loss.predicted, 2)},
            {"e5_loss", num(e5.loss.peakLoss, 3)}, {"tb5_loss", num(tb5.loss.peakLoss, 3)}, {"e5_theory", num(e5.loss.predicted, 3)},
            {"tb6_loss", num(tb6.loss.peakLoss, 3)}, {"tb6_theory", num(tb6.loss.predicted, 3)},
            {"fall_4_5", num(e4.loss.peakLoss - e5.loss.peakLoss, 3)}, {"fall_4_5_theory", num(e4.loss.predicted - e5.loss.predicted, 3)},
            {"fall_5_6", num(tb5.loss.peakLoss - tb6.loss.peakLoss, 3)}, {"fall_5_6_theory", num(tb5.loss.predicted - tb6.loss.predicted, 3)},
            {"nm6", nm6.diverged.empty()
                        ? std::string("- The normal-momentum run at dt = 1e-6 s ran to the end here.\n")
                        : "- **The normal-momentum condition diverges at dt = 1e-6 s** (" + nm6.diverged +
                              "): its step map has a growing mode there (spectral radius 1.0000518 per step on 40x10, "
                              "solver/README.md); traction balance runs the " + std::to_string(tb6.steps) + " steps in " +
                              num(tb6.wall, 3) + " s.\n"},
            {"cp6", cp6.diverged.empty()
                        ? "- **The cell-pressure closure runs every step bounded** (no growing mode at any dt: solver/README.md): "
                          "Euler at dt = 1e-6 s over " + fmt(T30) + " s (" + std::to_string(cp6.steps) + " steps) loses " +
                              num(cp6.loss.peakLoss, 3) + "% (theory " + num(cp6.loss.predicted, 3) + "%), at 1e-5 s " +
                              num(cp5.loss.peakLoss, 3) + "%: from 1e-5 to 1e-6 s the loss falls by " +
                              num(cp5.loss.peakLoss - cp6.loss.peakLoss, 3) + " points, against the paper's 0.62.\n"
                        : "- **The cell-pressure run at dt = 1e-6 s diverged** (" + cp6.diverged + "): against its spectrum.\n"}};
        return fillTemplate("studies/templates/dissipation_differences.md", v);
    }

    void writeTable() const {
        std::ostringstream csv, md;
        csv << "run,formulation,scheme,strategy,dt_s,span_s,frequency_hz,loss_pct,amplitude_loss_pct,predicted_loss_pct,"
               "paper_loss_pct,steps,wall_s,diverged\n";
        for (const Row& r : rows) {
            const std::string div = r.diverged.empty() ? "" : "diverged at step " + std::to_string(r.steps);
            csv << r.run << ",velocity-pressure," << r.scheme << ',' << r.strategy << ',' << fmt(r.dt) << ','
                << num(r.loss.T, 6) << ',' << num(r.loss.frequency, 6) << ',' << num(r.loss.peakLoss, 5) << ','
                << num(r.loss.amplitudeLoss, 5) << ',' << num(r.loss.predicted, 5) << ',' << num(r.paper, 4) << ','
                << r.steps << ',' << fmt(r.wall, 4) << ',' << div << '\n';
            md << "| " << r.run << " | " << r.scheme << " | " << fmt(r.dt) << " | " << r.strategy << " | "
               << num(r.loss.T, 4) << " | " << num(r.loss.frequency, 4) << " | "
               << (r.diverged.empty() ? num(r.loss.peakLoss, 3) : "**" + div + "**") << " | "
               << num(r.loss.amplitudeLoss, 3) << " | " << num(r.loss.predicted, 3) << " | " << num(r.paper, 4) << " | "
               << r.steps << " | " << fmt(r.wall, 3) << " |\n";
        }
        writeFileAtomically(out + "/dissipation.csv", csv.str());
        writeFileAtomically(out + "/dissipation.md",
                            fillTemplate("studies/templates/dissipation.md",
                                         {{"mesh", std::to_string(base["mesh"]["nx"].get<int>()) + "x" +
                                                       std::to_string(base["mesh"]["ny"].get<int>())},
                                          {"rows", md.str()},
                                          {"span", fmt(T30)},
                                          {"comparisons", comparisons()},
                                          {"differences", differences()}}));
    }

    // The runs of a figure that can be drawn, and those that diverged.
    std::pair<std::string, std::string> alive(const std::string& names) const {
        std::istringstream in(names);
        std::string n, shown, dead;
        while (in >> n) {
            const bool d = diverged(n);
            std::string& list = d ? dead : shown;
            list += (list.empty() ? "" : d ? ", " : " ") + n;
        }
        return {shown, dead};
    }

    // A run's legend text: what it is, not its folder's name ("nm-euler-1e-4":
    // "normal momentum, Euler, dt 1e-4 s": the velocity-pressure formulation's
    // pressure condition, scheme and step); as one word,
    // spaces as underscores (plot_runs.gp's labels).
    static std::string legendOf(const std::string& run, bool fig4 = false) {
        std::string t;
        if (run == "fig4-displacement") t = "displacement, segregated";
        else if (fig4) t = "velocity-pressure, coupled (the converged equations)";
        else if (run == "fig4-vp-4loops") t = "velocity-pressure, the paper's 2x4 loops";
        else {
            const std::string b = run.substr(0, 2), rest = run.substr(3), scheme = rest.substr(0, rest.find('-')),
                              dt = rest.substr(rest.find('-') + 1);
            t = std::string(b == "nm" ? "normal momentum" : b == "tb" ? "traction balance" : "cell pressure") + ", " +
                (scheme == "euler" ? "Euler" : "BDF2") + ", dt " + dt + " s";
        }
        std::replace(t.begin(), t.end(), ' ', '_');
        return t;
    }

    // Figures (gnuplot; a missing gnuplot is reported, not fatal), and the index.
    void writeFigures() const {
        struct Fig { std::string file, title, ylabel, runs; double tmax; std::string style; };
        const std::vector<Fig> figs = {
            {"fig4_formulations", "Fig. 4: end displacement, displacement vs velocity-pressure formulation (Euler, dt = 1e-4 s)",
             "end displacement D_y [m]", "fig4-displacement fig4-vp-4loops nm-euler-1e-4", T4, "lines"},
            {"fig5_euler_bdf2", "Fig. 5: envelope of the end displacement, Euler vs BDF2 (dt = 1e-4 s; velocity-pressure, coupled)",
             "envelope (peak per period) [m]", "nm-euler-1e-4 nm-bdf2-1e-4 tb-euler-1e-4 tb-bdf2-1e-4", T100, "lines"},
            {"fig6_time_step", "Fig. 6: envelope, Euler at dt = 1e-4, 1e-5, 1e-6 s (velocity-pressure, coupled)", "envelope (peak per period) [m]",
             "nm-euler-1e-4 nm-euler-1e-5 nm-euler-1e-6 tb-euler-1e-4 tb-euler-1e-5 tb-euler-1e-6 cp-euler-1e-4 cp-euler-1e-5 cp-euler-1e-6",
             T30, "lines"},
            {"fig7_euler1e-5_bdf2", "Fig. 7: envelope, Euler at dt = 1e-5 s vs BDF2 at dt = 1e-4 s (velocity-pressure, coupled)",
             "envelope (peak per period) [m]", "nm-euler-1e-5 nm-bdf2-1e-4 tb-euler-1e-5 tb-bdf2-1e-4", T30, "lines"},
        };
        for (const auto& f : figs) {
            const auto [shown, dead] = alive(f.runs);
            std::string deadText;
            {
                std::istringstream in(dead);
                for (std::string n; std::getline(in, n, ',');) {
                    n.erase(0, n.find_first_not_of(' '));
                    std::string l = legendOf(n);
                    std::replace(l.begin(), l.end(), '_', ' ');
                    deadText += (deadText.empty() ? "" : "; ") + l;
                }
            }
            const std::string title = f.title + (dead.empty() ? "" : "\n(diverged, not drawn: " + deadText + ")");
            std::string labels;
            {
                std::istringstream in(shown);
                for (std::string n; in >> n;) labels += (labels.empty() ? "" : " ") + legendOf(n, f.file == "fig4_formulations");
            }
            for (const char* term : {"png", "svg"})
                gnuplot("studies/plot_runs.gp", {{"data", out + "/" + f.file + ".csv"}, {"out", out + "/" + f.file + "." + term},
                                                 {"term", term}, {"title", title}, {"ylabel", f.ylabel},
                                                 {"runs", shown}, {"labels", labels}, {"tmax", fmt(f.tmax)}, {"style", f.style}});
        }
        if (quick) return;
        writeIndex(out, "reports", "dissipation", "make study-dissipation",
                   {{"dissipation.md", "envelope loss of each run, ours vs the paper's vs the time-scheme theory, with wall times"},
                    {"dissipation.csv", "the same as CSV"},
                    {"fig4_formulations.png", "Fig. 4: end displacement, displacement vs velocity-pressure formulation"},
                    {"fig5_euler_bdf2.png", "Fig. 5: envelope, Euler (to 100 s) vs BDF2 (30 s), dt = 1e-4 s"},
                    {"fig6_time_step.png", "Fig. 6: envelope, Euler at dt = 1e-4, 1e-5, 1e-6 s"},
                    {"fig7_euler1e-5_bdf2.png", "Fig. 7: envelope, Euler 1e-5 s vs BDF2 1e-4 s"}});
    }
};

}  // namespace

int main(int argc, char** argv) { return studyMain<DissipationStudy>(argc, argv, "study_dissipation", usage, "reports/dissipation"); }
