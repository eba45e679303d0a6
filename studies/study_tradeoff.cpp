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
//
// The prose of the reports: studies/templates/tradeoff.md (with
// tradeoff_uncertainty.md) and tradeoff_front.md.
#include "io/signal.hpp"
#include "study.hpp"
#include <cmath>
#include <iostream>
#include <map>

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
// The formulations compared on every mesh.
const std::vector<Variant> variants = {{"displacement", "displacement", "", "coupled"},
                                       {"vp-normal-momentum", "velocity-pressure", "normal-momentum", "coupled"},
                                       {"vp-traction-balance", "velocity-pressure", "traction-balance", "coupled"}};
// The segregated loops on the coarse mesh: what the paper's algorithm costs
// and loses (displacement: loops to 1e-6; velocity-pressure: the paper's 2
// correctors and 4 outer loops).
const std::vector<Variant> segregated = {{"displacement-segregated", "displacement", "", "segregated"},
                                         {"vp-normal-momentum-segregated", "velocity-pressure", "normal-momentum", "segregated"}};
// Each segregated variant and the coupled one that solves the same discretisation.
const std::vector<std::pair<std::string, std::string>> segregatedPairs = {{"displacement-segregated", "displacement"},
                                                                          {"vp-normal-momentum-segregated", "vp-normal-momentum"}};
const char* const schemes[] = {"euler", "bdf2"};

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

// An error of the runs: its name in the file names, its label and unit, its
// field and its column in tradeoff.csv (the figures plot that column).
struct Metric {
    std::string id, label, unit;
    double Result::*err;
    std::string column;
};
const std::vector<Metric> metrics = {{"frequency", "frequency error", "%", &Result::errFrequency, "err_frequency_pct"},
                                     {"max", "maximum-deflection error", "%", &Result::errMax, "err_max_pct"},
                                     {"envelope", "envelope-loss error", "points", &Result::errEnvelope, "err_envelope_points"},
                                     {"all", "largest of the three", "%/points", &Result::errAll, "err_all"}};

// One formulation's values extrapolated to zero cell size at its reference dt.
struct Extrapolated {
    std::string variant;
    double dt;
    double f, m, e;     // order 2
    double pf, pm, pe;  // observed orders (NaN with two meshes)
    double fObs, mObs, eObs;
};

// The observed order of three meshes refined by 2.  Not converge(): it gives
// NaN unless the changes shrink monotonically, and this table prints the
// order as it comes (the envelope loss's is negative for one formulation).
double orderOfDifferences(double coarse, double mid, double fine) { return observedOrder(std::abs(coarse - mid), std::abs(mid - fine)); }

std::string num(double x, int d = 6) { return std::isfinite(x) ? fmt(x, d) : std::string(); }
std::string meshName(const std::pair<int, int>& m) { return std::to_string(m.first) + "x" + std::to_string(m.second); }
// A table only written as Markdown: its CSV names are its headers.
Table markdownTable(const std::vector<std::string>& headers) { return Table(headers, headers); }
// A block for a placeholder on a line of its own: the template gives the last newline.
std::string block(std::string s) {
    if (!s.empty() && s.back() == '\n') s.pop_back();
    return s;
}

// The study: its runs, their analysis, and one function per table or report.
class TradeoffStudy {
public:
    TradeoffStudy(std::string out, bool quick)
        : out(std::move(out)), quick(quick), runner(this->out + "/runs"),
          base(loadJson("studies/scenes/beam20x5.json")),
          meshes(quick ? std::vector<std::pair<int, int>>{{20, 5}, {40, 10}} : std::vector<std::pair<int, int>>{{40, 10}, {80, 20}, {160, 40}}),
          dts(quick ? std::vector<double>{1e-3, 3e-4} : std::vector<double>{1e-3, 3e-4, 1e-4, 3e-5, 1e-5}) {}

