// Exercise 04: time integration and numerical damping -- the loss per period
// of Euler and BDF2 in both formulations, measured on the beam's step
// response and predicted from the schemes' amplification factors
// (analytic/time_schemes), and the paper's 14.7% over 30 s.
#include "exercise.hpp"
#include "io/signal.hpp"
#include "time_schemes.hpp"
#include <cmath>

using namespace unifsi;
using namespace unifsi::exercise;
namespace an = unifsi::analytic;

namespace {
const char* usage = R"(exercise-04 - numerical damping: Euler and BDF2, measured against their amplification factors

Usage: build/exercises/04-damping [--out DIR] [--quick] [--answers] [--set key=value ...] [--scene FILE]
  (make exercise-04 [SET='key=value ...'] [SCENE=my.json] [ANSWERS=1])

Runs the beam's step response (studies/exercises/04-damping/beam.json, or --scene) in the displacement and
the velocity-pressure formulations with Euler and BDF2 at dt = 5e-4, 1e-3 and 2e-3 s for 3 s (--quick: 1e-3
and 2e-3 s), and the paper's case (velocity-pressure, Euler, dt = 1e-4 s, 30 s; not with --quick).
Writes into DIR (default reports/exercises/04-damping): damping.md and .csv (loss per period, measured and
predicted), fig_damping.png (loss per period against omega dt), and with --answers the
key answers.md.  --set applies to every run, after the exercise's settings.
)";

struct Case {
    std::string formulation, scheme;
    double dt, end;
    an::SchemeKind kind() const {
        const bool vp = formulation == "velocity-pressure";
        return scheme == "euler" ? (vp ? an::SchemeKind::velocityPressureEuler : an::SchemeKind::displacementEuler)
                                 : (vp ? an::SchemeKind::velocityPressureBDF2 : an::SchemeKind::displacementBDF2);
    }
    std::string name() const {
        char b[96];
        std::snprintf(b, sizeof b, "%s-%s-dt%g-%gs", formulation == "displacement" ? "disp" : "vp", scheme.c_str(), dt, end);
        return b;
    }
};

// The measured loss of amplitude per period: the envelope's peaks above the
// mean from the second on (the first still carries the faster-damped higher
// modes), as a geometric mean over the span.
struct Measured {
    double frequency = NAN, perPeriod = NAN, peakLoss = NAN, span = 0;
    int peaks = 0;
};
Measured measure(const study::Series& s) {
    const std::vector<double>& y = s.column("tip_y");
    const SignalStats st = analyseSignal(s.t, y);
    const Envelope e = envelope(s.t, y, st.mean);
    Measured m;
    m.frequency = st.frequency;
    m.peaks = static_cast<int>(e.peak.size());
    if (e.peak.size() < 3) return m;
    const double a1 = e.peak[1] - st.mean, an = e.peak.back() - st.mean;
    m.span = e.t.back() - e.t[1];
    m.perPeriod = 1 - std::pow(an / a1, 1.0 / (m.span * st.frequency));
    m.peakLoss = 1 - e.peak.back() / e.peak.front();
    return m;
}
}  // namespace

