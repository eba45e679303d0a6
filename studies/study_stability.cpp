// study_stability: where each formulation, time scheme and solution setting is
// stable.  Two kinds of evidence:
//   - the spectral radius of the coupled step's map (CoupledStep::stepMatrix):
//     the growth per step of the least damped mode of the discretisation as it
//     is solved when the loops converge -- sweeps of the Courant number (down
//     to dt = 1e-7 s), Poisson's ratio, cell aspect ratio, slenderness L/h and
//     Young's modulus (at a fixed Courant number: a scaling check);
//   - time runs of the step-loaded 20x5 beam, coupled and segregated (the
//     segregated velocity-pressure loops at several PISO corrector / outer-loop
//     settings): bounded or not, growth or decay per period of the tip's
//     oscillation, outer-loop convergence; very long runs (1e6 steps: drift of
//     the mean, growth) and a tiny dt (1e-7 s: round-off).
// All on small meshes (a dense eigen-decomposition per case).  The README's
// prose is studies/templates/stability.md.
#include "beam.hpp"
#include "formulations/displacement_solver.hpp"
#include "run/run.hpp"
#include "io/signal.hpp"
#include "study.hpp"
#include "time_schemes.hpp"
#include "formulations/velocity_pressure_solver.hpp"
#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstring>
#include <iostream>
#include <set>

using namespace unifsi;
using namespace unifsi::study;
namespace an = unifsi::analytic;

namespace {

const char* usage = R"(study_stability - stability map: step-map spectra and time runs

Usage: study_stability [--out DIR] [--quick] [--jobs N]
  --out DIR   where to write (default reports/stability)
  --quick     fewer values and shorter runs (for the tests)
  --jobs N    time runs N at a time, each in its own process (default 1)
Writes stability.csv/.md (spectral radii), runs.csv (time runs), map.csv and
fig_stability_map (.png, .svg), README.md; the runs under DIR/runs/;
regenerates reports/index.md.
)";

struct Variant {
    std::string id, formulation, pressureBC;
};
const std::vector<Variant> variants = {{"displacement", "displacement", ""},
                                       {"vp-traction-balance", "velocity-pressure", "traction-balance"},
                                       {"vp-normal-momentum", "velocity-pressure", "normal-momentum"},
                                       {"vp-cell-pressure", "velocity-pressure", "cell-pressure"}};
// Stable: a spectral radius of at most this (issue 19's bound; the
// eigensolver's round-off on these meshes is ~1e-14).
constexpr double kStableRadius = 1 + 1e-10;

// The dilatational (fastest) wave speed, plane strain: sqrt((lambda + 2mu)/rho).
double waveSpeed(double E, double nu, double rho) {
    nu = std::min(nu, 0.49999);
    return std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / rho);
}

// The step map's eigenvalue r of largest modulus, read back as the frequency
// omega of the semi-discrete mode it comes from, through the scheme's own
// single-oscillator relation (time_schemes: dU/dt = -omega^2 D with Eq. 8, or
// d2D/dt2 = -omega^2 D): a growing mode with a complex omega (Im omega > 0) is
// one of the spatial operator, not of the time scheme.
std::complex<double> operatorFrequency(std::complex<double> r, double dt, bool vp, bool bdf2) {
    const std::complex<double> one(1.0, 0.0);
    std::complex<double> w2;
    if (vp) w2 = bdf2 ? -2.0 * (r - one) * (r - one) * (1.5 * r - 0.5) / (dt * dt * r * r * (r + one))
                      : -2.0 * (r - one) * (r - one) / (dt * dt * r * (r + one));
    else {
        const std::complex<double> d = bdf2 ? (1.5 * r * r - 2.0 * r + 0.5) / (r * r * dt) : (r - one) / (r * dt);
        w2 = -d * d;
    }
    std::complex<double> w = std::sqrt(w2);
    return w.real() < 0 ? -w : w;
}

// The spectral radius of the step map after the start-up steps, or NaN with
// the reason when the scene is refused or the system cannot be built; `top`
// is the eigenvalue of largest modulus.
double spectralRadius(const json& j, std::string& why, std::complex<double>& top) {
    try {
        Scene s = parseScene(j);
        const Mesh mesh = buildMesh(s.mesh);
        auto form = makeFormulation(s, mesh);
        for (int i = 0; i < 3; ++i) form->advance();
        const CoupledStep* c = nullptr;
        c = form->coupledStep();
        if (!c) throw std::runtime_error("no coupled step");
        Eigen::EigenSolver<Eigen::MatrixXd> es(c->stepMatrix(), false);
        Eigen::Index k = 0;
        const double radius = es.eigenvalues().cwiseAbs().maxCoeff(&k);
        top = es.eigenvalues()[k];
        return radius;
    } catch (const std::exception& e) {
        why = e.what();
        for (char& ch : why)
            if (ch == ',' || ch == '\n' || ch == '|') ch = ';';
        return NAN;
    }
}