    void run(int jobsAtATime) {
        jobs = jobsAtATime;
        runner.runAll(plan(), jobs);
        analyseRuns();
        reference();
        errors();
        for (const Metric& m : metrics) fronts[m.id] = front(m.err);
        // Every text first, so that a missing template writes nothing.
        const std::string csv = runsCsv(), md = tradeoffReport(), fm = frontReport();
        makeDirectories(out);
        writeFileAtomically(out + "/tradeoff.csv", csv);
        writeFileAtomically(out + "/tradeoff.md", md);
        writeFileAtomically(out + "/front.md", fm);
        frontCsvs();
        if (!quick) figuresAndIndex();
        std::fprintf(stderr, "study_tradeoff: wrote %s/tradeoff.md and front.md\n", out.c_str());
    }

private:
    static constexpr double T = 0.801;  // a whole number of steps of every dt (3e-4 s included)
    const std::string out;
    const bool quick;
    int jobs = 1;  // runs at a time (the report says so beside the wall times)
    Runner runner;
    const json base;
    const std::vector<std::pair<int, int>> meshes;  // refined by 2
    const std::vector<double> dts;                  // the smallest last
    std::vector<Result> results;                    // one per run, in the order of the run list
    std::vector<Extrapolated> ex;                   // one per variant; the reference first
    std::map<std::string, double> uncertainty;      // the reference's, by metric id
    std::map<std::string, std::vector<const Result*>> fronts;  // by metric id

    // Every run: each variant x scheme x dt on every mesh, then the segregated
    // loops on the coarsest mesh; results gets the matching rows.
    std::vector<Run> plan() {
        std::vector<Run> runs;
        for (const auto& [nx, ny] : meshes)
            for (const Variant& v : variants)
                for (const char* scheme : schemes)
                    for (double dt : dts) runs.push_back(add(v, scheme, dt, nx, ny));
        for (const Variant& v : segregated)
            for (const char* scheme : schemes)
                for (double dt : dts) runs.push_back(add(v, scheme, dt, meshes.front().first, meshes.front().second));
        return runs;
    }
    Run add(const Variant& v, const char* scheme, double dt, int nx, int ny) {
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
        r.mesh = meshName({nx, ny});
        r.dt = dt;
        r.name = v.id + "-" + scheme + "-dt" + fmt(dt, 2) + "-" + r.mesh;
        results.push_back(r);
        return {r.name, j};
    }

    // Each run's wall time, and its signal unless it diverged.
    void analyseRuns() {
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
    }
    const Result& find(const std::string& variant, const char* scheme, double dt, int nx) const {
        for (const Result& r : results)
            if (r.variant == variant && r.scheme == scheme && r.dt == dt && r.nx == nx) return r;
        throw InputError("study_tradeoff: no run " + variant + " " + scheme);
    }

