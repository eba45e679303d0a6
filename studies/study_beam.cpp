// study_beam: the paper's Table 2 and Figures 8-9 regenerated.
//
// Sample runs:
//   make study-beam                 (builds, then runs this)
//   build/study_beam --help
//
// The three cantilevers of Table 2 (5 m high; 10, 20, 40 m long; constant
// dx = 0.5 m: meshes 20x10, 40x10, 80x10) at the paper's settings: the
// velocity-pressure formulation with the paper's pressure condition
// (normal momentum), BDF2, dt = 1e-4 s, 2 PISO correctors and 4 outer loops,
// run for 6 periods of the Euler-Bernoulli frequency.  Plane strain: the
// paper does not say, but its predicted values match plane strain and not
// plane stress (see reports/beam/README.md).
#include "beam.hpp"
#include "study.hpp"
#include <cmath>
#include <cstring>
#include <iostream>
#include <map>

using namespace unifsi;
using namespace unifsi::study;

namespace {

struct Beam {
    std::string id;   // 10x5 ...
    double L;
    double paperMax, paperFreq;  // Table 2, "Predicted"
    double analyticMax, analyticFreq;
};

const char* usage = R"(study_beam - the paper's Table 2 (three beams) and Figures 8-9

Usage: study_beam [--out DIR] [--quick] [--jobs N]
  --out DIR   where to write (default reports/beam)
  --quick     a short, coarse version (for the tests): 1.4 periods, dt = 5e-4 s, half the cells
  --jobs N    N runs at a time, each in its own process (default 1)
Writes table2.csv/.md/.tex, fig8_beam10x5.{png,svg,csv}, fig9_beam40x5.{png,svg,csv},
README.md, and the runs under DIR/runs/; regenerates reports/index.md.
Runs whose scene and program version are unchanged are not rerun.
)";

std::string extName(const char* kind, const std::string& beam, const char* plane, int ny) {
    return std::string("ext-") + kind + "-" + beam + "-" + plane + "-ny" + std::to_string(ny);
}

// The study: plan the runs, run (or reuse) them, then one function per report
// file.  The tables' prose: studies/templates/beam_table2.md and
// beam_table2_extended.md; the README's: studies/templates/beam.md.
class BeamStudy {
public:
    BeamStudy(std::string out, bool quick)
        : out(std::move(out)), quick(quick), runner(this->out + "/runs"),
          staticNy(quick ? std::vector<int>{2, 4, 8} : std::vector<int>{10, 20, 40, 80}),
          transientNy(quick ? std::vector<int>{2, 4, 8} : std::vector<int>{10, 20, 40}) {
        for (Beam& b : beams) {
            // The paper's analytic values: Eq. 19 (2 delta, the maximum of a step
            // response) and Eq. 20, both with the plane-stress E as printed.
            b.analyticMax = 2 * analytic::cantileverEndDeflection(tau, b.L, h, E, nu);
            b.analyticFreq = analytic::eulerBernoulliFrequency(E, rho, b.L, h);
        }
    }

    void run(int jobs) {
        std::vector<Run> runs = table2Runs();
        const std::vector<Run> extended = extendedRuns(), pictures = pictureRuns(), vp = vpRuns();
        runs.insert(runs.end(), extended.begin(), extended.end());
        runs.insert(runs.end(), pictures.begin(), pictures.end());
        runs.insert(runs.end(), vp.begin(), vp.end());
        makeDirectories(out + "/runs");
        runner.runAll(runs, jobs);
        table2 = std::vector<Run>(runs.begin(), runs.begin() + beams.size());
        writeTable2();
        writeExtendedTable();
        writeCellPressureTables();
        writeTipFigures();
        writePictures(pictures);
        writeReadme();
    }

private:
    const double E = 4e9, nu = 0.3, rho = 1450, h = 5, tau = 1e6;
    const std::string out;
    const bool quick;
    Runner runner;
    std::vector<Beam> beams = {{"10x5", 10, 0.0866, 11.64, 0, 0}, {"20x5", 20, 0.62, 3.32, 0, 0}, {"40x5", 40, 4.72, 0.86, 0, 0}};
    // The extended table: static deflection and the mesh's fundamental frequency
    // on four meshes, the step-response maximum on three.
    const std::vector<int> staticNy, transientNy;
    std::vector<Run> table2;            // the paper's runs, one per beam
    std::map<std::string, double> rich;  // Richardson values by beam, plane and quantity

