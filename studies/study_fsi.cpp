// study_fsi: fluid and solid cells on one grid, one set of unknowns (U, p),
// one algorithm (issue 20), against exact interface solutions:
//  1. a plane pulse at normal incidence on a fluid-solid interface, three pairs
//     of impedance ratio 0.30 to 31: reflected and transmitted amplitudes
//     against R and T, and the pressure jump p_s/p_f = (1+nu)/(3(1-nu));
//  2. the Lame cylinder with the gas inside (the paper's Eqs. 17-20): the
//     interface ratio p_si/p_fi for h/r_i from 0.01 to 2, the gas uniform;
//  3. oscillating shear through a viscous fluid layer into an elastic layer:
//     the velocity profiles at four phases against the time-periodic solution;
//  4. the convective term: Couette flow with uniform suction, the steady
//     profile against the exact one (both schemes, both strategies), and the
//     start-up's order in time;
//  5. plane pulses on pairs not chosen to be easy (fsi_pairs.hpp): a solid
//     slower than the fluid and an impedance ratio of 4e4, on a ladder of
//     cells per pulse length, both time schemes, the interface's error and the
//     propagation's apart.
// Each on meshes refined by 2, with the three closures of the fluid's pressure
// side (pressure_bc) and, for the waves, both strategies.
#include "fsi/fsi_study.hpp"
#include <algorithm>
#include <cmath>

using namespace unifsi;
using namespace unifsi::study;
using unifsi::study::fsi::FsiStudy;

namespace {

const char* usage = R"(study_fsi - fluid-solid interfaces on one grid against exact answers (issue 20)

Usage: study_fsi [--out DIR] [--quick] [--jobs N]
  --out DIR   where to write (default reports/fsi)
  --quick     two coarse meshes, one closure (for the tests)
  --jobs N    N runs at a time, each in its own process (default 1)
Writes waves.csv/.md/.tex, cylinder.csv/.md/.tex, shear.csv/.md/.tex, suction.csv/.md/.tex,
suction_time.csv/.md/.tex, fig_wave, fig_wave_profile, fig_cylinder, fig_shear, fig_suction (.png, .svg),
their data (wave_signals.csv, wave_profile.csv, cylinder_profile.csv, shear_profiles.csv,
suction_profiles.csv),
README.md and the runs under DIR/runs/;
regenerates reports/index.md.  Runs whose scene and program version are unchanged are not rerun.
)";

}  // namespace

