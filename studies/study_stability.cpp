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
// All on small meshes (a dense eigen-decomposition per case).
#include "beam.hpp"
#include "displacement_solver.hpp"
#include "run.hpp"
#include "signal.hpp"
#include "study.hpp"
#include "velocity_pressure_solver.hpp"
#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstring>
#include <iostream>

using namespace unifsi;
using namespace unifsi::study;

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
                                       {"vp-normal-momentum", "velocity-pressure", "normal-momentum"}};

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
        if (auto* d = dynamic_cast<DisplacementSolver*>(form.get())) c = d->coupledStep();
        if (auto* v = dynamic_cast<VelocityPressureSolver*>(form.get())) c = v->coupledStep();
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
    SignalStats st = analyseSignal(s.t, y);
    r.frequency = st.frequency;
    Envelope env = envelope(s.t, y, st.mean);
    r.peaks = static_cast<int>(env.peak.size());
    if (env.peak.size() >= 3 && std::isfinite(st.frequency)) {
        double sx = 0, sy = 0, sxx = 0, sxy = 0;
        int n = 0;
        for (size_t k = 1; k < env.peak.size(); ++k) {
            const double a = env.peak[k] - st.mean;
            if (a <= 0) continue;
            sx += env.t[k], sy += std::log(a), sxx += env.t[k] * env.t[k], sxy += env.t[k] * std::log(a);
            ++n;
        }
        if (n >= 2 && n * sxx - sx * sx > 0) {
            const double rate = (n * sxy - sx * sy) / (n * sxx - sx * sx);
            r.growthPerPeriod = std::exp(rate / st.frequency) - 1;
        }
    }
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

}  // namespace