    // 1. The three beams at the paper's settings, which ship as scenes (the
    //    velocity-pressure formulation, normal momentum, 2 correctors x 4 outer
    //    loops, BDF2, dt = 1e-4 s), for 6 periods.
    std::vector<Run> table2Runs() const {
        std::vector<Run> runs;
        for (const Beam& b : beams) {
            json scene = loadJson("studies/scenes/beam" + b.id + "_vp.json");
            scene["solver"] = solverOf("segregated");  // the paper's algorithm: its fixed loops
            double end = std::ceil(6.0 / b.analyticFreq * 10) / 10;  // 6 periods, to 0.1 s
            double dt = 1e-4;
            if (quick) {  // just over one period (two up-crossings), coarse
                end = std::ceil(1.4 / b.analyticFreq * 10) / 10;
                dt = 5e-4;
                scene["mesh"]["nx"] = scene["mesh"]["nx"].get<int>() / 2;
                scene["mesh"]["ny"] = 5;
            }
            scene["time"] = {{"scheme", "bdf2"}, {"dt", dt}, {"end", end}};
            scene["output"] = {{"probe_every", 10}};
            runs.push_back({"beam" + b.id, scene});
        }
        return runs;
    }

    // 1b. The displacement formulation (coupled: the converged answer of each
    //     mesh) on meshes refined by 2 from dx = 0.5 m, in both planes.
    std::vector<Run> extendedRuns() const {
        std::vector<Run> runs;
        for (const Beam& b : beams)
            for (const char* plane : {"stress", "strain"}) {
                json base = loadJson("studies/scenes/beam" + b.id + ".json");
                base["plane"] = plane;
                base["solver"] = {{"strategy", "coupled"}};
                const int nx10 = base["mesh"]["nx"].get<int>();
                for (int ny : staticNy) {
                    json j = base;
                    j["mesh"]["nx"] = nx10 * ny / 10;
                    j["mesh"]["ny"] = ny;
                    j["time"] = {{"scheme", "static"}};
                    j["output"] = {{"fundamental_frequency", true}};
                    runs.push_back({extName("static", b.id, plane, ny), j});
                }
                const double dt = transientDt(b);
                const long steps = transientSteps(b, quick ? 0.8 : 2.5);
                for (int ny : transientNy) {
                    json j = base;
                    j["mesh"]["nx"] = nx10 * ny / 10;
                    j["mesh"]["ny"] = ny;
                    j["time"] = {{"scheme", "bdf2"}, {"dt", dt}, {"end", steps * dt}};
                    j["output"] = {{"probe_every", 5}};
                    runs.push_back({extName("transient", b.id, plane, ny), j});
                }
            }
        return runs;
    }

    // The extended table's step responses: BDF2 at ~1000 steps per period of
    // the fundamental (period error ~(omega dt)^2/12 = 3e-6), for `periods`
    // periods of the Euler-Bernoulli frequency.
    double transientDt(const Beam& b) const {
        return quick ? 5e-4 * b.L / 20 : (b.L == 10 ? 7.5e-5 : b.L == 20 ? 3e-4 : 1.2e-3);
    }
    long transientSteps(const Beam& b, double periods) const {
        return std::lround(std::ceil(periods / b.analyticFreq / transientDt(b)));
    }
    std::string beamOf(const std::string& runName) const {
        for (const Beam& b : beams)
            if (runName.find("-" + b.id + "-") != std::string::npos) return b.id;
        throw std::runtime_error("study_beam: no beam in run name " + runName);
    }
    const Beam& beam(const std::string& id) const {
        for (const Beam& b : beams)
            if (b.id == id) return b;
        throw std::runtime_error("study_beam: no beam " + id);
    }

    // 1d. The energy-stable closure (pressure_bc "cell-pressure", issue 19):
    //     the paper's runs with it, and the velocity-pressure formulation's own
    //     converged answers on the extended table's meshes (coupled: static
    //     deflection on four, the step response's maximum and frequency on three).
    std::vector<Run> vpRuns() const {
        std::vector<Run> runs;
        for (const Run& r : table2Runs()) {
            json j = r.scene;
            j["pressure_bc"] = "cell-pressure";
            runs.push_back({r.name + "-cell-pressure", j});
        }
        for (const Run& r : extendedRuns()) {
            json j = r.scene;
            j["formulation"] = "velocity-pressure";
            j["pressure_bc"] = "cell-pressure";
            j["output"].erase("fundamental_frequency");  // the displacement formulation's only
            // The step responses over 6 periods: the frequency from 5 crossings
            // (the maximum is taken over the displacement runs' 2.5 periods).
            if (r.name.rfind("ext-transient", 0) == 0) {
                const Beam& b = beam(beamOf(r.name));
                j["time"]["end"] = transientSteps(b, quick ? 2.2 : 6) * transientDt(b);
            }
            runs.push_back({"vp" + r.name, j});
        }
        return runs;
    }