    // The smallest dt whose BDF2 runs ran to the end on every mesh (the
    // normal-momentum condition diverges at the smallest steps).
    double referenceDt(const Variant& v) const {
        for (auto it = dts.rbegin(); it != dts.rend(); ++it) {
            bool ok = true;
            for (const auto& m : meshes) ok = ok && std::isfinite(find(v.id, "bdf2", *it, m.first).frequency);
            if (ok) return *it;
        }
        return dts.back();
    }
    // Richardson from the two finest meshes with order 2, and with the
    // observed order of the three finest when there are three.
    Extrapolated extrapolate(const Variant& v) const {
        const size_t nm = meshes.size();
        const double dtRef = referenceDt(v);
        const Result& c = find(v.id, "bdf2", dtRef, meshes[nm - 2].first);
        const Result& f = find(v.id, "bdf2", dtRef, meshes[nm - 1].first);
        Extrapolated e{v.id, dtRef, richardson(c.frequency, f.frequency, 2), richardson(c.maxDeflection, f.maxDeflection, 2),
                       richardson(c.envelopeLoss, f.envelopeLoss, 2), NAN, NAN, NAN, NAN, NAN, NAN};
        if (nm >= 3) {
            const Result& cc = find(v.id, "bdf2", dtRef, meshes[nm - 3].first);
            e.pf = orderOfDifferences(cc.frequency, c.frequency, f.frequency);
            e.pm = orderOfDifferences(cc.maxDeflection, c.maxDeflection, f.maxDeflection);
            e.pe = orderOfDifferences(cc.envelopeLoss, c.envelopeLoss, f.envelopeLoss);
            e.fObs = richardson(c.frequency, f.frequency, e.pf);
            e.mObs = richardson(c.maxDeflection, f.maxDeflection, e.pm);
            e.eObs = richardson(c.envelopeLoss, f.envelopeLoss, e.pe);
        }
        return e;
    }
    // The reference (the displacement formulation's extrapolation), each
    // formulation's beside it, and the reference's own uncertainty: order 2
    // against the observed order.
    void reference() {
        for (const Variant& v : variants) ex.push_back(extrapolate(v));
        const Extrapolated& ref = ex.front();
        const double uF = std::isfinite(ref.fObs) ? 100 * std::abs(ref.fObs / ref.f - 1) : NAN;
        const double uM = std::isfinite(ref.mObs) ? 100 * std::abs(ref.mObs / ref.m - 1) : NAN;
        const double uE = std::isfinite(ref.eObs) ? std::abs(ref.eObs - ref.e) : NAN;
        uncertainty = {{"frequency", uF}, {"max", uM}, {"envelope", uE}, {"all", std::max({uF, uM, uE})}};
    }

    // Each run's errors against the reference: relative [%] for the frequency
    // and the maximum, percentage points for the envelope loss.
    void errors() {
        const Extrapolated& ref = ex.front();
        for (Result& r : results) {
            if (r.diverged || !std::isfinite(r.frequency)) continue;
            r.errFrequency = 100 * std::abs(r.frequency / ref.f - 1);
            r.errMax = 100 * std::abs(r.maxDeflection / ref.m - 1);
            r.errEnvelope = std::abs(r.envelopeLoss - ref.e);
            r.errAll = std::max({r.errFrequency, r.errMax, r.errEnvelope});
        }
    }

    // Pareto front of (wall, error): sorted by wall time, each run that has a
    // smaller error than every faster one.
    std::vector<const Result*> front(double Result::*err) const {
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
    }
    bool onFront(const Metric& m, const Result& r) const {
        const auto& f = fronts.at(m.id);
        return std::find(f.begin(), f.end(), &r) != f.end();
    }

    // tradeoff.csv: every run with full digits, its errors and its place on each front.
    static std::vector<std::string> csvColumns() {
        return {"run", "variant", "formulation", "strategy", "scheme", "dt_s", "mesh", "nx", "ny", "wall_s", "frequency_hz", "max_deflection_m",
                "envelope_loss_pct", "err_frequency_pct", "err_max_pct", "err_envelope_points", "err_all", "front_frequency", "front_max",
                "front_envelope", "front_all", "note"};
    }
    std::string runsCsv() const {
        Table t{csvColumns(), csvColumns()};
        for (const Result& r : results) {
            const bool seg = r.variant.find("segregated") != std::string::npos;
            std::vector<std::string> row{r.name, r.variant, r.variant.rfind("vp", 0) == 0 ? "velocity-pressure" : "displacement",
                                         seg ? "segregated" : "coupled", r.scheme, fmt(r.dt, 3), r.mesh, std::to_string(r.nx),
                                         std::to_string(r.ny), num(r.wall, 5), num(r.frequency, 8), num(r.maxDeflection, 8),
                                         num(r.envelopeLoss), num(r.errFrequency), num(r.errMax), num(r.errEnvelope), num(r.errAll)};
            for (const Metric& m : metrics) row.push_back(onFront(m, r) ? "1" : "0");
            row.push_back(r.note);
            t.add(row);
        }
        return t.csv();
    }