int main(int argc, char** argv) {
    StudyArgs args{"reports/stability"};
    if (int rc = parseStudyArgs(argc, argv, "study_stability", usage, args); rc >= 0) return rc;
    const std::string out = args.out;
    const bool quick = args.quick;
    try {
        json base = loadJson("studies/scenes/beam20x5.json");
        base["mesh"]["nx"] = 20;
        base["mesh"]["ny"] = 5;
        base["solver"] = {{"strategy", "coupled"}};
        const double E = base["material"]["E"].get<double>(), rho = base["material"]["rho"].get<double>();
        const double L0 = base["mesh"]["length"].get<double>(), h0 = base["mesh"]["height"].get<double>();
        const double dx = L0 / 20;
        const double c0 = waveSpeed(E, 0.3, rho);

        // ---- spectral radius sweeps -------------------------------------------
        struct Case {
            std::string sweep;
            double value, E, nu, dt, L, h;
            int nx, ny;
        };
        std::vector<Case> cases;
        const std::vector<double> courants = quick ? std::vector<double>{0.1, 10} : std::vector<double>{0.01, 0.1, 1, 10, 100};
        for (double C : courants) cases.push_back({"courant", C, E, 0.3, C * dx / c0, L0, h0, 20, 5});
        if (!quick) cases.push_back({"courant", 1e-7 * c0 / dx, E, 0.3, 1e-7, L0, h0, 20, 5});  // dt = 1e-7 s: round-off
        const std::vector<double> nus = quick ? std::vector<double>{0.3, 0.5} : std::vector<double>{0, 0.3, 0.49, 0.499, 0.4999, 0.5};
        for (double nu : nus) cases.push_back({"poisson", nu, E, nu, 1e-4, L0, h0, 20, 5});
        // Cell aspect ratio dx/dy on the 20x5 beam: (nx, ny) with 4 ny / nx = a.
        const std::vector<std::tuple<double, int, int>> aspects =
            quick ? std::vector<std::tuple<double, int, int>>{{10, 4, 10}}
                  : std::vector<std::tuple<double, int, int>>{{1, 20, 5}, {2, 20, 10}, {5, 8, 10}, {10, 4, 10}, {20, 4, 20}, {50, 4, 50}};
        for (auto [a, nx, ny] : aspects) cases.push_back({"aspect_ratio", a, E, 0.3, 1e-4, L0, h0, nx, ny});
        // Slenderness L/h with h = 5 m, 2 cells across, square cells up to 60 along.
        const std::vector<double> slender = quick ? std::vector<double>{10} : std::vector<double>{2, 5, 10, 20, 50, 100};
        for (double sl : slender) {
            const int nx = std::min(static_cast<int>(2 * sl), 60);
            cases.push_back({"slenderness", sl, E, 0.3, 1e-4, sl * h0, h0, nx, 2});
        }
        const std::vector<double> Es = quick ? std::vector<double>{1e6, 1e9} : std::vector<double>{1e3, 1e6, 1e9, 1e12};
        for (double e : Es) cases.push_back({"young_at_courant_1", e, e, 0.3, dx / waveSpeed(e, 0.3, rho), L0, h0, 20, 5});

        std::ostringstream csv, md;
        csv << "sweep,value,formulation,pressure_bc,scheme,dt_s,courant,nx,ny,spectral_radius,growth_per_1000_steps,stable,"
               "omega_re_rad_s,omega_im_rad_s,note\n";
        md << "| sweep | value | formulation | scheme | cells | dt [s] | Courant | spectral radius - 1 | stable | growing mode: omega [rad/s] |\n|---|---|---|---|---|---|---|---|---|---|\n";
        // map.csv: one row per (setting, Courant number) for the figure.
        std::ostringstream map;
        map << "row,label,courant,state,growth_per_period\n";
        std::map<std::string, int> rowIndex;
        auto mapRow = [&](const std::string& label, double courant, int state, double growth) {
            if (!rowIndex.count(label)) rowIndex[label] = static_cast<int>(rowIndex.size());
            map << rowIndex[label] << ',' << label << ',' << fmt(courant, 4) << ',' << state << ',' << (std::isfinite(growth) ? fmt(growth, 4) : "") << '\n';
        };
        int done = 0;
        const int total = static_cast<int>(cases.size() * variants.size() * 2);
        const double period = 1 / 3.32;  // the 20x5 beam's fundamental, for growth per period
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
                    if (std::isfinite(r) && r > 1 + 1e-8)
                        w = operatorFrequency(top, c.dt, v.formulation == "velocity-pressure", std::string(scheme) == "bdf2");
                    const double courant = c.dt * waveSpeed(c.E, c.nu, rho) / std::min(c.L / c.nx, c.h / c.ny);
                    const bool stable = std::isfinite(r) && r <= 1 + 1e-8;
                    csv << c.sweep << ',' << fmt(c.value, 6) << ',' << v.formulation << ',' << v.pressureBC << ',' << scheme << ','
                        << fmt(c.dt, 6) << ',' << fmt(courant, 4) << ',' << c.nx << ',' << c.ny << ',' << (std::isfinite(r) ? fmt(r, 15) : "") << ','
                        << (std::isfinite(r) ? fmt(std::pow(r, 1000.0), 6) : "") << ',' << (std::isfinite(r) ? (stable ? "yes" : "no") : "")
                        << ',' << (std::isfinite(w.real()) ? fmt(w.real(), 6) : "") << ',' << (std::isfinite(w.imag()) ? fmt(w.imag(), 4) : "")
                        << ',' << why << '\n';
                    md << "| " << c.sweep << " | " << fmt(c.value, 4) << " | " << v.id << " | " << scheme << " | " << c.nx << "x" << c.ny
                       << " | " << fmt(c.dt, 3) << " | " << fmt(courant, 3) << " | " << (std::isfinite(r) ? fmt(r - 1, 3) : "refused: " + why)
                       << " | " << (std::isfinite(r) ? (stable ? "yes" : "**no**") : "") << " | "
                       << (std::isfinite(w.real()) ? fmt(w.real(), 5) + (w.imag() < 0 ? " - " : " + ") + fmt(std::abs(w.imag()), 3) + "i" : "") << " |\n";
                    if (c.sweep == "courant")
                        mapRow(v.id + " " + scheme + " (coupled)", courant, std::isfinite(r) ? (stable ? 1 : 0) : -1,
                               std::isfinite(r) ? std::pow(r, period / c.dt) - 1 : NAN);
                }

        // ---- time runs ----------------------------------------------------------
        struct TimeCase {
            std::string name, group, label;  // label: the map's row (empty: not on the map)
            double courant, dt, nu;
            json scene;
            double limit;
            bool longRun;
        };
        std::vector<TimeCase> tcases;
        const double maxAnalytic = 2 * analytic::cantileverEndDeflection(1e6, L0, h0, E, 0.3);  // step load: twice the static
        struct Setting {
            std::string id, strategy;
            int correctors, outer;
            double tolerance;
        };
        const std::vector<Setting> settings = {{"coupled", "coupled", 0, 0, 0},
                                               {"piso-1x1", "segregated", 1, 1, 0},
                                               {"piso-2x4", "segregated", 2, 4, 0},
                                               {"piso-2x20", "segregated", 2, 20, 0}};
        const std::vector<double> runCourants = quick ? std::vector<double>{10} : std::vector<double>{0.01, 0.1, 1, 10, 100};
        const double Tsim = quick ? 0.05 : 0.9;  // three periods of the fundamental
        auto timeScene = [&](const Variant& v, const char* scheme, double dt, double end, double nu) {
            json j = base;
            j["formulation"] = v.formulation;
            if (!v.pressureBC.empty()) j["pressure_bc"] = v.pressureBC;
            j["material"]["nu"] = nu;
            j["time"] = {{"scheme", scheme}, {"dt", dt}, {"end", end}};
            return j;
        };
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
                        j["solver"] = {{"strategy", st.strategy}};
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
                        tcases.push_back({v.id + "-" + sid + "-" + scheme + "-courant" + fmt(C, 3), "courant", label, C, dt, 0.3, j, 3 * maxAnalytic, false});
                    }
                }
        }
        // Incompressible (nu = 0.5): the velocity-pressure formulation only.
        for (const Variant& v : variants) {
            if (v.formulation != "velocity-pressure") continue;
            for (const char* strategy : {"coupled", "segregated"})
                for (const char* scheme : {"euler", "bdf2"}) {
                    json j = timeScene(v, scheme, 1e-4, quick ? 0.02 : Tsim, 0.5);
                    j["solver"] = {{"strategy", strategy}};
                    tcases.push_back({v.id + "-" + strategy + "-" + scheme + "-nu0.5", "poisson_0.5", "", 1e-4 * c0 / dx, 1e-4, 0.5, j,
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
                tcases.push_back({v.id + "-coupled-" + scheme + "-1e6steps", "long", "", 1e-4 * c0 / dx, 1e-4, 0.3, j, 3 * maxAnalytic, true});
            }
        // A tiny step: dt = 1e-7 s, 1e5 steps (0.01 s: the load's wave crosses the
        // beam once), coupled and the paper's segregated loops.
        if (!quick)
            for (const Variant& v : variants)
                for (const char* strategy : {"coupled", "segregated"})
                    for (const char* scheme : {"euler", "bdf2"}) {
                        json j = timeScene(v, scheme, 1e-7, 0.01, 0.3);
                        j["solver"] = {{"strategy", strategy}};
                        j["output"] = {{"probe_every", 100}};
                        tcases.push_back({v.id + "-" + strategy + "-" + scheme + "-dt1e-7", "tiny_dt", "", 1e-7 * c0 / dx, 1e-7, 0.3, j,
                                          3 * maxAnalytic, false});
                    }

        std::vector<Run> runs;
        for (const TimeCase& t : tcases) runs.push_back({t.name, t.scene});
        Runner runner(out + "/runs");
        runner.runAll(runs, args.jobs);

        std::ostringstream rcsv, rmd;
        rcsv << "run,group,courant,dt_s,nu,steps,bounded,growth_per_period,frequency_hz,peaks,mean_drift,outer_mean,outer_max,"
                "outer_worst_residual,outer_unconverged,wall_s,tip_final_m,note\n";
        rmd << "| run | Courant | dt [s] | steps | bounded | growth per period % | f [Hz] | outer loops (mean/max) | worst residual | wall [s] | note |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|\n";
        std::map<std::string, double> tipFinal;
        for (const TimeCase& t : tcases) {
            json s = runner.summary(t.name);
            RunStats st = statsOf(runner.probes(t.name), s, t.limit, t.longRun);
            const json& o = s["outer_iterations"];
            const double tipEnd = s["probes"]["tip"]["y"]["final"].get<double>();
            tipFinal[t.name] = tipEnd;
            const bool grows = std::isfinite(st.growthPerPeriod) && st.growthPerPeriod > 0.02;
            rcsv << t.name << ',' << t.group << ',' << fmt(t.courant, 4) << ',' << fmt(t.dt, 4) << ',' << t.nu << ',' << s["steps"].get<long>() << ','
                 << (st.bounded ? "yes" : "no") << ',' << (std::isfinite(st.growthPerPeriod) ? fmt(st.growthPerPeriod, 4) : "") << ','
                 << (std::isfinite(st.frequency) ? fmt(st.frequency, 6) : "") << ',' << st.peaks << ','
                 << (std::isfinite(st.meanDrift) ? fmt(st.meanDrift, 3) : "") << ',' << fmt(o["mean"].get<double>(), 4) << ','
                 << o["max"].get<int>() << ',' << fmt(o["worst_residual"].get<double>(), 3) << ',' << o["unconverged"].get<long>() << ','
                 << fmt(s["wall_time_s"].get<double>(), 4) << ',' << fmt(tipEnd, 8) << ',' << st.note << '\n';
            rmd << "| " << t.name << " | " << fmt(t.courant, 3) << " | " << fmt(t.dt, 3) << " | " << s["steps"].get<long>() << " | "
                << (st.bounded ? (grows ? "yes, **growing**" : "yes") : "**no**") << " | "
                << (std::isfinite(st.growthPerPeriod) ? fmt(100 * st.growthPerPeriod, 3) : "") << " | "
                << (std::isfinite(st.frequency) ? fmt(st.frequency, 4) : "") << " | " << fmt(o["mean"].get<double>(), 3) << "/"
                << o["max"].get<int>() << " | " << fmt(o["worst_residual"].get<double>(), 2) << " | " << fmt(s["wall_time_s"].get<double>(), 3)
                << " | " << st.note << (std::isfinite(st.meanDrift) ? " mean drift " + fmt(100 * st.meanDrift, 2) + "%" : "") << " |\n";
            if (!t.label.empty() && t.label.find("(coupled)") == std::string::npos)
                mapRow(t.label, t.courant, st.bounded ? (grows ? 0 : 1) : 0, st.growthPerPeriod);
        }
        // The tiny step: segregated against coupled at the end.
        std::ostringstream tiny;
        if (!quick) {
            tiny << "| formulation | scheme | tip at 0.01 s, coupled [m] | segregated [m] | relative difference |\n|---|---|---|---|---|\n";
            for (const Variant& v : variants)
                for (const char* scheme : {"euler", "bdf2"}) {
                    const double a = tipFinal[v.id + "-coupled-" + scheme + "-dt1e-7"], b = tipFinal[v.id + "-segregated-" + scheme + "-dt1e-7"];
                    tiny << "| " << v.id << " | " << scheme << " | " << fmt(a, 6) << " | " << fmt(b, 6) << " | " << fmt(std::abs(b - a) / std::abs(a), 3) << " |\n";
                }
        }

        makeDirectories(out);
        writeFileAtomically(out + "/stability.csv", csv.str());
        writeFileAtomically(out + "/runs.csv", rcsv.str());
        writeFileAtomically(out + "/map.csv", map.str());
        std::ostringstream doc;
        doc << "# Stability map\n\nThe 20x5 beam, plane strain, E = 4e9 Pa, rho = 1450 kg/m^3, nu = 0.3 unless swept. Courant number: c dt / "
               "dx_min with c the dilatational wave speed (" << fmt(c0, 5) << " m/s at nu = 0.3).\n\n"
            << "## Spectral radius of the coupled step map\n\nThe largest |eigenvalue| of the homogeneous map of one step (the "
               "converged equations, coupled strategy), after BDF2's start-up; stable: at most 1 + 1e-8 (the probes' round-off is "
               "~1e-11); for a growing mode, omega: the frequency of the semi-discrete mode it comes from, read back from the eigenvalue through the scheme's single-oscillator relation (a complex omega with Im omega > 0: a growing mode of the spatial operator itself, which the scheme's damping did not cover). 20x5 cells unless the sweep changes the mesh: aspect ratio dx/dy on the 20x5 beam; slenderness L/h with h "
               "= 5 m and 2 cells across (square cells up to 60 along, longer cells beyond L/h = 30); Young's modulus at Courant "
               "number 1 (a scaling check: the radius must not change).\n\n"
            << md.str()
            << "\n## Time runs\n\nThe step-loaded 20x5 beam on 20x5 cells from rest, at least three periods (0.9 s) and 200 steps; "
               "bounded: the run ended and the tip stayed within " << fmt(3 * maxAnalytic, 3) << " m (three times the beam theory's "
               "dynamic maximum); growth per period: the fit exp(rate t) to the peaks above the mean after the first (negative: "
               "decay); growing: above +2% per period (below that, the beating of the bending modes in a few periods of the peaks is not told apart from growth; the spectral radius is the sharper test). Settings: coupled (the converged equations), piso-CxO (segregated, C "
               "pressure correctors, O outer loops, no tolerance), loops-1e-6 (the displacement loops to solver.tolerance 1e-6). "
               "The 1e6-step runs: mean drift = the mean of the last 10 periods minus that of the first 10, over the mean.\n\n"
            << rmd.str();
        if (!quick) doc << "\n## dt = 1e-7 s: segregated against coupled\n\n" << tiny.str();
        writeFileAtomically(out + "/stability.md", doc.str());
        if (!quick) {
            for (const char* term : {"png", "svg"})
                gnuplot("studies/plot_stability.gp", {{"data", out + "/map.csv"}, {"out", out + "/fig_stability_map." + term}, {"term", term}});
            writeIndex("reports", "stability", "make study-stability",
                       {{"stability.md", "stability map: spectral radius of the coupled step map (Courant number down to dt = 1e-7 s, Poisson's ratio, aspect ratio, slenderness, Young's modulus) and time runs (PISO settings, nu = 0.5, 1e6 steps, dt = 1e-7 s) per formulation and scheme (also stability.csv, runs.csv)"},
                        {"fig_stability_map.png", "stable (green) or growing (red) against the Courant number, per formulation, scheme and solution setting (also .svg; data map.csv)"},
                        {"README.md", "the stable region of each formulation and scheme, and the cause of each failure"}});
        }
        std::fprintf(stderr, "study_stability: wrote %s/stability.md\n", out.c_str());
    } catch (const std::exception& e) {
        std::cerr << "study_stability: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