int main(int argc, char** argv) {
    return mainOf(argc, argv, "exercise-04", usage, "reports/exercises/04-damping", [](const Args& a) {
        const json base = baseScene(a, "studies/exercises/04-damping/beam.json");
        std::vector<Case> cases;
        const std::vector<double> dts = a.quick ? std::vector<double>{1e-3, 2e-3} : std::vector<double>{5e-4, 1e-3, 2e-3};
        for (const char* f : {"displacement", "velocity-pressure"})
            for (const char* sch : {"euler", "bdf2"})
                for (double dt : dts) cases.push_back({f, sch, dt, 3.0});
        if (!a.quick) cases.push_back({"velocity-pressure", "euler", 1e-4, 30.0});  // the paper's Figure 5 run
        std::vector<Run> runs;
        for (const Case& c : cases) {
            json j = base;
            j["formulation"] = c.formulation;
            if (c.formulation == "velocity-pressure") j["pressure_bc"] = "normal-momentum";  // the paper's
            j["time"] = {{"scheme", c.scheme}, {"dt", c.dt}, {"end", c.end}};
            j["output"] = {{"probe_every", c.dt < 5e-4 ? 10 : 1}};
            runs.push_back(run(a, c.name(), j));
        }
        Runner runner = runAll(a, runs);
        // What each run really was (a student's --set may have changed it).
        for (size_t k = 0; k < cases.size(); ++k) {
            const json& t = runs[k].scene["time"];
            cases[k].dt = t["dt"].get<double>(), cases[k].end = t["end"].get<double>(), cases[k].scheme = t["scheme"].get<std::string>();
            cases[k].formulation = runs[k].scene["formulation"].get<std::string>();
        }
        std::ostringstream csv, md, pts;
        csv << "formulation,scheme,dt_s,frequency_hz,omega_dt,steps_per_period,measured_loss_per_period_pct,"
               "predicted_loss_per_period_pct,difference_points\n";
        md << "# Exercise 04: numerical damping per period\n\nThe beam's step response (the end shear applied at t = 0 and "
              "held), " << base["mesh"]["nx"].get<int>() << "x" << base["mesh"]["ny"].get<int>() << " cells, coupled strategy. "
              "Measured: the loss of the oscillation's amplitude per period, from the second peak of the end deflection to "
              "the last. Predicted: 1 - |lambda|^(T/dt), lambda the scheme's amplification factor at omega dt "
              "(analytic/time_schemes), omega the run's own frequency.\n\n"
           << "| formulation | scheme | dt [s] | f [Hz] | omega dt | steps per period | measured loss/period [%] | "
              "predicted [%] | difference [points] |\n|---|---|---|---|---|---|---|---|---|\n";
        pts << "# kind omega_dt measured_pct predicted_pct\n";
        double worst = 0, bdf2Noise = 0;
        std::string paper;
        for (size_t k = 0; k < cases.size(); ++k) {
            const Case& c = cases[k];
            const Measured m = measure(runner.probes(runs[k].name));
            const double w = 2 * M_PI * m.frequency * c.dt;
            const double predicted = 1 - std::pow(an::schemeProperties(c.kind(), w).amplitudePerStep, 1 / (m.frequency * c.dt));
            if (c.end > 10) {  // the paper's run: its own measure, the peak loss over 30 s
                const double theory = an::stepResponsePeakLoss(c.kind(), 2 * M_PI * m.frequency, c.dt, m.span);
                paper = "| paper's run: velocity-pressure, Euler, dt = 1e-4 s, peak loss over " + fmt(m.span, 3) + " s | " +
                        fmt(100 * m.peakLoss, 3) + "% | " + fmt(100 * theory, 3) + "% | 14.7% |";
                md << "\nThe paper's run (velocity-pressure, Euler, dt = 1e-4 s, " << fmt(c.end, 3) << " s): the last peak " << fmt(100 * m.peakLoss, 3)
                   << "% below the first (the paper's measure; its Figure 5: 14.7%), the theory " << fmt(100 * theory, 3) << "%.\n";
                continue;
            }
            worst = std::max(worst, std::abs(100 * (m.perPeriod - predicted)));
            if (c.scheme == "bdf2") bdf2Noise = std::max(bdf2Noise, std::abs(100 * m.perPeriod));
            csv << c.formulation << ',' << c.scheme << ',' << c.dt << ',' << fmt(m.frequency, 6) << ',' << fmt(w, 4) << ','
                << fmt(1 / (m.frequency * c.dt), 4) << ',' << fmt(100 * m.perPeriod, 4) << ',' << fmt(100 * predicted, 4) << ','
                << fmt(100 * (m.perPeriod - predicted), 3) << '\n';
            md << "| " << c.formulation << " | " << c.scheme << " | " << c.dt << " | " << fmt(m.frequency, 4) << " | " << fmt(w, 3)
               << " | " << fmt(1 / (m.frequency * c.dt), 4) << " | " << fmt(100 * m.perPeriod, 3) << " | " << fmt(100 * predicted, 3)
               << " | " << fmt(100 * (m.perPeriod - predicted), 2) << " |\n";
            pts << (c.formulation == "displacement" ? "d" : "v") << c.scheme << ' ' << w << ' ' << 100 * m.perPeriod << ' '
                << 100 * predicted << '\n';
        }
        writeTable(a, "damping", csv, md);
        // The theory's curves, loss per period against omega dt.
        std::ostringstream curves;
        curves << "# omega_dt disp_euler disp_bdf2 vp_euler vp_bdf2 (loss per period, %)\n";
        for (double w = 0.002; w <= 0.1; w *= 1.1) {
            curves << w;
            for (an::SchemeKind kind : {an::SchemeKind::displacementEuler, an::SchemeKind::displacementBDF2,
                                        an::SchemeKind::velocityPressureEuler, an::SchemeKind::velocityPressureBDF2})
                curves << ' ' << 100 * (1 - std::pow(an::schemeProperties(kind, w).amplitudePerStep, 2 * M_PI / w));
            curves << '\n';
        }
        writeFileAtomically(a.out + "/theory.dat", curves.str());
        writeFileAtomically(a.out + "/measured.dat", pts.str());
        drawFigure(a, "04-damping", "fig_damping", {{"theory", a.out + "/theory.dat"}, {"measured", a.out + "/measured.dat"}});
        const double w3 = 2 * M_PI * 3.3 * 1e-3;
        auto perPeriod = [](an::SchemeKind kind, double w) { return 1 - std::pow(an::schemeProperties(kind, w).amplitudePerStep, 2 * M_PI / w); };
        std::ostringstream k;
        k << "# Exercise 04: answer key\n\nGenerated by `make exercise-04 ANSWERS=1` (unifsi " << unifsiVersion()
          << ") from the runs in this folder; nothing here is typed by hand. The table is `damping.md`.\n\n"
          << "**Central numbers.**\n\n| quantity | measured | amplification theory | paper |\n|---|---|---|---|\n";
        for (size_t i = 0; i < cases.size(); ++i)
            if (cases[i].end < 10 && cases[i].dt == 1e-3) {
                const Measured m = measure(runner.probes(runs[i].name));
                const double w = 2 * M_PI * m.frequency * cases[i].dt;
                k << "| " << cases[i].formulation << ", " << cases[i].scheme << ", dt = 1e-3 s: loss per period | "
                  << fmt(100 * m.perPeriod, 3) << "% | "
                  << fmt(100 * (1 - std::pow(an::schemeProperties(cases[i].kind(), w).amplitudePerStep, 1 / (m.frequency * cases[i].dt))), 3)
                  << "% | |\n";
            }
        if (!paper.empty()) k << paper << "\n";
        k << "\nLargest difference between measured and predicted loss per period over all runs: " << fmt(worst, 2) << " points.\n\n"
          << "**Predict before you run.** At dt = 1e-3 s and f = 3.3 Hz, omega dt = " << fmt(w3, 3) << " (" << fmt(2 * M_PI / w3, 3)
          << " steps per period). Backward Euler's |lambda| = 1/sqrt(1 + (omega dt)^2) per step loses about pi omega dt = "
          << fmt(100 * M_PI * w3, 3) << "% per period; the exact factors give, per period: displacement Euler "
          << fmt(100 * perPeriod(an::SchemeKind::displacementEuler, w3), 3) << "%, displacement BDF2 "
          << fmt(100 * perPeriod(an::SchemeKind::displacementBDF2, w3), 3) << "%, velocity-pressure Euler "
          << fmt(100 * perPeriod(an::SchemeKind::velocityPressureEuler, w3), 3) << "%, velocity-pressure BDF2 "
          << fmt(100 * perPeriod(an::SchemeKind::velocityPressureBDF2, w3), 3) << "%. Halving dt halves Euler's loss per "
             "period (first order) and divides BDF2's by about 8 (its (omega dt)^3).\n\n"
          << "**BDF2's measured loss** (" << fmt(bdf2Noise, 2) << "% per period at most, against a theory of a few 1e-5 to 1e-2%) is not "
             "damping: the envelope's peaks also carry the higher modes, which BDF2 hardly damps either, and their beating "
             "moves the peaks by a fraction of a percent. Below that level the measurement cannot resolve a loss: BDF2's "
             "damping of the fundamental is below it.\n\n"
          << "**Why the measurement starts at the second peak.** The step response also excites the higher modes; Euler damps "
             "them much faster than the fundamental (its damping grows with omega dt), so the first peak still carries them.\n";
        writeAnswers(a, k.str());
    });
}