// A beam of length L and height h, nx x ny cells, the end shear of the 20x5 beam.
json beamScene(const json& base, double L, double h, int nx, int ny) {
    json j = base;
    j["mesh"]["length"] = L;
    j["mesh"]["height"] = h;
    j["mesh"]["origin"] = {0, -h / 2};
    j["mesh"]["nx"] = nx;
    j["mesh"]["ny"] = ny;
    j["probes"] = {{{"name", "tip"}, {"point", {L, 0}}}};
    return j;
}

// What a time run shows: the tip deflection's oscillation about its mean.
struct RunStats {
    bool bounded = false;
    double growthPerPeriod = NAN;  // fraction, from the peaks after the first
    double frequency = NAN;
    int peaks = 0;
    double meanDrift = NAN;        // (mean of the last 10 periods - first 10) / overall mean
    std::string note;
};

// Amplitude of each peak above the mean, fitted as exp(rate t): growth per
// period = exp(rate / f) - 1.  Bounded: the run ended and the tip stayed within
// `limit`.
RunStats statsOf(const Series& s, const json& summary, double limit, bool longRun) {
    RunStats r;
    const std::vector<double>& y = s.column("tip_y");
    double maxAbs = 0;
    for (double v : y) maxAbs = std::max(maxAbs, std::abs(v));
    if (summary.contains("diverged")) r.note = "diverged: " + summary["diverged"].get<std::string>();
    r.bounded = !summary.contains("diverged") && maxAbs <= limit;
    if (!summary.contains("diverged") && maxAbs > limit) r.note = "tip beyond " + fmt(limit, 3) + " m";
    if (y.size() < 8) return r;
    const TipSignal tip = tipSignal(s.t, y);
    const SignalStats& st = tip.stats;
    r.frequency = st.frequency;
    r.peaks = static_cast<int>(tip.env.peak.size());
    r.growthPerPeriod = tip.growthPerPeriod();
    if (longRun && std::isfinite(st.frequency) && st.periods >= 30) {
        const double P = 1 / st.frequency;
        auto windowMean = [&](double t0, double t1) {
            std::vector<double> tt, yy;
            for (size_t i = 0; i < s.t.size(); ++i)
                if (s.t[i] >= t0 && s.t[i] <= t1) tt.push_back(s.t[i]), yy.push_back(y[i]);
            return analyseSignal(tt, yy).mean;
        };
        const double first = windowMean(s.t.front(), s.t.front() + 10.5 * P);
        const double last = windowMean(s.t.back() - 10.5 * P, s.t.back());
        r.meanDrift = (last - first) / st.mean;
    }
    return r;
}

// The step map's growing pair omega, and the dt below which a scheme no
// longer covers it: where its damping per step at Re omega equals the mode's
// growth |Im omega| dt (the damping grows faster with dt); NaN if no crossing.
double growthThreshold(std::complex<double> w, an::SchemeKind kind) {
    auto f = [&](double dt) { return (1 - an::schemeProperties(kind, w.real() * dt).amplitudePerStep) - std::abs(w.imag()) * dt; };
    double lo = 1e-10, hi = 1 / w.real();  // up to omega dt = 1
    if (f(lo) > 0 || f(hi) < 0) return NAN;
    for (int i = 0; i < 100; ++i) {
        const double mid = std::sqrt(lo * hi);
        (f(mid) < 0 ? lo : hi) = mid;
    }
    return std::sqrt(lo * hi);
}

// A number that may be missing: blank in the tables.
std::string num(double x, int digits) { return std::isfinite(x) ? fmt(x, digits) : ""; }

// A table of which only the CSV or only the Markdown is written (the
// stability tables' two forms carry different columns): one name list.
Table oneForm(std::vector<std::string> names) { return Table(names, names); }

// One spectral case: a beam (L x h, nx x ny cells) of modulus E and ratio nu at
// step dt, the point `value` of sweep `sweep`.
struct Case {
    std::string sweep;
    double value, E, nu, dt, L, h;
    int nx, ny;
};
// Its spectrum for one variant and scheme: the radius (NaN: refused) and, for
// a growing mode, its operator frequency.
struct Spec {
    std::string sweep, variant, scheme;
    double value, dt, radius;
    std::complex<double> w;
};
// A solution setting of the time runs (correctors x outer loops for PISO).
struct Setting {
    std::string id, strategy;
    int correctors, outer;
    double tolerance;
};
const std::vector<Setting> settings = {{"coupled", "coupled", 0, 0, 0},
                                       {"piso-1x1", "segregated", 1, 1, 0},
                                       {"piso-2x4", "segregated", 2, 4, 0},
                                       {"piso-2x20", "segregated", 2, 20, 0}};
// One time run; label: its row of the map (empty: not on the map).
struct TimeCase {
    std::string name, group, label;
    double courant, dt, nu;
    json scene;
    double limit;  // bounded: the tip within this [m]
    bool longRun;  // the mean's drift measured
};
// What the README reads back from a time run.
struct RunRow {
    std::string name, group;
    bool bounded, grows;
    double growth, drift, residual, divergedAt;
};

// The sweeps other than the Courant number's (run in time with the segregated loops only).
bool isOtherSweep(const std::string& sweep) {
    return sweep == "poisson" || sweep == "aspect_ratio" || sweep == "slenderness" || sweep == "young_at_courant_1";
}