    // 1c. The pictures: the 20x5 beam over its first half period in both
    //     formulations (and both pressure conditions), VTK frames every
    //     2.5 ms; the 40x5 beam over two periods.
    std::vector<Run> pictureRuns() const {
        std::vector<Run> runs;
        const double dtp = quick ? 5e-4 : 1e-4;
        auto picture = [&](const std::string& name, json j, double end, long framesEvery) {
            if (quick) j["mesh"]["nx"] = j["mesh"]["nx"].get<int>() / 2, j["mesh"]["ny"] = 5;
            j["time"] = {{"scheme", "bdf2"}, {"dt", dtp}, {"end", end}};
            j["output"] = {{"probe_every", 5}, {"fields_every", std::max(1L, framesEvery)}};
            runs.push_back({name, j});
        };
        json disp = loadJson("studies/scenes/beam20x5.json");
        disp["solver"] = {{"strategy", "coupled"}};
        picture("picture-20x5-displacement", disp, 0.4, std::lround(2.5e-3 / dtp));
        json nm = loadJson("studies/scenes/beam20x5_vp.json");
        nm["solver"] = solverOf("segregated");
        picture("picture-20x5-vp-normal-momentum", nm, 0.4, std::lround(2.5e-3 / dtp));
        json tb = nm;
        tb["pressure_bc"] = "traction-balance";
        picture("picture-20x5-vp-traction-balance", tb, 0.4, std::lround(2.5e-3 / dtp));
        json longBeam = loadJson("studies/scenes/beam40x5.json");
        longBeam["solver"] = {{"strategy", "coupled"}};
        picture("picture-40x5-displacement", longBeam, 2.4, std::lround(2.4e-2 / dtp));
        return runs;
    }

    // The tip's maximum and frequency of one of the paper's runs.
    struct Tip { double max, frequency; };
    Tip tipOf(size_t beam) const {
        const json s = runner.summary(table2[beam].name);
        const json& tip = s["probes"]["tip"]["y"];
        return {tip["max"].get<double>(), tip["frequency_hz"].is_number() ? tip["frequency_hz"].get<double>() : std::nan("")};
    }

    // 3. Table 2: predicted against analytic, beside the paper's predicted values.
    void writeTable2() const {
        std::ostringstream csv, md, tex, wall;
        csv << "beam,mesh,analytic_max_m,paper_max_m,predicted_max_m,max_diff_pct,analytic_freq_hz,paper_freq_hz,"
               "predicted_freq_hz,freq_diff_pct\n";
        tex << "% Table 2 regenerated by study_beam (unifsi " << unifsiVersion() << ")\n"
            << "\\begin{tabular}{llrrrrrrrr}\n\\hline\nBeam & Mesh & \\multicolumn{4}{c}{Max. displacement [m]} & "
               "\\multicolumn{4}{c}{Frequency [Hz]} \\\\\n & & Analytic & Paper & Predicted & Diff.\\,\\% & Analytic & "
               "Paper & Predicted & Diff.\\,\\% \\\\\n\\hline\n";
        for (size_t i = 0; i < beams.size(); ++i) {
            const Beam& b = beams[i];
            const Tip t = tipOf(i);
            double dmax = std::abs(t.max - b.analyticMax) / b.analyticMax * 100;
            double df = std::abs(t.frequency - b.analyticFreq) / b.analyticFreq * 100;
            double paperDmax = std::abs(b.paperMax - b.analyticMax) / b.analyticMax * 100;
            double paperDf = std::abs(b.paperFreq - b.analyticFreq) / b.analyticFreq * 100;
            std::string mesh = std::to_string(table2[i].scene["mesh"]["nx"].get<int>()) + "x" +
                               std::to_string(table2[i].scene["mesh"]["ny"].get<int>());
            csv << b.id << ',' << mesh << ',' << fmt(b.analyticMax, 6) << ',' << b.paperMax << ',' << fmt(t.max, 6) << ','
                << fmt(dmax, 4) << ',' << fmt(b.analyticFreq, 6) << ',' << b.paperFreq << ',' << fmt(t.frequency, 6) << ','
                << fmt(df, 4) << '\n';
            md << "| " << b.id << " | " << mesh << " | " << fmt(b.analyticMax) << " | " << b.paperMax << " | "
               << fmt(t.max) << " | " << fmt(dmax, 3) << " | " << fmt(paperDmax, 3) << " | " << fmt(b.analyticFreq)
               << " | " << b.paperFreq << " | " << fmt(t.frequency) << " | " << fmt(df, 3) << " | " << fmt(paperDf, 3) << " |\n";
            tex << b.id << " & " << mesh << " & " << fmt(b.analyticMax) << " & " << b.paperMax << " & " << fmt(t.max)
                << " & " << fmt(dmax, 3) << " & " << fmt(b.analyticFreq) << " & " << b.paperFreq << " & " << fmt(t.frequency)
                << " & " << fmt(df, 3) << " \\\\\n";
        }
        tex << "\\hline\n\\end{tabular}\n";
        for (size_t i = 0; i < table2.size(); ++i)
            wall << (i ? ", " : "") << table2[i].name << " " << fmt(runner.summary(table2[i].name)["wall_time_s"].get<double>(), 3);
        writeFileAtomically(out + "/table2.csv", csv.str());
        writeFileAtomically(out + "/table2.md",
                            fillTemplate("studies/templates/beam_table2.md", {{"rows", md.str()}, {"wall_times", wall.str()}}));
        writeFileAtomically(out + "/table2.tex", tex.str());
    }