namespace unifsi::study::fsi {

void FsiStudy::run(int jobs) {
    std::vector<Run> runs = planWaves();
    const std::vector<Run> cyl = planCylinder(), shear = planShear(), suction = planSuction();
    runs.insert(runs.end(), cyl.begin(), cyl.end());
    runs.insert(runs.end(), shear.begin(), shear.end());
    runs.insert(runs.end(), suction.begin(), suction.end());
    const std::vector<Run> pairRuns = unseen.plan();
    runs.insert(runs.end(), pairRuns.begin(), pairRuns.end());
    runner.runAll(runs, jobs);
    for (const Run& r : runs) runNames_.push_back(r.name);
    writeWaves();
    writeCylinder();
    writeShear();
    writeGels();
    writeSuction();
    unseen.write(runner, out, summary);
    writeFigures();
    writeReadme();
}

std::vector<std::string> FsiStudy::withMixed(std::vector<std::string> v) {
    v.push_back("cell-pressure+traction-balance");
    return v;
}

void FsiStudy::writeFigures() const {
    for (const char* term : {"png", "svg"}) {
        gnuplot("studies/plot_fsi.gp", {{"what", "wave"}, {"data", out + "/wave_signals.csv"}, {"out", out + "/fig_wave." + term},
                                        {"term", term}});
        gnuplot("studies/plot_fsi.gp", {{"what", "profile"}, {"data", out + "/wave_profile.csv"},
                                        {"out", out + "/fig_wave_profile." + term}, {"term", term}});
        gnuplot("studies/plot_fsi.gp", {{"what", "cylinder"}, {"data", out + "/cylinder_profile.csv"},
                                        {"out", out + "/fig_cylinder." + term}, {"term", term}});
        gnuplot("studies/plot_fsi.gp", {{"what", "shear"}, {"data", out + "/shear_profiles.csv"},
                                        {"out", out + "/fig_shear." + term}, {"term", term}});
        gnuplot("studies/plot_fsi.gp", {{"what", "suction"}, {"data", out + "/suction_profiles.csv"},
                                        {"out", out + "/fig_suction." + term}, {"term", term}});
    }
}

void FsiStudy::writeReadme() {
    auto worst = [&](const std::map<std::string, double>& m, const std::string& filter) {
        double w = 0;
        for (const auto& [k, v] : m)
            if (k.find(filter) != std::string::npos) w = std::max(w, std::abs(v));
        return fmt(w, 3);
    };
    std::map<std::string, std::string> v = summary;
    v["version"] = unifsiVersion();
    v["worst_R"] = worst(finestR, "coupled");
    v["worst_T"] = worst(finestT, "coupled");
    v["worst_J"] = worst(finestJ, "coupled");
    v["worst_R_seg"] = quick ? "-" : worst(finestR, "segregated");
    double cw = 0;
    for (const auto& [k, e] : cylFinest)
        if (k.rfind("0.01", 0) != 0) cw = std::max(cw, std::abs(e));
    v["worst_cyl"] = fmt(cw, 3);
    double cm = 0;
    for (const auto& [k, e] : cylFinestMean) cm = std::max(cm, std::abs(e));
    v["worst_cyl_mean"] = fmt(cm, 3);
    double c1 = 0;
    for (const auto& [k, e] : cylFinest)
        if (std::stod(k) < 1.5) c1 = std::max(c1, std::abs(e));
    v["worst_cyl_to1"] = fmt(c1, 3);
    v["cyl_thin"] = worst(cylFinest, "0.01");
    // Per closure of the fluid's pressure side: the worst finest-mesh error of each case
    std::ostringstream per;
    std::string bestCyl;
    double bestCylErr = 0;
    for (const auto& c : closures) {
        if (std::find(waveClosures.begin(), waveClosures.end(), c) == waveClosures.end()) continue;
        double cyl = 0;
        for (const auto& [k, e] : cylFinest)
            if (k.size() > c.size() && k.compare(k.size() - c.size(), c.size(), c) == 0 && k.rfind("0.01", 0) != 0)
                cyl = std::max(cyl, std::abs(e));
        if (bestCyl.empty() || cyl < bestCylErr) bestCyl = c, bestCylErr = cyl;
        per << "| " << c << " | " << worst(finestR, "-" + c + "-coupled") << " | " << worst(finestT, "-" + c + "-coupled") << " | "
            << worst(finestJ, "-" + c + "-coupled") << " | " << fmt(cyl, 3) << " | " << fmt(shearWorstOf[c], 3) << " |\n";
    }
    v["per_closure"] = per.str();
    v["best_cyl_closure"] = bestCyl;
    v["best_cyl"] = fmt(bestCylErr, 3);
    v["shear_cells"] = std::to_string(shearCells.back());
    v["shear_worst"] = fmt(shearWorst["coupled"], 3);
    v["shear_order"] = fmt(shearOrder["coupled"], 3);
    v["shear_worst_seg"] = quick ? "-" : fmt(shearWorst["segregated"], 3);
    writeFileAtomically(out + "/README.md", fillTemplate("studies/templates/fsi.md", v));
    if (quick) return;
    writeIndex(out, "reports", "fsi", "make study-fsi",
               {{"waves.md", "plane pulse through water on steel, PMMA and foam: R, T and the pressure jump against the exact ones, 4 meshes, 3 closures, both strategies (also .csv, .tex)"},
                {"cylinder.md", "the Lame cylinder with the gas inside: p_si/p_fi against h/r_i, 3 wall meshes, 3 closures, the gas's uniformity (also .csv, .tex)"},
                {"fig_wave.png", "the pulse in the water before and after the steel, and in the steel, with the pressure on both sides of the interface (data wave_signals.csv)"},
                {"fig_wave_profile.png", "the pulse at the water-steel interface: p (= -tr(sigma)/3 in the steel) and -s_xx along the axis, the pressure jump (data wave_profile.csv)"},
                {"fig_cylinder.png", "the pressure through the gas and the wall, h/r_i = 1, computed and exact (data cylinder_profile.csv)"},
                {"shear.md", "oscillating shear through a viscous layer into a gel layer: L2 error of the velocity at four phases, 4 meshes, both strategies, observed order (also .csv, .tex)"},
                {"shear_gels.md", "the segregated loops' splitting check on three shear layers (eta 1, 3, 4 Pa s): each medium's error over its own amplitude, both strategies, 4 meshes, the check's estimates and warnings (also .csv, .tex)"},
                {"fig_shear.png", "the velocity profiles at four phases, computed (finest mesh) and exact (data shear_profiles.csv)"},
                {"suction.md", "the convective term: Couette flow with suction, the steady profile against the exact one, 5 meshes, linear and upwind, both strategies (also .csv, .tex)"},
                {"suction_time.md", "the convective start-up at t = 10 s: error against the finest step, order in time (also .csv, .tex)"},
                {"fig_suction.png", "the suction profile: exact, linear and upwind convection and no convection, finest mesh (data suction_profiles.csv)"},
                {"pairs.md", "plane pulses on water/rubber (c_s < c_f) and air/aluminium (Z_s/Z_f 4e4): R and T at the interface and after the path, 5 meshes, both schemes (also .csv, .tex)"},
                {"README.md", "what the unified method does at a fluid-solid interface, with numbers"}});
}

}  // namespace unifsi::study::fsi

int main(int argc, char** argv) { return studyMain<FsiStudy>(argc, argv, "study_fsi", usage, "reports/fsi"); }