// The study: its spectral and time cases, and one function per output.
class StabilityStudy {
public:
    StabilityStudy(std::string outDir, bool quick)
        : out(std::move(outDir)), quick(quick), base(baseScene()), E(base["material"]["E"].get<double>()),
          rho(base["material"]["rho"].get<double>()), L0(base["mesh"]["length"].get<double>()),
          h0(base["mesh"]["height"].get<double>()), dx(L0 / 20), c0(waveSpeed(E, 0.3, rho)),
          maxAnalytic(2 * analytic::cantileverEndDeflection(1e6, L0, h0, E, 0.3)),  // step load: twice the static
          Tsim(quick ? 0.05 : 1.5),                                                  // five periods of the fundamental
          runner(out + "/runs") {}

    void run(int jobs) {
        cases = spectralCases();
        tcases = timeCases();
        std::vector<Run> runs;
        for (const TimeCase& t : tcases) runs.push_back({t.name, t.scene});
        runner.runAll(runs, jobs);  // first: with --emit-jobs the study ends here
        spectra();
        analyseRuns();
        if (!quick) tiny = tinyStepTable();
        writeTables();
        // The README and the figure only of the full study (the quick one lacks their cases).
        if (!quick) {
            writeFileAtomically(out + "/README.md", readme());
            figureAndIndex();
        }
        std::fprintf(stderr, "study_stability: wrote %s/stability.md\n", out.c_str());
    }

private:
    const std::string out;
    const bool quick;
    const json base;  // the 20x5 beam on 20x5 cells, coupled
    const double E, rho, L0, h0, dx, c0, maxAnalytic, Tsim;
    Runner runner;
    std::vector<Case> cases;
    std::vector<Spec> specs;
    std::vector<TimeCase> tcases;
    std::map<std::string, RunRow> rrows;
    std::map<std::string, double> tipFinal;
    Table specCsv = oneForm({"sweep", "value", "formulation", "pressure_bc", "scheme", "dt_s", "courant", "nx", "ny", "spectral_radius",
                             "growth_per_1000_steps", "stable", "omega_re_rad_s", "omega_im_rad_s", "note"});
    Table specMd = oneForm({"sweep", "value", "formulation", "scheme", "cells", "dt [s]", "Courant", "spectral radius - 1", "stable",
                            "growing mode: omega [rad/s]"});
    Table runCsv = oneForm({"run", "group", "courant", "dt_s", "nu", "steps", "bounded", "growth_per_period", "frequency_hz", "peaks",
                            "mean_drift", "outer_mean", "outer_max", "outer_worst_residual", "outer_unconverged", "wall_s", "tip_final_m",
                            "note"});
    Table runMd = oneForm({"run", "Courant", "dt [s]", "steps", "bounded", "growth per period %", "f [Hz]", "outer loops (mean/max)",
                           "worst residual", "wall [s]", "note"});
    // map.csv: one row per (setting, Courant number) for the figure.
    Table mapCsv = oneForm({"row", "label", "courant", "state", "growth_per_period"});
    std::map<std::string, int> rowIndex;
    std::map<std::string, std::map<double, int>> cells;  // label -> Courant -> state (1 stable, 0 growing, -1 refused)
    std::vector<std::string> labels;                     // in the order of first appearance
    std::string tiny;                                    // the dt = 1e-7 s table (full study only)

    static json baseScene() {
        json j = loadJson("studies/scenes/beam20x5.json");
        j["mesh"]["nx"] = 20;
        j["mesh"]["ny"] = 5;
        j["solver"] = {{"strategy", "coupled"}};
        return j;
    }

    void mapRow(const std::string& label, double courant, int state, double growth) {
        if (!rowIndex.count(label)) rowIndex[label] = static_cast<int>(rowIndex.size()), labels.push_back(label);
        cells[label][courant] = state;
        mapCsv.add({std::to_string(rowIndex[label]), label, fmt(courant, 4), std::to_string(state), num(growth, 4)});
    }