    // 3b. The extended table: each quantity on the refined meshes, Richardson,
    //     beam theory and Timoshenko in the same plane.
    void writeExtendedTable() {
        std::ostringstream ecsv, rows;
        ecsv << "beam,plane,quantity,dx0_m,value_dx0,value_dx0_2,value_dx0_4,value_dx0_8,finest_change_pct,observed_order,"
                "richardson,beam_theory,timoshenko,paper_predicted,coarse_error_pct,theory_error_pct\n";
        for (const Beam& b : beams)
            for (const char* plane : {"stress", "strain"}) {
                const bool strain = std::strcmp(plane, "strain") == 0;
                const analytic::PlaneMaterial pm = strain ? analytic::planeStrainEquivalent(E, nu) : analytic::PlaneMaterial{E, nu};
                const double delta = analytic::cantileverEndDeflection(tau, b.L, h, pm.E, pm.nu);
                const double fEB = analytic::eulerBernoulliFrequency(pm.E, rho, b.L, h);
                const double fT = analytic::timoshenkoFrequency(pm.E, pm.nu, rho, b.L, h, analytic::cowperShearCoefficient(pm.nu));
                std::vector<double> st, fr, mx;
                for (int ny : staticNy) {
                    json sum = runner.summary(extName("static", b.id, plane, ny));
                    st.push_back(sum["probes"]["tip"]["y"]["final"].get<double>());
                    fr.push_back(sum["fundamental_frequency_hz"].get<double>());
                }
                for (int ny : transientNy)
                    mx.push_back(runner.summary(extName("transient", b.id, plane, ny))["probes"]["tip"]["y"]["max"].get<double>());
                struct Q { const char* name; Convergence c; double theory, timo, paper; };
                const std::vector<Q> qs = {{"static_m", converge(st), delta, NAN, NAN},
                                           {"max_m", converge(mx), 2 * delta, NAN, b.paperMax},
                                           {"freq_hz", converge(fr), fEB, fT, b.paperFreq}};
                for (const Q& q : qs) {
                    rich[b.id + plane + q.name] = q.c.richardson;
                    const double coarseErr = 100 * (q.c.v[0] / q.c.richardson - 1), theoryErr = 100 * (q.theory / q.c.richardson - 1);
                    auto val = [&](size_t k, int d) { return k < q.c.v.size() ? fmt(q.c.v[k], d) : std::string(); };
                    auto num = [](double x, int d) { return std::isfinite(x) ? fmt(x, d) : std::string(); };
                    ecsv << b.id << ',' << plane << ',' << q.name << ',' << fmt(5.0 / staticNy[0]) << ',' << val(0, 7) << ','
                         << val(1, 7) << ',' << val(2, 7) << ',' << val(3, 7) << ',' << num(q.c.change, 4) << ','
                         << num(q.c.order, 3) << ',' << num(q.c.richardson, 7) << ',' << fmt(q.theory, 7) << ','
                         << num(q.timo, 7) << ',' << num(q.paper, 4) << ',' << num(coarseErr, 4) << ',' << num(theoryErr, 4) << '\n';
                    rows << "| " << b.id << " | " << plane << " | " << q.name << " | " << val(0, 5) << " | " << val(1, 5) << " | "
                         << val(2, 5) << " | " << val(3, 5) << " | " << num(q.c.change, 2) << " | " << num(q.c.order, 3) << " | "
                         << num(q.c.richardson, 5) << " | " << fmt(q.theory, 5) << " | " << num(q.timo, 5) << " | "
                         << num(q.paper, 4) << " | " << num(coarseErr, 3) << " | " << num(theoryErr, 3) << " |\n";
                }
            }
        writeFileAtomically(out + "/table2_extended.csv", ecsv.str());
        writeFileAtomically(out + "/table2_extended.md",
                            fillTemplate("studies/templates/beam_table2_extended.md",
                                         {{"dx0", fmt(5.0 / staticNy[0])},
                                          {"static_meshes", std::to_string(staticNy.size())},
                                          {"transient_meshes", std::to_string(transientNy.size())},
                                          {"rows", rows.str()},
                                          {"decomposition", decomposition()}}));
    }

