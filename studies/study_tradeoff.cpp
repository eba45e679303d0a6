// study_tradeoff: what accuracy costs.  The 20x5 beam under its step end load,
// for each formulation x time scheme x dt x mesh: the wall time of the run and
// its errors against one converged reference -- frequency, maximum deflection
// and the envelope loss over the first period -- then the Pareto front (the
// runs that no other run beats in both time and error) and, for each error
// level, the cheapest setting that reaches it.
//
// Reference: the displacement formulation, BDF2, the smallest dt, Richardson-
// extrapolated in the cell size from the two finest meshes with the formal
// order 2 (the observed order of the three meshes and the extrapolation with
// it are reported as the reference's uncertainty, and the other formulations'
// extrapolations beside it).
#include "signal.hpp"
#include "study.hpp"
#include <cmath>
#include <iostream>
#include <set>

using namespace unifsi;
using namespace unifsi::study;

namespace {

const char* usage = R"(study_tradeoff - speed against accuracy on the 20x5 beam (Pareto front)

Usage: study_tradeoff [--out DIR] [--quick] [--jobs N]
  --out DIR   where to write (default reports/tradeoff)
  --quick     a small version (for the tests): meshes 20x5 and 40x10, dt 1e-3 and 3e-4 s
  --jobs N    N runs at a time, each in its own process (default 1; the wall
              times then share the machine, which the report says)
Each run simulates 0.801 s (about 2.7 periods of the fundamental) from rest
under the step load, coupled strategy unless the name says segregated.
Writes tradeoff.csv/.md, front.md, fig_pareto_{frequency,max,envelope,all}
(.png, .svg) and the runs under DIR/runs/; regenerates reports/index.md.
Runs whose scene and library sources are unchanged are not rerun.
)";

struct Variant {
    std::string id, formulation, pressureBC, strategy;
};

struct Result {
    std::string name, variant, scheme, mesh;
    int nx = 0, ny = 0;
    double dt = 0, wall = NAN, frequency = NAN, maxDeflection = NAN, envelopeLoss = NAN;
    bool diverged = false;
    std::string note;
    double errFrequency = NAN, errMax = NAN, errEnvelope = NAN, errAll = NAN;
};

// Frequency from the up-crossings; maximum; envelope loss: the second peak of
// the tip deflection below the first, in percent (one period, ~0.3 s).
void analyse(const Series& s, Result& r) {
    const TipSignal tip = tipSignal(s.t, s.column("tip_y"));
    r.frequency = tip.stats.frequency;
    r.maxDeflection = tip.stats.max;
    r.envelopeLoss = tip.secondPeakLoss();
}


}  // namespace