    // The spectral sweeps: Courant number (and dt = 1e-7 s), Poisson's ratio,
    // aspect ratio, slenderness and Young's modulus at Courant number 1.
    std::vector<Case> spectralCases() const {
        std::vector<Case> cs;
        const std::vector<double> courants = quick ? std::vector<double>{0.1, 10} : std::vector<double>{1e-4, 0.01, 0.1, 1, 10, 100};
        for (double C : courants) cs.push_back({"courant", C, E, 0.3, C * dx / c0, L0, h0, 20, 5});
        if (!quick) cs.push_back({"courant", 1e-7 * c0 / dx, E, 0.3, 1e-7, L0, h0, 20, 5});  // dt = 1e-7 s: round-off
        const std::vector<double> nus = quick ? std::vector<double>{0.3, 0.5} : std::vector<double>{0, 0.3, 0.49, 0.499, 0.4999, 0.5};
        for (double nu : nus) cs.push_back({"poisson", nu, E, nu, 1e-4, L0, h0, 20, 5});
        // Cell aspect ratio dx/dy on the 20x5 beam: (nx, ny) with 4 ny / nx = a.
        const std::vector<std::tuple<double, int, int>> aspects =
            quick ? std::vector<std::tuple<double, int, int>>{{10, 4, 10}}
                  : std::vector<std::tuple<double, int, int>>{{1, 20, 5}, {2, 20, 10}, {5, 8, 10}, {10, 4, 10}, {20, 4, 20}, {50, 4, 50}};
        for (auto [a, nx, ny] : aspects) cs.push_back({"aspect_ratio", a, E, 0.3, 1e-4, L0, h0, nx, ny});
        // Slenderness L/h with h = 5 m, 2 cells across, square cells up to 60 along.
        const std::vector<double> slender = quick ? std::vector<double>{10} : std::vector<double>{2, 5, 10, 20, 50, 100};
        for (double sl : slender) {
            const int nx = std::min(static_cast<int>(2 * sl), 60);
            cs.push_back({"slenderness", sl, E, 0.3, 1e-4, sl * h0, h0, nx, 2});
        }
        const std::vector<double> Es = quick ? std::vector<double>{1e6, 1e9} : std::vector<double>{1e3, 1e6, 1e9, 1e12};
        for (double e : Es) cs.push_back({"young_at_courant_1", e, e, 0.3, dx / waveSpeed(e, 0.3, rho), L0, h0, 20, 5});
        return cs;
    }

    // Every case x variant x scheme: its radius into stability.csv/.md, the
    // Courant sweep's into the map.
    void spectra() {
        int done = 0;
        const int total = static_cast<int>(cases.size() * variants.size() * 2);
        constexpr double kBeam20x5Hz = 3.32;  // the 20x5 beam's fundamental (the paper's Table 2), for growth per period
        const double period = 1 / kBeam20x5Hz;
        for (const Case& c : cases)
            for (const Variant& v : variants)
                for (const char* scheme : {"euler", "bdf2"}) {
                    std::fprintf(stderr, "[spectrum %d/%d] %s %g, %s, %s\n", ++done, total, c.sweep.c_str(), c.value, v.id.c_str(), scheme);
                    json j = beamScene(base, c.L, c.h, c.nx, c.ny);
                    j["formulation"] = v.formulation;
                    if (!v.pressureBC.empty()) j["pressure_bc"] = v.pressureBC;
                    j["material"]["E"] = c.E;
                    j["material"]["nu"] = c.nu;
                    j["time"] = {{"scheme", scheme}, {"dt", c.dt}, {"end", 10 * c.dt}};
                    std::string why;
                    std::complex<double> top;
                    const double r = spectralRadius(j, why, top);
                    // The growing mode's operator frequency (the cause: complex omega).
                    std::complex<double> w(NAN, NAN);
                    if (std::isfinite(r) && r > kStableRadius)
                        w = operatorFrequency(top, c.dt, v.formulation == "velocity-pressure", std::string(scheme) == "bdf2");
                    const double courant = c.dt * waveSpeed(c.E, c.nu, rho) / std::min(c.L / c.nx, c.h / c.ny);
                    const bool known = std::isfinite(r), stable = known && r <= kStableRadius;
                    specCsv.add({c.sweep, fmt(c.value, 6), v.formulation, v.pressureBC, scheme, fmt(c.dt, 6), fmt(courant, 4),
                                 std::to_string(c.nx), std::to_string(c.ny), num(r, 15), known ? fmt(std::pow(r, 1000.0), 6) : "",
                                 known ? (stable ? "yes" : "no") : "", num(w.real(), 6), num(w.imag(), 4), why});
                    specMd.add({c.sweep, fmt(c.value, 4), v.id, scheme, std::to_string(c.nx) + "x" + std::to_string(c.ny), fmt(c.dt, 3),
                                fmt(courant, 3), known ? fmt(r - 1, 3) : "refused: " + why, known ? (stable ? "yes" : "**no**") : "",
                                std::isfinite(w.real()) ? fmt(w.real(), 5) + (w.imag() < 0 ? " - " : " + ") + fmt(std::abs(w.imag()), 3) + "i"
                                                        : ""});
                    specs.push_back({c.sweep, v.id, scheme, c.value, c.dt, r, w});
                    if (c.sweep == "courant")
                        mapRow(v.id + " " + scheme + " (coupled)", courant, known ? (stable ? 1 : 0) : -1,
                               known ? std::pow(r, period / c.dt) - 1 : NAN);
                }
    }

    json timeScene(const Variant& v, const char* scheme, double dt, double end, double nu) const {
        json j = base;
        j["formulation"] = v.formulation;
        if (!v.pressureBC.empty()) j["pressure_bc"] = v.pressureBC;
        j["material"]["nu"] = nu;
        j["time"] = {{"scheme", scheme}, {"dt", dt}, {"end", end}};
        return j;
    }