    // How the paper's difference (its predicted against Eqs. 19-20 as printed,
    // plane stress) factors: predicted/analytic = (coarse mesh/converged, strain)
    // x (converged strain/converged stress) x (converged stress/beam theory, stress).
    std::string decomposition() const {
        std::ostringstream d;
        for (size_t i = 0; i < beams.size(); ++i) {
            const Beam& b = beams[i];
            const Tip t = tipOf(i);
            for (const char* q : {"max_m", "freq_hz"}) {
                const bool isMax = std::strcmp(q, "max_m") == 0;
                const double analyticV = isMax ? b.analyticMax : b.analyticFreq, paperV = isMax ? b.paperMax : b.paperFreq;
                const double ours = isMax ? t.max : t.frequency;
                const double rs = rich.at(b.id + "stress" + q), rn = rich.at(b.id + "strain" + q);
                const double nearStrain = std::abs(paperV - rn), nearStress = std::abs(paperV - rs);
                d << "| " << b.id << " | " << q << " | " << fmt(100 * (paperV / analyticV - 1), 3) << " | "
                  << fmt(100 * (ours / analyticV - 1), 3) << " | " << fmt(100 * (ours / rn - 1), 3) << " | "
                  << fmt(100 * (rn / rs - 1), 3) << " | " << fmt(100 * (rs / analyticV - 1), 3) << " | "
                  << (nearStrain < nearStress ? "strain" : "stress") << " (" << fmt(100 * (paperV / rn - 1), 2)
                  << "% from strain, " << fmt(100 * (paperV / rs - 1), 2) << "% from stress) |\n";
            }
        }
        return d.str();
    }

    // A summary's number, NaN where the run had none (a frequency needs two crossings).
    static double numberOr(const json& x) { return x.is_number() ? x.get<double>() : std::nan(""); }