    // The reference and each formulation's extrapolation.
    std::string referenceTable() const {
        Table t = markdownTable({"formulation", "dt [s]", "frequency [Hz]", "max deflection [m]", "envelope loss %",
                                 "observed orders (f, max, loss)", "with observed order (f, max, loss)"});
        for (const Extrapolated& e : ex)
            t.add({e.variant, fmt(e.dt, 2), fmt(e.f, 7), fmt(e.m, 6), fmt(e.e, 4),
                   std::isfinite(e.pf) ? fmt(e.pf, 3) + ", " + fmt(e.pm, 3) + ", " + fmt(e.pe, 3) : "",
                   std::isfinite(e.fObs) ? fmt(e.fObs, 7) + ", " + fmt(e.mObs, 6) + ", " + fmt(e.eObs, 4) : ""});
        return t.markdown();
    }
    // The uncertainty paragraphs, after a blank line; nothing with two meshes
    // (no observed order).
    std::string uncertaintyNote() const {
        if (!std::isfinite(uncertainty.at("frequency"))) return "";
        return "\n" + fillTemplate("studies/templates/tradeoff_uncertainty.md", {{"u_frequency", fmt(uncertainty.at("frequency"), 2)},
                                                                                  {"u_max", fmt(uncertainty.at("max"), 2)},
                                                                                  {"u_envelope", fmt(uncertainty.at("envelope"), 2)}});
    }
    // The splitting error: the segregated loops against the coupled solve of
    // the same discretisation (same mesh, scheme, dt), beside the cost.  Not a
    // Table: a diverged row leaves its empty cells as "| |", not "|  |".
    std::string segregatedTable() const {
        std::ostringstream md;
        md << "| formulation | scheme | dt [s] | f: segregated - coupled [%] | max [%] | envelope loss [points] | wall segregated / coupled |\n"
              "|---|---|---|---|---|---|---|\n";
        for (const auto& [segId, coupledId] : segregatedPairs)
            for (const char* scheme : schemes)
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
        return md.str();
    }
    std::string allRunsTable() const {
        Table t = markdownTable({"run", "wall [s]", "f [Hz]", "max [m]", "loss %", "f err %", "max err %", "loss err [points]"});
        for (const Result& r : results)
            t.add({r.name, fmt(r.wall, 3), r.diverged ? "**diverged**" : num(r.frequency, 6), num(r.maxDeflection, 5), num(r.envelopeLoss, 3),
                   num(r.errFrequency, 3), num(r.errMax, 3), num(r.errEnvelope, 3)});
        return t.markdown();
    }
    // tradeoff.md: the prose (studies/templates/tradeoff.md) with the tables.
    std::string tradeoffReport() const {
        const size_t nm = meshes.size();
        return fillTemplate("studies/templates/tradeoff.md",
                            {{"T", fmt(T, 6)},
                             {"timing", jobs > 1 ? std::to_string(jobs) + " runs at a time on 2 cores" : "one run at a time, one core"},
                             {"reference_dt", fmt(ex.front().dt, 3)},
                             {"mesh_coarse", meshName(meshes[nm - 2])},
                             {"mesh_fine", meshName(meshes[nm - 1])},
                             {"reference_table", block(referenceTable())},
                             {"uncertainty", uncertaintyNote()},
                             {"segregated_mesh", meshName(meshes.front())},
                             {"segregated_table", block(segregatedTable())},
                             {"all_runs_table", block(allRunsTable())}});
    }