    // The time runs: the Courant sweep per setting, the other sweeps with the
    // segregated loops, nu = 0.5, 1e6 steps and dt = 1e-7 s.
    std::vector<TimeCase> timeCases() const {
        std::vector<TimeCase> tc;
        const std::vector<double> runCourants = quick ? std::vector<double>{10} : std::vector<double>{0.01, 0.1, 1, 10, 100};
        for (double C : runCourants) {
            const double dt = C * dx / c0;
            const long steps = std::max(200L, static_cast<long>(std::ceil(Tsim / dt)));
            const int every = static_cast<int>(std::max(1L, steps / 20000));
            for (const Variant& v : variants)
                for (const Setting& st : settings) {
                    if (v.formulation == "displacement" && st.strategy == "segregated" && st.id != "piso-2x4") continue;
                    if (v.formulation == "velocity-pressure" && st.id != "coupled" && st.id != "piso-2x4" && C == 0.01) continue;
                    for (const char* scheme : {"euler", "bdf2"}) {
                        json j = timeScene(v, scheme, dt, steps * dt, 0.3);
                        j["solver"] = solverOf(st.strategy);
                        j["output"] = {{"probe_every", every}};
                        std::string sid = st.id;
                        if (st.strategy == "segregated") {
                            if (v.formulation == "velocity-pressure") {
                                j["piso"] = {{"correctors", st.correctors}, {"outer", st.outer}};
                            } else {
                                sid = "loops-1e-6";  // the displacement loops: to solver.tolerance 1e-6
                            }
                        }
                        const std::string label = v.id + " " + scheme + " (" + sid + ")";
                        tc.push_back({v.id + "-" + sid + "-" + scheme + "-courant" + fmt(C, 3), "courant", label, C, dt, 0.3, j, 3 * maxAnalytic, false});
                    }
                }
        }
        // The other sweeps in time, with the segregated loops (the coupled
        // equations are covered by the spectra): the paper's 2x4 PISO loops and
        // the displacement loops to 1e-6, dt = 1e-4 s.
        if (!quick)
            for (const Case& c : cases) {
                if (!isOtherSweep(c.sweep)) continue;
                for (const Variant& v : variants)
                    for (const Setting& st : settings)
                        for (const char* scheme : {"euler", "bdf2"}) {
                            if (st.strategy != "segregated") continue;
                            if (v.formulation == "displacement" && st.id != "piso-2x4") continue;  // one setting: its loops to 1e-6
                            if (v.formulation == "displacement" && c.nu >= 0.5) continue;  // refused (the spectra say so)
                            if (c.sweep == "poisson" && c.nu >= 0.5) continue;             // the nu = 0.5 runs below
                            json j = beamScene(base, c.L, c.h, c.nx, c.ny);
                            j["formulation"] = v.formulation;
                            if (!v.pressureBC.empty()) j["pressure_bc"] = v.pressureBC;
                            j["material"]["nu"] = c.nu;
                            j["material"]["E"] = c.E;
                            // The load scaled with the modulus: the same deflection, so that the
                            // run is the same problem in other units (a scaling check).
                            const double tau = 1e6 * c.E / E;
                            j["boundaries"]["right"]["traction"] = {0, tau};
                            j["solver"] = solverOf("segregated");
                            if (v.formulation == "velocity-pressure") j["piso"] = {{"correctors", st.correctors}, {"outer", st.outer}};
                            // 1.5 s of the beam (at Courant number 1 for the modulus sweep: the same number of steps, 1.5 s scaled)
                            const double end = c.sweep == "young_at_courant_1" ? std::ceil(Tsim / (dx / c0)) * c.dt : Tsim;
                            j["time"] = {{"scheme", scheme}, {"dt", c.dt}, {"end", end}};
                            j["output"] = {{"probe_every", std::max(1, static_cast<int>(std::lround(end / c.dt / 20000)))}};
                            const double lim = 6 * analytic::cantileverEndDeflection(tau, c.L, c.h, c.E, std::min(c.nu, 0.4999));
                            const std::string sid = v.formulation == "displacement" ? "loops-1e-6" : st.id;
                            tc.push_back({v.id + "-" + sid + "-" + scheme + "-" + c.sweep + "-" + fmt(c.value, 4), c.sweep, "",
                                          c.dt * c0 / std::min(c.L / c.nx, c.h / c.ny), c.dt, c.nu, j, lim, false});
                        }
            }
        // Incompressible (nu = 0.5): the velocity-pressure formulation with
        // traction balance only (the scene reader refuses normal momentum there:
        // every pressure condition would be of Neumann type, the level free).
        for (const Variant& v : variants) {
            if (v.formulation != "velocity-pressure" || v.pressureBC == "normal-momentum") continue;
            for (const char* strategy : {"coupled", "segregated"})
                for (const char* scheme : {"euler", "bdf2"}) {
                    json j = timeScene(v, scheme, 1e-4, quick ? 0.02 : Tsim, 0.5);
                    j["solver"] = solverOf(strategy);
                    tc.push_back({v.id + "-" + strategy + "-" + scheme + "-nu0.5", "poisson_0.5", "", 1e-4 * c0 / dx, 1e-4, 0.5, j,
                                  3 * maxAnalytic, false});
                }
        }
        // Very long runs: 1e6 steps at dt = 1e-4 s (100 s, ~330 periods), coupled,
        // the steps between records taken at once (solver.propagate).
        const long longSteps = quick ? 20000 : 1000000;
        for (const Variant& v : variants)
            for (const char* scheme : {"euler", "bdf2"}) {
                json j = timeScene(v, scheme, 1e-4, longSteps * 1e-4, 0.3);
                j["solver"] = {{"strategy", "coupled"}, {"propagate", true}};
                j["output"] = {{"probe_every", 30}};
                tc.push_back({v.id + "-coupled-" + scheme + "-1e6steps", "long", "", 1e-4 * c0 / dx, 1e-4, 0.3, j, 3 * maxAnalytic, true});
                // ...and the segregated loops (the paper's 2x4; displacement to 1e-6), stepped.
                json g = timeScene(v, scheme, 1e-4, longSteps * 1e-4, 0.3);
                g["solver"] = solverOf("segregated");
                g["output"] = {{"probe_every", 30}};
                tc.push_back({v.id + "-segregated-" + scheme + "-1e6steps", "long", "", 1e-4 * c0 / dx, 1e-4, 0.3, g, 3 * maxAnalytic, true});
            }
        // A tiny step: dt = 1e-7 s, 1e5 steps (0.01 s: the load's wave crosses the
        // beam once), coupled and the paper's segregated loops.
        if (!quick)
            for (const Variant& v : variants)
                for (const char* strategy : {"coupled", "segregated"})
                    for (const char* scheme : {"euler", "bdf2"}) {
                        json j = timeScene(v, scheme, 1e-7, 0.01, 0.3);
                        j["solver"] = solverOf(strategy);
                        j["output"] = {{"probe_every", 100}};
                        tc.push_back({v.id + "-" + strategy + "-" + scheme + "-dt1e-7", "tiny_dt", "", 1e-7 * c0 / dx, 1e-7, 0.3, j,
                                      3 * maxAnalytic, false});
                    }
        return tc;
    }