    // 3c. The cell-pressure closure: Table 2's runs with it against the paper's
    //     normal momentum, and its converged values against the displacement
    //     formulation's (the extended table; issue 19 asks 0.1%).
    void writeCellPressureTables() const {
        std::ostringstream csv, t2, ext;
        csv << "table,beam,plane,quantity,value_dx0,value_dx0_2,value_dx0_4,value_dx0_8,observed_order,richardson,"
               "displacement_richardson,difference_pct,normal_momentum,change_pct\n";
        for (size_t i = 0; i < beams.size(); ++i) {
            const Beam& b = beams[i];
            const Tip nm = tipOf(i);
            const json tip = runner.summary(table2[i].name + "-cell-pressure")["probes"]["tip"]["y"];
            const double mx = tip["max"].get<double>(), fr = numberOr(tip["frequency_hz"]);
            t2 << "| " << b.id << " | " << fmt(nm.max, 5) << " | " << fmt(mx, 5) << " | " << fmt(100 * (mx / nm.max - 1), 3) << " | "
               << fmt(nm.frequency, 5) << " | " << fmt(fr, 5) << " | " << fmt(100 * (fr / nm.frequency - 1), 3) << " |\n";
            csv << "table2," << b.id << ",strain,max_m," << fmt(mx, 7) << ",,,,,,,," << fmt(nm.max, 7) << ','
                << fmt(100 * (mx / nm.max - 1), 4) << '\n';
            csv << "table2," << b.id << ",strain,freq_hz," << fmt(fr, 7) << ",,,,,,,," << fmt(nm.frequency, 7) << ','
                << fmt(100 * (fr / nm.frequency - 1), 4) << '\n';
        }
        for (const Beam& b : beams)
            for (const char* plane : {"stress", "strain"}) {
                std::vector<double> st, mx, fr;
                for (int ny : staticNy) st.push_back(runner.summary("vp" + extName("static", b.id, plane, ny))["probes"]["tip"]["y"]["final"].get<double>());
                const double window = transientSteps(b, quick ? 0.8 : 2.5) * transientDt(b) * (1 + 1e-9);
                for (int ny : transientNy) {
                    const std::string name = "vp" + extName("transient", b.id, plane, ny);
                    fr.push_back(numberOr(runner.summary(name)["probes"]["tip"]["y"]["frequency_hz"]));
                    const Series p = runner.probes(name);
                    double m = -INFINITY;
                    for (size_t k = 0; k < p.t.size() && p.t[k] <= window; ++k) m = std::max(m, p.column("tip_y")[k]);
                    mx.push_back(m);
                }
                for (const auto& qc : {std::pair{"static_m", converge(st)}, {"max_m", converge(mx)}, {"freq_hz", converge(fr)}}) {
                    // Named, not a structured binding: the lambdas below capture c (C++17 lets clang refuse a binding).
                    const auto& q = qc.first;
                    const auto& c = qc.second;
                    const double ref = rich.at(b.id + plane + q), diff = 100 * (c.richardson / ref - 1);
                    auto val = [&](size_t k, int d) { return k < c.v.size() ? fmt(c.v[k], d) : std::string(); };
                    auto num = [](double x, int d) { return std::isfinite(x) ? fmt(x, d) : std::string(); };
                    ext << "| " << b.id << " | " << plane << " | " << q << " | " << val(0, 5) << " | " << val(1, 5) << " | " << val(2, 5)
                        << " | " << val(3, 5) << " | " << num(c.order, 3) << " | " << num(c.richardson, 5) << " | " << fmt(ref, 5) << " | "
                        << num(diff, 3) << " |\n";
                    csv << "extended," << b.id << ',' << plane << ',' << q << ',' << val(0, 7) << ',' << val(1, 7) << ',' << val(2, 7)
                        << ',' << val(3, 7) << ',' << num(c.order, 3) << ',' << num(c.richardson, 7) << ',' << fmt(ref, 7) << ','
                        << num(diff, 4) << ",,\n";
                }
            }
        writeFileAtomically(out + "/cell_pressure.csv", csv.str());
        writeFileAtomically(out + "/cell_pressure.md", fillTemplate("studies/templates/beam_cell_pressure.md",
                                                                    {{"table2_rows", t2.str()}, {"extended_rows", ext.str()}}));
    }

    // 4. Figures 8 and 9: the tip displacement against time, with the
    //    analytic static deflection and maximum as reference lines.
    void writeTipFigures() const {
        const std::vector<std::pair<size_t, std::string>> figures = {{0, "fig8_beam10x5"}, {2, "fig9_beam40x5"}};
        for (const auto& [i, name] : figures) {
            Series p = runner.probes(table2[i].name);
            const std::vector<double>& y = p.column("tip_y");
            std::ostringstream data;
            data << "t_s,tip_displacement_m\n";
            for (size_t k = 0; k < p.t.size(); ++k) data << p.t[k] << ',' << y[k] << '\n';
            writeFileAtomically(out + "/" + name + ".csv", data.str());
            for (const char* term : {"png", "svg"})
                gnuplot("studies/plot_tip.gp", {{"data", out + "/" + name + ".csv"},
                                                 {"out", out + "/" + name + "." + term},
                                                 {"term", term},
                                                 {"title", "Beam " + beams[i].id + " m: end displacement"},
                                                 {"static_", fmt(beams[i].analyticMax / 2, 6)},
                                                 {"maximum", fmt(beams[i].analyticMax, 6)}});
        }
    }