int main(int argc, char** argv) {
    StudyArgs args{"reports/tradeoff"};
    if (int rc = parseStudyArgs(argc, argv, "study_tradeoff", usage, args); rc >= 0) return rc;
    const std::string out = args.out;
    const bool quick = args.quick;
    try {
        const json base = loadJson("studies/scenes/beam20x5.json");
        const double T = 0.801;  // a whole number of steps of every dt (3e-4 s included)
        const std::vector<std::pair<int, int>> meshes =
            quick ? std::vector<std::pair<int, int>>{{20, 5}, {40, 10}} : std::vector<std::pair<int, int>>{{40, 10}, {80, 20}, {160, 40}};
        const std::vector<double> dts = quick ? std::vector<double>{1e-3, 3e-4} : std::vector<double>{1e-3, 3e-4, 1e-4, 3e-5, 1e-5};
        std::vector<Variant> variants = {{"displacement", "displacement", "", "coupled"},
                                         {"vp-normal-momentum", "velocity-pressure", "normal-momentum", "coupled"},
                                         {"vp-traction-balance", "velocity-pressure", "traction-balance", "coupled"}};
        // The segregated loops on the coarse mesh: what the paper's algorithm costs
        // and loses (displacement: loops to 1e-6; velocity-pressure: the paper's 2
        // correctors and 4 outer loops).
        const std::vector<Variant> segregated = {{"displacement-segregated", "displacement", "", "segregated"},
                                                 {"vp-normal-momentum-segregated", "velocity-pressure", "normal-momentum", "segregated"}};
        std::vector<Run> runs;
        std::vector<Result> results;
        auto plan = [&](const Variant& v, const char* scheme, double dt, int nx, int ny) {
            json j = base;
            j["formulation"] = v.formulation;
            if (!v.pressureBC.empty()) j["pressure_bc"] = v.pressureBC;
            j["mesh"]["nx"] = nx;
            j["mesh"]["ny"] = ny;
            j["solver"] = solverOf(v.strategy);
            if (v.formulation == "velocity-pressure" && v.strategy == "segregated") j["piso"] = {{"correctors", 2}, {"outer", 4}};
            j["time"] = {{"scheme", scheme}, {"dt", dt}, {"end", T}};
            j["output"] = {{"probe_every", 1}};
            Result r;
            r.variant = v.id;
            r.scheme = scheme;
            r.nx = nx;
            r.ny = ny;
            r.mesh = std::to_string(nx) + "x" + std::to_string(ny);
            r.dt = dt;
            r.name = v.id + "-" + scheme + "-dt" + fmt(dt, 2) + "-" + r.mesh;
            runs.push_back({r.name, j});
            results.push_back(r);
        };
        for (const auto& [nx, ny] : meshes)
            for (const Variant& v : variants)
                for (const char* scheme : {"euler", "bdf2"})
                    for (double dt : dts) plan(v, scheme, dt, nx, ny);
        for (const Variant& v : segregated)
            for (const char* scheme : {"euler", "bdf2"})
                for (double dt : dts) plan(v, scheme, dt, meshes.front().first, meshes.front().second);

        Runner runner(out + "/runs");
        runner.runAll(runs, args.jobs);

        for (Result& r : results) {
            json s = runner.summary(r.name);
            r.wall = s.at("wall_time_s").get<double>();
            if (s.contains("diverged")) {
                r.diverged = true;
                r.note = "diverged";
                continue;
            }
            analyse(runner.probes(r.name), r);
        }
        auto find = [&](const std::string& variant, const char* scheme, double dt, int nx) -> const Result& {
            for (const Result& r : results)
                if (r.variant == variant && r.scheme == scheme && r.dt == dt && r.nx == nx) return r;
            throw InputError("study_tradeoff: no run " + variant + " " + scheme);
        };

        // The reference, and the same extrapolation for each formulation.
        const double dtMin = dts.back();
        const size_t nm = meshes.size();
        struct Extrapolated {
            std::string variant;
            double dt;
            double f, m, e;     // order 2
            double pf, pm, pe;  // observed orders (NaN with two meshes)
            double fObs, mObs, eObs;
        };
        std::vector<Extrapolated> ex;
        for (const Variant& v : variants) {
            // The smallest dt whose BDF2 runs on every mesh ran to the end (the
            // normal-momentum condition diverges at the smallest steps).
            double dtRef = dtMin;
            for (auto it = dts.rbegin(); it != dts.rend(); ++it) {
                bool ok = true;
                for (const auto& m : meshes) ok = ok && std::isfinite(find(v.id, "bdf2", *it, m.first).frequency);
                if (ok) {
                    dtRef = *it;
                    break;
                }
            }
            const Result& c = find(v.id, "bdf2", dtRef, meshes[nm - 2].first);
            const Result& f = find(v.id, "bdf2", dtRef, meshes[nm - 1].first);
            Extrapolated e{v.id, dtRef, richardson(c.frequency, f.frequency, 2), richardson(c.maxDeflection, f.maxDeflection, 2),
                           richardson(c.envelopeLoss, f.envelopeLoss, 2), NAN, NAN, NAN, NAN, NAN, NAN};
            if (nm >= 3) {
                const Result& cc = find(v.id, "bdf2", dtRef, meshes[nm - 3].first);
                auto order = [](double a, double b, double c2) { return std::log2(std::abs((a - b) / (b - c2))); };
                e.pf = order(cc.frequency, c.frequency, f.frequency);
                e.pm = order(cc.maxDeflection, c.maxDeflection, f.maxDeflection);
                e.pe = order(cc.envelopeLoss, c.envelopeLoss, f.envelopeLoss);
                e.fObs = richardson(c.frequency, f.frequency, e.pf);
                e.mObs = richardson(c.maxDeflection, f.maxDeflection, e.pm);
                e.eObs = richardson(c.envelopeLoss, f.envelopeLoss, e.pe);
            }
            ex.push_back(e);
        }
        const Extrapolated& ref = ex.front();
        for (Result& r : results) {
            if (r.diverged || !std::isfinite(r.frequency)) continue;
            r.errFrequency = 100 * std::abs(r.frequency / ref.f - 1);
            r.errMax = 100 * std::abs(r.maxDeflection / ref.m - 1);
            r.errEnvelope = std::abs(r.envelopeLoss - ref.e);  // percentage points
            r.errAll = std::max({r.errFrequency, r.errMax, r.errEnvelope});
        }

        // Pareto front of (wall, error): sorted by wall time, each run that has a
        // smaller error than every faster one.
        auto front = [&](double Result::*err) {
            std::vector<const Result*> v;
            for (const Result& r : results)
                if (std::isfinite(r.*err)) v.push_back(&r);
            std::sort(v.begin(), v.end(), [](const Result* a, const Result* b) { return a->wall < b->wall; });
            std::vector<const Result*> f;
            double best = INFINITY;
            for (const Result* r : v)
                if (r->*err < best) {
                    best = r->*err;
                    f.push_back(r);
                }
            return f;
        };
        struct Metric {
            std::string id, label, unit;
            double Result::*err;
        };
        const std::vector<Metric> metrics = {{"frequency", "frequency error", "%", &Result::errFrequency},
                                             {"max", "maximum-deflection error", "%", &Result::errMax},
                                             {"envelope", "envelope-loss error", "points", &Result::errEnvelope},
                                             {"all", "largest of the three", "%/points", &Result::errAll}};

        std::ostringstream csv;
        csv << "run,variant,formulation,strategy,scheme,dt_s,mesh,nx,ny,wall_s,frequency_hz,max_deflection_m,envelope_loss_pct,"
               "err_frequency_pct,err_max_pct,err_envelope_points,err_all,front_frequency,front_max,front_envelope,front_all,note\n";
        std::map<std::string, std::set<const Result*>> onFront;
        for (const Metric& m : metrics)
            for (const Result* r : front(m.err)) onFront[m.id].insert(r);
        auto num = [](double x, int d = 6) { return std::isfinite(x) ? fmt(x, d) : std::string(); };
        for (const Result& r : results) {
            const bool seg = r.variant.find("segregated") != std::string::npos;
            csv << r.name << ',' << r.variant << ',' << (r.variant.rfind("vp", 0) == 0 ? "velocity-pressure" : "displacement") << ','
                << (seg ? "segregated" : "coupled") << ',' << r.scheme << ',' << fmt(r.dt, 3) << ',' << r.mesh << ',' << r.nx << ','
                << r.ny << ',' << num(r.wall, 5) << ',' << num(r.frequency, 8) << ',' << num(r.maxDeflection, 8) << ','
                << num(r.envelopeLoss) << ',' << num(r.errFrequency) << ',' << num(r.errMax) << ',' << num(r.errEnvelope) << ','
                << num(r.errAll);
            for (const Metric& m : metrics) csv << ',' << (onFront[m.id].count(&r) ? 1 : 0);
            csv << ',' << r.note << '\n';
        }

        std::ostringstream md;
        md << "# Speed against accuracy: the 20x5 beam\n\n"
           << "Each run: the 20x5 beam (plane strain) from rest under the step end load for " << T
           << " s (about 2.7 periods); wall time of the whole run on this machine (setup included), "
           << (args.jobs > 1 ? std::to_string(args.jobs) + " runs at a time on 2 cores" : "one run at a time, one core")
           << ". Coupled strategy (the converged equations of each step) unless the variant says segregated (displacement: "
              "loops to 1e-6; velocity-pressure: the paper's 2 correctors and 4 outer loops).\n\n"
           << "Errors against the reference: frequency (up-crossings of the tip deflection), maximum tip deflection (relative, "
              "%), and the envelope loss (the second peak below the first, %) as a difference in percentage points.\n\n"
           << "## Reference\n\nThe displacement formulation, BDF2, dt = " << fmt(ref.dt, 3)
           << " s, Richardson-extrapolated (order 2) from " << meshes[nm - 2].first << "x" << meshes[nm - 2].second << " and "
           << meshes[nm - 1].first << "x" << meshes[nm - 1].second
           << "; beside it the same extrapolation of each formulation, and with the observed order of the three meshes.\n\n"
           << "| formulation | dt [s] | frequency [Hz] | max deflection [m] | envelope loss % | observed orders (f, max, loss) | with observed order (f, max, loss) |\n|---|---|---|---|---|---|---|\n";
        for (const Extrapolated& e : ex)
            md << "| " << e.variant << " | " << fmt(e.dt, 2) << " | " << fmt(e.f, 7) << " | " << fmt(e.m, 6) << " | " << fmt(e.e, 4) << " | "
               << (std::isfinite(e.pf) ? fmt(e.pf, 3) + ", " + fmt(e.pm, 3) + ", " + fmt(e.pe, 3) : "") << " | "
               << (std::isfinite(e.fObs) ? fmt(e.fObs, 7) + ", " + fmt(e.mObs, 6) + ", " + fmt(e.eObs, 4) : "") << " |\n";

        // The reference's own uncertainty: order 2 against the observed order.
        const double uF = std::isfinite(ref.fObs) ? 100 * std::abs(ref.fObs / ref.f - 1) : NAN;
        const double uM = std::isfinite(ref.mObs) ? 100 * std::abs(ref.mObs / ref.m - 1) : NAN;
        const double uE = std::isfinite(ref.eObs) ? std::abs(ref.eObs - ref.e) : NAN;
        const std::map<std::string, double> uncertainty = {
            {"frequency", uF}, {"max", uM}, {"envelope", uE}, {"all", std::max({uF, uM, uE})}};
        if (std::isfinite(uF))
            md << "\nThe reference's uncertainty (the extrapolation with order 2 against that with the observed order): frequency "
               << fmt(uF, 2) << "%, maximum " << fmt(uM, 2) << "%, envelope loss " << fmt(uE, 2)
               << " points; smaller errors are not resolved. The observed orders are below 2 because of the clamp's corner "
                  "singularity (reports/beam/README.md). The normal-momentum condition's extrapolation is at the smallest dt "
                  "at which its BDF2 runs did not diverge.\n\n"
                  "Read the fronts of a single error with care: a coarse setting can score a small error in one quantity by a "
                  "cancellation of its mesh error (the coarse beam is too stiff) and its time scheme's error (Euler damps the "
                  "peak), not by being accurate; the largest of the three errors is the safer criterion.\n";

        std::ostringstream fm;
        fm << "# What accuracy costs: the cheapest run for each error level\n\n"
           << "From tradeoff.md (the 20x5 beam, " << T << " s simulated). For each error level, the fastest run whose error is "
              "at or below it (the Pareto front read at that level); \"-\" where no run reaches it. A small error of one "
              "quantity on a coarse setting can be a cancellation of mesh and time errors (tradeoff.md): the last table, the "
              "largest of the three errors, is the one to plan with.\n\n";
        const std::vector<double> levels = {10, 3, 1, 0.3, 0.1, 0.03, 0.01};
        for (const Metric& m : metrics) {
            fm << "## " << m.label << " [" << m.unit << "]\n\n| error at most | run | wall [s] | its error |\n|---|---|---|---|\n";
            auto f = front(m.err);
            for (double level : levels) {
                const Result* best = nullptr;
                for (const Result* r : f)
                    if (r->*m.err <= level) {
                        best = r;
                        break;
                    }
                const bool unresolved = std::isfinite(uncertainty.at(m.id)) && level < uncertainty.at(m.id);
                fm << "| " << fmt(level, 3) << (unresolved ? " (below the reference's uncertainty, " + fmt(uncertainty.at(m.id), 2) + ")" : "")
                   << " | " << (best ? best->name : "-") << " | " << (best ? fmt(best->wall, 3) : "") << " | "
                   << (best ? fmt(best->*m.err, 3) : "") << " |\n";
            }
            fm << "\nThe front (" << f.size() << " runs): ";
            for (size_t i = 0; i < f.size(); ++i) fm << (i ? ", " : "") << f[i]->name << " (" << fmt(f[i]->wall, 3) << " s, " << fmt(f[i]->*m.err, 3) << ")";
            fm << "\n\n";
        }

        // The splitting error: the segregated loops against the coupled solve of
        // the same discretisation (same mesh, scheme, dt), beside the cost.
        md << "\n## The segregated loops' splitting error, beside their cost\n\nThe same discretisation solved by the segregated loops "
              "and by the coupled strategy (" << meshes.front().first << "x" << meshes.front().second
           << "): differences of the segregated run from the coupled one, and the wall-time ratio.\n\n"
              "| formulation | scheme | dt [s] | f: segregated - coupled [%] | max [%] | envelope loss [points] | wall segregated / coupled |\n|---|---|---|---|---|---|---|\n";
        for (const auto& [segId, coupledId] : {std::pair<std::string, std::string>{"displacement-segregated", "displacement"},
                                              std::pair<std::string, std::string>{"vp-normal-momentum-segregated", "vp-normal-momentum"}})
            for (const char* scheme : {"euler", "bdf2"})
                for (double dt : dts) {
                    const Result& a = find(segId, scheme, dt, meshes.front().first);
                    const Result& b = find(coupledId, scheme, dt, meshes.front().first);
                    md << "| " << segId << " | " << scheme << " | " << fmt(dt, 2) << " | ";
                    if (a.diverged || b.diverged) {
                        md << (a.diverged ? "segregated diverged" : "coupled diverged") << " | | | " << fmt(a.wall / b.wall, 3) << " |\n";
                        continue;
                    }
                    md << num(100 * (a.frequency / b.frequency - 1), 3) << " | " << num(100 * (a.maxDeflection / b.maxDeflection - 1), 3)
                       << " | " << num(a.envelopeLoss - b.envelopeLoss, 3) << " | " << fmt(a.wall / b.wall, 3) << " |\n";
                }

        md << "\n## All runs\n\n| run | wall [s] | f [Hz] | max [m] | loss % | f err % | max err % | loss err [points] |\n|---|---|---|---|---|---|---|---|\n";
        for (const Result& r : results)
            md << "| " << r.name << " | " << fmt(r.wall, 3) << " | " << (r.diverged ? "**diverged**" : num(r.frequency, 6)) << " | "
               << num(r.maxDeflection, 5) << " | " << num(r.envelopeLoss, 3) << " | " << num(r.errFrequency, 3) << " | "
               << num(r.errMax, 3) << " | " << num(r.errEnvelope, 3) << " |\n";

        makeDirectories(out);
        writeFileAtomically(out + "/tradeoff.csv", csv.str());
        writeFileAtomically(out + "/tradeoff.md", md.str());
        writeFileAtomically(out + "/front.md", fm.str());
        for (const Metric& m : metrics) {
            // The front's runs in order of wall time (the figures' staircase).
            std::ostringstream fc;
            fc << "wall_s,error,run\n";
            for (const Result* r : front(m.err)) fc << fmt(r->wall, 6) << ',' << fmt(r->*m.err, 6) << ',' << r->name << '\n';
            writeFileAtomically(out + "/front_" + m.id + ".csv", fc.str());
        }
        if (!quick) {
            // One figure per error: column of the error in tradeoff.csv, front column.
            const std::vector<std::pair<int, int>> cols = {{14, 18}, {15, 19}, {16, 20}, {17, 21}};  // error, front flag
            for (size_t k = 0; k < metrics.size(); ++k) {
                for (const char* term : {"png", "svg"})
                    gnuplot("studies/plot_pareto.gp", {{"data", out + "/tradeoff.csv"},
                                                       {"front", out + "/front_" + metrics[k].id + ".csv"},
                                                       {"out", out + "/fig_pareto_" + metrics[k].id + "." + term},
                                                       {"term", term},
                                                       {"ecol", std::to_string(cols[k].first)},
                                                       {"ylabel", metrics[k].label + " [" + metrics[k].unit + "]"}});
            }
            std::vector<std::pair<std::string, std::string>> captions = {
                {"tradeoff.md", "every run (formulation, scheme, dt, mesh): wall time, frequency, maximum deflection, envelope loss and their errors against the Richardson-extrapolated reference (also .csv)"},
                {"front.md", "what accuracy costs: the cheapest run for each error level, per error"}};
            for (const Metric& m : metrics)
                captions.push_back({"fig_pareto_" + m.id + ".png", "wall time against " + m.label + ", log-log, the Pareto front highlighted (also .svg; the front's runs: front_" + m.id + ".csv)"});
            writeIndex("reports", "tradeoff", "make study-tradeoff", captions);
        }
        std::fprintf(stderr, "study_tradeoff: wrote %s/tradeoff.md and front.md\n", out.c_str());
    } catch (const std::exception& e) {
        std::cerr << "study_tradeoff: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