    // Each time run read back: its rows of runs.csv and of stability.md, the
    // README's facts, and the segregated Courant runs into the map.
    void analyseRuns() {
        for (const TimeCase& t : tcases) {
            json s = runner.summary(t.name);
            RunStats st = statsOf(runner.probes(t.name), s, t.limit, t.longRun);
            const json& o = s["outer_iterations"];
            const double tipEnd = s["probes"]["tip"]["y"]["final"].get<double>();
            tipFinal[t.name] = tipEnd;
            const bool grows = std::isfinite(st.growthPerPeriod) && st.growthPerPeriod > 0.02;
            double divergedAt = NAN;
            if (s.contains("diverged")) divergedAt = s["steps"].get<long>() * t.dt;
            rrows[t.name] = {t.name, t.group, st.bounded, grows, st.growthPerPeriod, st.meanDrift, o["worst_residual"].get<double>(), divergedAt};
            const std::string steps = std::to_string(s["steps"].get<long>());
            runCsv.add({t.name, t.group, fmt(t.courant, 4), fmt(t.dt, 4), fmt(t.nu, 6) /* as a stream prints it */, steps,
                        st.bounded ? "yes" : "no", num(st.growthPerPeriod, 4), num(st.frequency, 6), std::to_string(st.peaks),
                        num(st.meanDrift, 3), fmt(o["mean"].get<double>(), 4), std::to_string(o["max"].get<int>()),
                        fmt(o["worst_residual"].get<double>(), 3), std::to_string(o["unconverged"].get<long>()),
                        fmt(s["wall_time_s"].get<double>(), 4), fmt(tipEnd, 8), st.note});
            runMd.add({t.name, fmt(t.courant, 3), fmt(t.dt, 3), steps, st.bounded ? (grows ? "yes, **growing**" : "yes") : "**no**",
                       std::isfinite(st.growthPerPeriod) ? fmt(100 * st.growthPerPeriod, 3) : "", num(st.frequency, 4),
                       fmt(o["mean"].get<double>(), 3) + "/" + std::to_string(o["max"].get<int>()), fmt(o["worst_residual"].get<double>(), 2),
                       fmt(s["wall_time_s"].get<double>(), 3),
                       st.note + (std::isfinite(st.meanDrift) ? " mean drift " + fmt(100 * st.meanDrift, 2) + "%" : "")});
            if (!t.label.empty() && t.label.find("(coupled)") == std::string::npos)
                mapRow(t.label, t.courant, st.bounded ? (grows ? 0 : 1) : 0, st.growthPerPeriod);
        }
    }

    // The tiny step: segregated against coupled at the end.
    std::string tinyStepTable() const {
        Table t = oneForm({"formulation", "scheme", "tip at 0.01 s, coupled [m]", "segregated [m]", "relative difference"});
        for (const Variant& v : variants)
            for (const char* scheme : {"euler", "bdf2"}) {
                const double a = tipFinal.at(v.id + "-coupled-" + scheme + "-dt1e-7"), b = tipFinal.at(v.id + "-segregated-" + scheme + "-dt1e-7");
                t.add({v.id, scheme, fmt(a, 6), fmt(b, 6), fmt(std::abs(b - a) / std::abs(a), 3)});
            }
        return t.markdown();
    }