    // The time of the first maximum of a run's tip deflection.
    double firstMaximum(const std::string& name) const {
        const Series p = runner.probes(name);
        const std::vector<double>& y = p.column("tip_y");
        const double top = *std::max_element(y.begin(), y.end());
        for (size_t k = 1; k + 1 < y.size(); ++k)
            if (y[k] >= y[k - 1] && y[k] >= y[k + 1] && y[k] > 0.5 * top) return p.t[k];
        return p.t.back();
    }

    // 4b. The pictures, each at the first maximum of its run's tip deflection.
    void writePictures(const std::vector<Run>& pictureRuns) const {
        const std::string disp = runner.folder(pictureRuns[0].name), nm = runner.folder(pictureRuns[1].name),
                          tb = runner.folder(pictureRuns[2].name), longBeam = runner.folder(pictureRuns[3].name);
        const double tDisp = firstMaximum(pictureRuns[0].name), tNm = firstMaximum(pictureRuns[1].name),
                     tTb = firstMaximum(pictureRuns[2].name);
        std::fprintf(stderr, "study_beam: first maxima of the pictures' runs: %.4g s (displacement), %.4g s (normal momentum), %.4g s (traction balance)\n", tDisp, tNm, tTb);
        PlotOptions sxx = fieldPicture("sxx", {disp, nm}, {"displacement formulation (coupled, BDF2)",
                                                           "velocity-pressure, normal momentum (the paper's settings)"});
        sxx.times = {tDisp, tNm};
        drawPicture(sxx, out + "/fig_deformed_sxx");
        // The two conditions at one moment, and their difference: where
        // they part is the boundary cells' pressure.
        PlotOptions p = fieldPicture("p", {tb, nm}, {"velocity-pressure, traction balance", "velocity-pressure, normal momentum (the paper's)"});
        p.times = {tNm};
        p.difference = true;
        drawPicture(p, out + "/fig_pressure_conditions");
        PlotOptions a;
        a.quiet = true;
        a.kind = "animation";
        a.field = "sxx";
        a.runs = {longBeam};
        a.out = out + "/anim_beam40x5.gif";
        plotRuns(a);
    }

    // 5. What the numbers say (its numbers are the paper's and those of the
    //    runs it names), and the index.
    void writeReadme() const {
        writeFileAtomically(out + "/README.md", fillTemplate("studies/templates/beam.md", {{"version", unifsiVersion()}}));
        if (quick) return;
        std::string reports = out.substr(0, out.find_last_of('/'));
        writeIndex(out, reports, out.substr(out.find_last_of('/') + 1), "make study-beam",
                   {{"table2.md", "Table 2 regenerated: maximum end displacement and frequency of the three beams, analytic, paper and predicted (also .csv, .tex)"},
                    {"fig8_beam10x5.png", "Figure 8: end displacement of the 10x5 beam against time, with the analytic static deflection and maximum (also .svg, data .csv)"},
                    {"fig9_beam40x5.png", "Figure 9: the same for the 40x5 beam (also .svg, data .csv)"},
                    {"cell_pressure.md", "the energy-stable cell-pressure closure (issue 19): Table 2's runs with it against the paper's normal momentum, and its converged (Richardson) values against the displacement formulation's (also .csv)"},
                    {"table2_extended.md", "Table 2 extended: static deflection, maximum and frequency of the three beams in both planes on refined meshes, Richardson values, beam-theory and Timoshenko references, and where the paper's difference comes from (also .csv)"},
                    {"fig_deformed_sxx.png", "the deformed 20x5 beam at its first maximum coloured by sigma_xx, the displacement and the velocity-pressure formulations side by side (also .svg; ParaView files in runs/picture-20x5-*/fields.pvd)"},
                    {"fig_pressure_conditions.png", "the velocity-pressure pressure field of the 20x5 beam at its first maximum, the traction-balance and the normal-momentum conditions side by side, and their difference (also .svg)"},
                    {"anim_beam40x5.gif", "the 40x5 beam's first two periods, coloured by sigma_xx (animated GIF)"},
                    {"paraview_beam20x5.png", "the same 20x5 beam rendered by ParaView itself from the run's fields.pvd (Warp By Vector x2, sigma_xx; made by `make render-paraview`)"},
                    {"README.md", "what the beam study shows, and why plane strain"}});
    }
};

}  // namespace

int main(int argc, char** argv) { return studyMain<BeamStudy>(argc, argv, "study_beam", usage, "reports/beam"); }