    // For each error level, the fastest run whose error is at or below it (the
    // front read at that level), and the front itself.
    std::string cheapestSection(const Metric& m) const {
        const std::vector<double> levels = {10, 3, 1, 0.3, 0.1, 0.03, 0.01};
        const std::vector<const Result*>& f = fronts.at(m.id);
        const double u = uncertainty.at(m.id);
        Table t = markdownTable({"error at most", "run", "wall [s]", "its error"});
        for (double level : levels) {
            const Result* best = nullptr;
            for (const Result* r : f)
                if (r->*m.err <= level) {
                    best = r;
                    break;
                }
            const bool unresolved = std::isfinite(u) && level < u;
            t.add({fmt(level, 3) + (unresolved ? " (below the reference's uncertainty, " + fmt(u, 2) + ")" : ""), best ? best->name : "-",
                   best ? fmt(best->wall, 3) : "", best ? fmt(best->*m.err, 3) : ""});
        }
        std::ostringstream s;
        s << "## " << m.label << " [" << m.unit << "]\n\n" << t.markdown() << "\nThe front (" << f.size() << " runs): ";
        for (size_t i = 0; i < f.size(); ++i) s << (i ? ", " : "") << f[i]->name << " (" << fmt(f[i]->wall, 3) << " s, " << fmt(f[i]->*m.err, 3) << ")";
        s << "\n";
        return s.str();
    }
    // front.md: the prose (studies/templates/tradeoff_front.md) with one
    // section per error, a blank line after each (the file has always ended
    // in one).
    std::string frontReport() const {
        std::string sections;
        for (const Metric& m : metrics) sections += (sections.empty() ? "" : "\n") + cheapestSection(m);
        return fillTemplate("studies/templates/tradeoff_front.md", {{"T", fmt(T, 6)}, {"fronts", sections}});
    }
    // front_<metric>.csv: the front's runs in order of wall time (the figures' staircase).
    void frontCsvs() const {
        for (const Metric& m : metrics) {
            Table t{{"wall_s", "error", "run"}, {"wall_s", "error", "run"}};
            for (const Result* r : fronts.at(m.id)) t.add({fmt(r->wall, 6), fmt(r->*m.err, 6), r->name});
            writeFileAtomically(out + "/front_" + m.id + ".csv", t.csv());
        }
    }

    // One figure per error (its column of tradeoff.csv against the wall
    // time), and the captions for reports/index.md.
    void figuresAndIndex() const {
        const std::vector<std::string> columns = csvColumns();
        for (const Metric& m : metrics) {
            const size_t ecol = std::find(columns.begin(), columns.end(), m.column) - columns.begin() + 1;  // gnuplot counts from 1
            for (const char* term : {"png", "svg"})
                gnuplot("studies/plot_pareto.gp", {{"data", out + "/tradeoff.csv"},
                                                   {"front", out + "/front_" + m.id + ".csv"},
                                                   {"out", out + "/fig_pareto_" + m.id + "." + term},
                                                   {"term", term},
                                                   {"ecol", std::to_string(ecol)},
                                                   {"ylabel", m.id == "all" ? std::string("largest of the three errors [% or points]")
                                                                            : m.label + " [" + m.unit + "]"},
                                                   {"title", "Accuracy against cost: the " + (m.id == "all" ? std::string("largest of the three errors") : m.label) +
                                                                 " of every run"}});
        }
        std::vector<std::pair<std::string, std::string>> captions = {
            {"tradeoff.md", "every run (formulation, scheme, dt, mesh): wall time, frequency, maximum deflection, envelope loss and their errors against the Richardson-extrapolated reference (also .csv)"},
            {"front.md", "what accuracy costs: the cheapest run for each error level, per error"}};
        for (const Metric& m : metrics)
            captions.push_back({"fig_pareto_" + m.id + ".png", "wall time against " + m.label + ", log-log, the Pareto front highlighted (also .svg; the front's runs: front_" + m.id + ".csv)"});
        writeIndex(out, "reports", "tradeoff", "make study-tradeoff", captions);
    }
};

}  // namespace

int main(int argc, char** argv) { return studyMain<TradeoffStudy>(argc, argv, "study_tradeoff", usage, "reports/tradeoff"); }