    // stability.csv, runs.csv, map.csv and stability.md (the radii and the runs with their definitions).
    void writeTables() const {
        makeDirectories(out);
        writeFileAtomically(out + "/stability.csv", specCsv.csv());
        writeFileAtomically(out + "/runs.csv", runCsv.csv());
        writeFileAtomically(out + "/map.csv", mapCsv.csv());
        writeFileAtomically(out + "/stability.md",
                            fillTemplate("studies/templates/stability_tables.md",
                                         {{"wave_speed", fmt(c0, 5)},
                                          {"spectra", specMd.markdown()},
                                          {"bound", fmt(3 * maxAnalytic, 3)},
                                          {"runs", runMd.markdown()},
                                          {"tiny", quick ? std::string() : "\n## dt = 1e-7 s: segregated against coupled\n\n" + tiny}}));
    }

    // The README's look-ups: a case the full study plans, or an error (its
    // prose, studies/templates/stability.md, speaks of every one).
    const Spec& spec(const std::string& sweep, double value, const std::string& variant, const std::string& scheme) const {
        for (const Spec& x : specs)
            if (x.sweep == sweep && std::abs(x.value / value - 1) < 1e-6 && x.variant == variant && x.scheme == scheme) return x;
        throw std::runtime_error("README: no spectrum " + sweep + " " + fmt(value) + " " + variant + " " + scheme);
    }
    const RunRow& runRow(const std::string& name) const {
        const auto it = rrows.find(name);
        if (it == rrows.end()) throw std::runtime_error("README: no run " + name);
        return it->second;
    }
    std::string runState(const std::string& name) const {
        const RunRow& r = runRow(name);
        if (!r.bounded) return std::isfinite(r.divergedAt) ? "diverges at t = " + fmt(r.divergedAt, 3) + " s" : std::string("unbounded");
        return r.grows ? "bounded but growing" : "bounded";
    }

    // The stable/growing table against the Courant number, one row per map label.
    std::string courantTable() const {
        std::set<double> cour;
        for (const auto& [l, m] : cells)
            for (const auto& [c, st] : m) cour.insert(c);
        std::vector<std::string> headers{"setting"};
        for (double c : cour) headers.push_back(fmt(c, 2));
        Table t = oneForm(headers);
        for (const std::string& l : labels) {
            std::vector<std::string> row{l};
            for (double c : cour) {
                auto it = cells.at(l).find(c);
                row.push_back(it == cells.at(l).end() ? "" : it->second == 1 ? "yes" : it->second == 0 ? "**no**" : "refused");
            }
            t.add(row);
        }
        return t.markdown();
    }

    // Per variant and scheme: how many spectral cases are stable, and which grow.
    std::string coupledSweeps() const {
        std::ostringstream d;
        for (const Variant& v : variants)
            for (const char* scheme : {"euler", "bdf2"}) {
                int n = 0, ok = 0, refused = 0;
                std::string bad;
                for (const Spec& x : specs) {
                    if (x.variant != v.id || x.scheme != scheme) continue;
                    ++n;
                    if (!std::isfinite(x.radius)) ++refused;
                    else if (x.radius <= kStableRadius) ++ok;
                    else bad += std::string(bad.empty() ? "" : "; ") + x.sweep + " " + fmt(x.value, 3) + " (" + fmt(x.radius - 1, 2) + " per step)";
                }
                d << "- **" << v.id << ", " << scheme << "**: stable in " << ok << " of " << n << " cases"
                  << (refused ? " (" + std::to_string(refused) + " refused: nu = 0.5)" : "") << (bad.empty() ? "." : "; growing at " + bad + ".")
                  << "\n";
            }
        return d.str();
    }

    // README.md: the stable regions and the causes (studies/templates/stability.md), from the numbers above.
    std::string readme() const {
        std::map<std::string, std::string> v;
        v["courant_table"] = courantTable();
        v["coupled_sweeps"] = coupledSweeps();
        // The energy-stable closure: its spectra, all of them.
        {
            int n = 0, ok = 0;
            double worst = -1;
            for (const Spec& x : specs) {
                if (x.variant != "vp-cell-pressure" || !std::isfinite(x.radius)) continue;
                ++n;
                ok += x.radius <= kStableRadius;
                worst = std::max(worst, x.radius - 1);
            }
            v["cell_pressure_verdict"] = "stable in " + std::to_string(ok) + " of " + std::to_string(n) +
                                         " spectral cases (both schemes), the largest radius 1 + " + fmt(worst, 2) + ".";
        }
        // Cause 1: the operator's growing pair at Courant number 0.01, and where each scheme's damping covers it.
        const Spec& tb = spec("courant", 0.01, "vp-traction-balance", "bdf2");
        const Spec& nm = spec("courant", 0.01, "vp-normal-momentum", "euler");
        if (!std::isfinite(tb.w.real()) || !std::isfinite(nm.w.real()))
            throw std::runtime_error("README: cause 1 speaks of a growing velocity-pressure mode at Courant number 0.01, and there is none: "
                                     "revise studies/templates/stability.md");
        v["tb_omega_re"] = fmt(tb.w.real(), 5);
        v["tb_omega_im"] = fmt(std::abs(tb.w.imag()), 3);
        v["nm_omega_re"] = fmt(nm.w.real(), 5);
        v["nm_omega_im"] = fmt(std::abs(nm.w.imag()), 3);
        v["tb_euler_dt"] = fmt(growthThreshold(tb.w, an::SchemeKind::velocityPressureEuler), 2);
        v["tb_bdf2_dt"] = fmt(growthThreshold(tb.w, an::SchemeKind::velocityPressureBDF2), 2);
        v["nm_euler_dt"] = fmt(growthThreshold(nm.w, an::SchemeKind::velocityPressureEuler), 2);
        v["nm_bdf2_dt"] = fmt(growthThreshold(nm.w, an::SchemeKind::velocityPressureBDF2), 2);
        // ...seen in time: the normal-momentum BDF2 1e6-step run's divergence against its radius.
        const RunRow& nmLong = runRow("vp-normal-momentum-coupled-bdf2-1e6steps");
        const Spec& nmBdf2 = spec("poisson", 0.3, "vp-normal-momentum", "bdf2");
        if (!std::isfinite(nmLong.divergedAt))
            throw std::runtime_error("README: cause 1 says the normal-momentum BDF2 1e6-step run diverges, and it does not: "
                                     "revise studies/templates/stability.md");
        v["nm_bdf2_radius"] = fmt(nmBdf2.radius, 7);
        v["nm_long_diverged_at"] = fmt(nmLong.divergedAt, 3);
        v["nm_long_predicted"] = fmt(std::log(1e19) / std::log(nmBdf2.radius) * 1e-4, 3);  // round-off 1e-16 to 1000 domain sizes
        // Cause 2: the loops' worst residuals.
        auto res = [&](const std::string& name) { return fmt(runRow(name).residual, 2); };
        v["res_tb_2x4_c10"] = res("vp-traction-balance-piso-2x4-euler-courant10");
        v["res_tb_2x20_c10"] = res("vp-traction-balance-piso-2x20-euler-courant10");
        v["res_nm_2x4_c10"] = res("vp-normal-momentum-piso-2x4-euler-courant10");
        v["res_tb_2x4_c1"] = res("vp-traction-balance-piso-2x4-euler-courant1");
        v["res_nm_2x4_c1"] = res("vp-normal-momentum-piso-2x4-euler-courant1");
        v["res_disp_c100"] = res("displacement-loops-1e-6-euler-courant100");
        // Cause 3: nu = 0.5, segregated.
        v["nu05_euler"] = runState("vp-traction-balance-segregated-euler-nu0.5");
        v["nu05_bdf2"] = runState("vp-traction-balance-segregated-bdf2-nu0.5");
        // The other sweeps in time: the runs that are not stable.
        int n = 0;
        std::string bad;
        for (const auto& [name, r] : rrows) {
            if (!isOtherSweep(r.group)) continue;
            ++n;
            if (!r.bounded || r.grows) bad += std::string(bad.empty() ? "" : "; ") + name + ": " + runState(name);
        }
        v["sweep_runs"] = std::to_string(n);
        v["sweep_verdict"] = bad.empty() ? std::string("all bounded and none growing.") : "not stable: " + bad + ".";
        // Cause 4: the 1e6-step runs, one clause each.
        std::ostringstream longRuns;
        for (const Variant& var : variants)
            for (const char* strategy : {"coupled", "segregated"})
                for (const char* scheme : {"euler", "bdf2"}) {
                    const RunRow& r = runRow(var.id + "-" + strategy + "-" + scheme + "-1e6steps");
                    longRuns << " " << var.id << " " << strategy << " " << scheme << ": " << runState(r.name);
                    if (std::isfinite(r.growth)) longRuns << ", " << fmt(100 * r.growth, 2) << "% per period";
                    if (std::isfinite(r.drift)) longRuns << ", mean drift " << fmt(100 * r.drift, 2) << "%";
                    longRuns << ";";
                }
        v["long_runs"] = longRuns.str();
        // Cause 5: dt = 1e-7 s.
        v["tiny_table"] = tiny;
        return fillTemplate("studies/templates/stability.md", v);
    }

    void figureAndIndex() const {
        for (const char* term : {"png", "svg"})
            gnuplot("studies/plot_stability.gp", {{"data", out + "/map.csv"}, {"out", out + "/fig_stability_map." + term}, {"term", term}});
        writeIndex(out, "reports", "stability", "make study-stability",
                   {{"stability.md", "stability map: spectral radius of the coupled step map (Courant number down to dt = 1e-7 s, Poisson's ratio, aspect ratio, slenderness, Young's modulus) and time runs (PISO settings, nu = 0.5, 1e6 steps, dt = 1e-7 s) per formulation and scheme (also stability.csv, runs.csv)"},
                    {"fig_stability_map.png", "stable (green) or growing (red) against the Courant number, per formulation, scheme and solution setting (also .svg; data map.csv)"},
                    {"README.md", "the stable region of each formulation and scheme, and the cause of each failure"}});
    }
};

}  // namespace

int main(int argc, char** argv) { return studyMain<StabilityStudy>(argc, argv, "study_stability", usage, "reports/stability"); }
