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
#include "fsi_pairs.hpp"
#include "lame.hpp"
#include "oscillating_shear.hpp"
#include "plane_wave.hpp"
#include "suction_couette.hpp"
#include "study.hpp"
#include <algorithm>
#include <cmath>
#include <map>

using namespace unifsi;
using namespace unifsi::study;
namespace an = unifsi::analytic;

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

struct Pair {
    std::string id, label;
    an::PlaneWaveInterface w;
};
// Water on three solids: steel (Z_s/Z_f = 31), PMMA (2.2) and a light foam
// (0.30, R < 0).  Steel 1020 and PMMA as the ultrasonic tables give them
// (c_L 5890 and 2750 m/s); the foam's moduli chosen for c_L = 1500 m/s.
const std::vector<Pair> pairs = {
    {"steel", "water on steel", {1000, 2.2e9, 200e9, 0.3, 7850}},
    {"pmma", "water on PMMA", {1000, 2.2e9, 5.6e9, 0.35, 1190}},
    {"foam", "water on a light foam", {1000, 2.2e9, 5.014e8, 0.3, 300}},
};
const std::vector<std::string> closures = {"cell-pressure", "traction-balance", "normal-momentum"};

// The wave case's geometry and pulse: water over [0, 0.5] m, the solid over
// [0.5, 1.5] m, a sin^2 pressure pulse of 1e5 Pa and 135 us at x = 0 (0.2 m
// long in water), probes at 0.25 m (incident, then reflected) and 0.75 m.
constexpr double kInterface = 0.5, kLength = 1.5, kPulse = 1.35e-4, kP0 = 1e5, kEnd = 6.75e-4;
constexpr double kFluidProbe = 0.25, kSolidProbe = 0.75;

class FsiStudy {
public:
    FsiStudy(std::string out, bool quick)
        : out(std::move(out)), quick(quick), runner(this->out + "/runs"),
          levels(quick ? std::vector<int>{1, 2} : std::vector<int>{1, 2, 4, 8}),
          waveClosures(quick ? std::vector<std::string>{"cell-pressure"} : closures),
          waveVariants(quick ? waveClosures : withMixed(closures)),
          strategies(quick ? std::vector<std::string>{"coupled"} : std::vector<std::string>{"coupled", "segregated"}),
          cylClosures(quick ? std::vector<std::string>{"cell-pressure"} : closures),
          solidCells(quick ? std::vector<int>{4, 8} : std::vector<int>{8, 16, 32}),
          shearCells(quick ? std::vector<int>{30, 60} : std::vector<int>{30, 60, 120, 240}),
          gelCells(quick ? std::vector<int>{60, 120} : std::vector<int>{30, 60, 120, 240}),
          gelViscosities(quick ? std::vector<double>{4} : std::vector<double>{1, 3, 4}),
          suctionCells(quick ? std::vector<int>{16, 32} : std::vector<int>{16, 32, 64, 128, 256}),
          suctionSchemes(quick ? std::vector<std::string>{"linear"} : std::vector<std::string>{"linear", "upwind"}),
          suctionSteps(quick ? std::vector<int>{20, 40} : std::vector<int>{20, 40, 80, 160}), unseen(quick) {}

    void run(int jobs) {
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

private:
    const std::string out;
    const bool quick;
    Runner runner;
    const std::vector<int> levels;  // mesh k: dx = 5 mm / k, dt = 1.6875 us / k (fluid Courant 0.5)
    const std::vector<std::string> waveClosures, waveVariants, strategies, cylClosures;
    // The waves also with the side's and the interface's conditions apart:
    // "a+b" is pressure_bc a at the pulse's side, interface_pressure_bc b.
    static std::vector<std::string> withMixed(std::vector<std::string> v) {
        v.push_back("cell-pressure+traction-balance");
        return v;
    }
    const std::vector<double> ratios = {0.01, 0.05, 0.1, 0.5, 1, 2};
    const std::vector<int> solidCells;  // radial cells in the wall
    const std::vector<int> shearCells;  // cells across the shear layers (3 cm): dt = T/200 on 30, with the mesh
    // The splitting check's cases: the shear layers with more viscous fluids
    // (the gel then moves at 23% and 31% of the wall speed; 1 Pa s is the
    // shipped scene's, whose runs are shared with part 3), both strategies.
    const std::vector<int> gelCells;
    const std::vector<double> gelViscosities;
    const std::vector<int> suctionCells;  // cells across the suction gap (1 m), steady state
    const std::vector<std::string> suctionSchemes;
    const std::vector<int> suctionSteps;  // steps of the start-up's order in time (to t = 10 s, 64 cells)
    std::map<std::string, std::string> summary;  // README values
    UnseenPairs unseen;                           // part 5

    static std::string waveName(const Pair& p, int k, const std::string& c, const std::string& s) {
        return "wave-" + p.id + "-k" + std::to_string(k) + "-" + c + "-" + s;
    }
    static std::string cylName(double x, int ns, const std::string& c) { return "cyl-" + fmt(x) + "-" + std::to_string(ns) + "-" + c; }
    // The segregated static loop on the coarsest wall mesh (its residual stalls
    // near 1e-9 with a fluid: tolerance 2e-9).
    static std::string cylSegName(double x, int ns, const std::string& c) { return cylName(x, ns, c) + "-segregated"; }
    // Cell pressure only: the others lag the interface's pressure correction,
    // which the gas answers with a gain of about K/mu; the scene is warned of.
    // Not in the quick study: on 4 wall cells at h/r_i = 2 the loop stalls at
    // a residual of 4.2e-9 (tolerance 2e-9).
    bool segregatedCylinder(double, const std::string& c) const { return !quick && c == "cell-pressure"; }
    json cylSegScene(double x, int ns, const std::string& c) const {
        json j = cylScene(x, ns, c);
        j["solver"] = {{"strategy", "segregated"}, {"tolerance", 2e-9}, {"max_outer", 20000}};
        return j;
    }

    json waveScene(const Pair& p, int k, const std::string& closure, const std::string& strategy) const {
        const double dx = 0.005 / k;
        json probes = json::array();
        auto probe = [&](const char* name, double x, json q) { probes.push_back({{"name", name}, {"point", {x, dx / 2}}, {"quantity", q}}); };
        // Each signal is read on the two cells either side of its point and
        // averaged (the value on the face between them): the cell values carry
        // an odd-even (checkerboard) wave besides the pulse (README, case 1).
        probe("fluid_a", kFluidProbe - dx / 2, {"p"});
        probe("fluid_b", kFluidProbe + dx / 2, {"p"});
        probe("solid_a", kSolidProbe - dx / 2, {"p", "sigma"});
        probe("solid_b", kSolidProbe + dx / 2, {"p", "sigma"});
        probe("fluid_side", kInterface - dx / 2, {"p"});  // the cells on either side of the interface
        probe("solid_side", kInterface + dx / 2, {"p", "sigma"});
        json j = {{"title", "plane pulse, " + p.label}, {"formulation", "velocity-pressure"}, {"plane", "strain"},
                  {"pressure_bc", closure.substr(0, closure.find('+'))},
                  {"mesh", {{"type", "rectangle"}, {"length", kLength}, {"height", dx}, {"nx", 300 * k}, {"ny", 1}}},
                  {"material", {{"E", p.w.E}, {"nu", p.w.nu}, {"rho", p.w.rhoS}}},
                  {"regions", {{{"name", "water"}, {"fluid", {{"rho", p.w.rhoF}, {"bulk_modulus", p.w.K}}},
                                {"cells", {{"box", {{0, 0}, {kInterface, dx}}}}}}}},
                  {"boundaries", {{"left", {{"type", "pressure"}, {"pressure", kP0}, {"history", {{"type", "pulse"}, {"duration", kPulse}}}}},
                                  {"right", {{"type", "fixed"}}}, {"bottom", {{"type", "symmetry"}}}, {"top", {{"type", "symmetry"}}}}},
                  {"time", {{"scheme", "bdf2"}, {"dt", 1.6875e-6 / k}, {"end", kEnd}}},
                  {"solver", {{"strategy", strategy}}},
                  {"probes", probes}};
        if (closure.find('+') != std::string::npos) j["interface_pressure_bc"] = closure.substr(closure.find('+') + 1);
        return j;
    }

    // The snapshot: water on steel on the third mesh, stopped when the pulse's
    // peak reaches the interface (0.5 m / c_f + T/2: its fields.csv is the
    // profile along the axis, both media, with the jump).
    static std::string snapshotName() { return "wave-steel-snapshot"; }
    json snapshotScene() const {
        const int k = levels.size() > 2 ? levels[2] : levels.back();
        json j = waveScene(pairs[0], k, waveClosures[0], strategies[0]);
        const double dt = j["time"]["dt"].get<double>();
        j["time"]["end"] = dt * std::lround((kInterface / pairs[0].w.fluidSpeed() + 0.5 * kPulse) / dt);
        j.erase("probes");
        return j;
    }

    std::vector<Run> planWaves() const {
        std::vector<Run> runs{{snapshotName(), snapshotScene()}};
        for (const auto& p : pairs)
            for (int k : levels)
                for (const auto& c : waveVariants)
                    for (const auto& s : strategies) runs.push_back({waveName(p, k, c, s), waveScene(p, k, c, s)});
        return runs;
    }

    // The gas annulus [r_i - g, r_i] inside the wall [r_i, r_i + h] (r_i = 1),
    // g = min(h, 0.5) so that the radial cells are of one size, the wall's ns.
    static double gasThickness(double x) { return std::min(x, 0.5); }
    json cylScene(double x, int ns, const std::string& closure) const {
        const double g = gasThickness(x), dr = x / ns;
        const int ng = static_cast<int>(std::lround(g / dr));
        const int nt = std::clamp(static_cast<int>(std::lround(0.5 * M_PI * (1 + x / 2) / (2 * dr))), 16, quick ? 64 : 400);
        json j = loadJson("studies/scenes/fsi_cylinder.json");
        j["mesh"]["inner_radius"] = 1 - g;
        j["mesh"]["thickness"] = g + x;
        j["mesh"]["nx"] = ns + ng;
        j["mesh"]["ny"] = nt;
        j["regions"][0]["cells"]["radius"] = {1 - g - 1e-9, 1.0};
        j["pressure_bc"] = closure;
        j.erase("probes");
        return j;
    }
    // 3. The shear layers: probes at every cell centre, recorded every quarter
    // period; 20 periods, the last one compared.
    static std::string shearName(int ny, const std::string& c, const std::string& s) {
        return "shear-" + std::to_string(ny) + "-" + c + "-" + s;
    }
    static std::string gelName(double eta, int ny, const std::string& s) {
        return eta == 1 ? shearName(ny, "cell-pressure", s) : "gel-" + fmt(eta) + "-" + std::to_string(ny) + "-" + s;
    }
    json shearScene(int ny, const std::string& closure, const std::string& strategy, double eta = 1) const {
        json j = loadJson("studies/scenes/fsi_shear.json");
        if (eta != 1) j["regions"][0]["fluid"]["viscosity"] = eta;
        const double H = j["mesh"]["height"].get<double>(), f = j["boundaries"]["top"]["history"]["frequency"].get<double>();
        const int k = ny / 30;
        const long perQuarter = 50L * k;  // steps in T/4 with dt = T/(200 k)
        j["mesh"]["ny"] = ny;
        j["time"]["dt"] = 1.0 / (f * 200 * k);
        j["solver"]["strategy"] = strategy;
        j["pressure_bc"] = closure;  // no pressure side: it closes the interface alone
        j["output"] = {{"probe_every", perQuarter}};
        json probes = json::array();
        for (int i = 0; i < ny; ++i)
            probes.push_back({{"name", "c" + std::to_string(i)}, {"point", {0.0005, (i + 0.5) * H / ny}}, {"quantity", {"U"}}});
        j["probes"] = probes;
        return j;
    }
    std::vector<Run> planShear() const {
        std::vector<Run> runs;
        for (int ny : shearCells)
            for (const auto& c : waveClosures)
                for (const auto& s : strategies) runs.push_back({shearName(ny, c, s), shearScene(ny, c, s)});
        for (double eta : gelViscosities)
            for (int ny : gelCells)
                for (const char* s : {"coupled", "segregated"})
                    if (eta != 1 || std::find(shearCells.begin(), shearCells.end(), ny) == shearCells.end() ||
                        std::find(strategies.begin(), strategies.end(), s) == strategies.end())
                        runs.push_back({gelName(eta, ny, s), shearScene(ny, "cell-pressure", s, eta)});
        return runs;
    }
    an::OscillatingShear shearExact(double eta = 1) const {
        const json j = loadJson("studies/scenes/fsi_shear.json");
        const json& m = j["material"];
        json fl = j["regions"][0]["fluid"];
        if (eta != 1) fl["viscosity"] = eta;
        const double Hs = j["regions"][0]["cells"]["box"][0][1].get<double>(), H = j["mesh"]["height"].get<double>();
        const double E = m["E"].get<double>(), nu = m["nu"].get<double>();
        return {fl["rho"].get<double>(), fl["viscosity"].get<double>(), H - Hs, m["rho"].get<double>(), E / (2 * (1 + nu)), Hs,
                j["boundaries"]["top"]["velocity"][0].get<double>(),
                2 * M_PI * j["boundaries"]["top"]["history"]["frequency"].get<double>()};
    }

    // 4. Couette flow with suction: probes at every cell centre.  Steady runs
    // (60 s, 300 steps: the slowest mode decays as exp(-0.35 t/s)) per mesh,
    // scheme and strategy; one without the term (300 s: its slowest mode decays
    // as exp(-nu pi^2 t/h^2), 0.099/s); the start-up read at t = 10 s on 64
    // cells with 20 to 160 steps, against 640.
    static std::string suctionName(int ny, const std::string& scheme, const std::string& s) {
        return "suction-" + std::to_string(ny) + "-" + scheme + "-" + s;
    }
    static std::string suctionTimeName(int steps) { return "suction-t10-" + std::to_string(steps); }
    static constexpr int kSuctionTimeCells = 64, kSuctionTimeReference = 640;
    json suctionScene(int ny, const std::string& scheme, const std::string& strategy) const {
        json j = loadJson("studies/scenes/fsi_suction.json");
        const double H = j["mesh"]["height"].get<double>();
        j["mesh"]["ny"] = ny;
        j["solver"]["strategy"] = strategy;
        // The paper's fixed 2x4 loops do not converge the start-up's steps on
        // the fine meshes (viscous number nu dt/dy^2 up to 130; residual 0.2-0.7
        // at step 1): loops to a tolerance, above the residual's floor near
        // steady state (1.4e-6).
        if (strategy == "segregated") j["piso"] = {{"outer", 100}, {"tolerance", 1e-5}};
        json& fl = j["regions"][0]["fluid"];
        if (scheme == "none") {
            fl.erase("convection");
            j["time"]["dt"] = 1.0, j["time"]["end"] = 300.0;
        } else {
            fl["convection_scheme"] = scheme;
        }
        const double steps = j["time"]["end"].get<double>() / j["time"]["dt"].get<double>();
        j["output"] = {{"probe_every", std::lround(steps)}};
        json probes = json::array();
        for (int i = 0; i < ny; ++i)
            probes.push_back({{"name", "c" + std::to_string(i)}, {"point", {0.025, (i + 0.5) * H / ny}}, {"quantity", {"U"}}});
        j["probes"] = probes;
        return j;
    }
    json suctionTimeScene(int steps) const {
        json j = suctionScene(kSuctionTimeCells, "linear", "coupled");
        j["time"]["end"] = 10.0;
        j["time"]["dt"] = 10.0 / steps;  // (the ramp's end, 5 s, on a step)
        j["output"] = {{"probe_every", steps}};
        return j;
    }
    std::vector<Run> planSuction() const {
        std::vector<Run> runs;
        for (int ny : suctionCells)
            for (const auto& c : suctionSchemes)
                for (const auto& s : strategies) runs.push_back({suctionName(ny, c, s), suctionScene(ny, c, s)});
        runs.push_back({suctionName(suctionCells.back(), "none", "coupled"), suctionScene(suctionCells.back(), "none", "coupled")});
        for (int n : suctionSteps) runs.push_back({suctionTimeName(n), suctionTimeScene(n)});
        if (!quick) runs.push_back({suctionTimeName(kSuctionTimeReference), suctionTimeScene(kSuctionTimeReference)});
        return runs;
    }
    an::SuctionCouette suctionExact() const {
        const json j = loadJson("studies/scenes/fsi_suction.json");
        const json& fl = j["regions"][0]["fluid"];
        const json& top = j["boundaries"]["top"]["velocity"];
        return {top[0].get<double>(), top[1].get<double>(), fl["viscosity"].get<double>() / fl["rho"].get<double>(),
                j["mesh"]["height"].get<double>()};
    }
    // The last recorded u of every cell of a run
    std::vector<double> suctionProfile(const std::string& name, int ny) const {
        const Series sr = readProbes(runner.folder(name) + "/probes.csv");
        std::vector<double> u(ny);
        for (int i = 0; i < ny; ++i) u[i] = sr.column("c" + std::to_string(i) + "_Ux").back();
        return u;
    }

    // The wall cells of a ratio: one more level for the thick walls, whose
    // first ring's pressure is first order with a large constant.
    std::vector<int> wallCells(double x) const {
        std::vector<int> v = solidCells;
        if (!quick && x >= 0.5) v.push_back(2 * v.back());
        return v;
    }
    std::vector<Run> planCylinder() const {
        std::vector<Run> runs;
        for (double x : ratios)
            for (int ns : wallCells(x))
                for (const auto& c : cylClosures) runs.push_back({cylName(x, ns, c), cylScene(x, ns, c)});
        for (double x : ratios)
            for (const auto& c : cylClosures)
                if (segregatedCylinder(x, c)) runs.push_back({cylSegName(x, solidCells.front(), c), cylSegScene(x, solidCells.front(), c)});
        return runs;
    }

    // 1. The waves: per pair, mesh, closure and strategy, R, T and the jump.
    void writeWaves() {
        Table t({"pair", "zs_over_zf", "mesh_cells", "pressure_bc", "strategy", "incident_pa", "odd_even_pct", "R", "R_exact", "R_error_pct",
                 "T", "T_exact", "T_error_pct", "jump", "jump_exact", "jump_error_pct", "wall_s"},
                {"pair", "Z_s/Z_f", "cells", "pressure_bc", "strategy", "incident [Pa]", "odd-even %", "R", "R exact", "R err %", "T", "T exact",
                 "T err %", "p_s/p_f", "exact", "err %", "wall [s]"});
        std::ostringstream order;
        for (const auto& p : pairs) {
            const double cf = p.w.fluidSpeed(), cs = p.w.solidSpeed();
            // The reflected pulse passes the fluid probe after the incident one has;
            // the transmitted one passes the solid probe before its echo from the far end.
            const double split = kInterface / cf + 0.5 * kPulse;  // between the two peaks' arrivals
            const double solidUntil = kInterface / cf + (kSolidProbe - kInterface) / cs + 2 * (kLength - kSolidProbe) / cs;
            for (const auto& c : waveVariants)
                for (const auto& s : strategies) {
                    std::vector<double> eR, eT, eJ;
                    for (int k : levels) {
                        const std::string name = waveName(p, k, c, s);
                        const Series sr = readProbes(runner.folder(name) + "/probes.csv");
                        const auto& tt = sr.t;
                        const std::vector<double> fp = faceSignal(sr, "fluid", "p"), sxx = faceSignal(sr, "solid", "sxx");
                        const double inc = peakOf(tt, fp, 0, split, false);
                        const double ref = peakOf(tt, fp, split, 1e9, true);
                        const double trs = -peakOf(tt, sxx, 0, solidUntil, true);
                        // The odd-even part: half the difference of the two cells, largest while the incident passes
                        const auto &pa = sr.column("fluid_a_p"), &pb = sr.column("fluid_b_p");
                        double oddEven = 0;
                        for (size_t i = 0; i < tt.size(); ++i)
                            if (tt[i] < split) oddEven = std::max(oddEven, 0.5 * std::abs(pa[i] - pb[i]));
                        // The jump when the fluid side's pressure peaks
                        const auto& pf = sr.column("fluid_side_p");
                        const size_t at = std::max_element(pf.begin(), pf.end()) - pf.begin();
                        const double jump = sr.column("solid_side_p")[at] / pf[at];
                        const double R = ref / inc, T = trs / inc;
                        double& oe = oddEvenWorst[c + " | " + s][k];
                        oe = std::max(oe, 100 * oddEven / inc);
                        eR.push_back(100 * (R / p.w.reflection() - 1));
                        eT.push_back(100 * (T / p.w.transmission() - 1));
                        eJ.push_back(100 * (jump / p.w.pressureJump() - 1));
                        const json sm = runner.summary(name);
                        t.add({p.id, fmt(p.w.solidImpedance() / p.w.fluidImpedance(), 3), std::to_string(300 * k), c, s, fmt(inc, 6),
                               fmt(100 * oddEven / inc, 3),
                               fmt(R, 5), fmt(p.w.reflection(), 5), fmt(eR.back(), 3), fmt(T, 5), fmt(p.w.transmission(), 5),
                               fmt(eT.back(), 3), fmt(jump, 5), fmt(p.w.pressureJump(), 5), fmt(eJ.back(), 3),
                               fmt(sm["wall_time_s"].get<double>(), 3)});
                    }
                    auto ord = [](const std::vector<double>& e) {
                        const size_t n = e.size();
                        return n >= 2 && e[n - 1] != 0 ? fmt(observedOrder(std::abs(e[n - 2]), std::abs(e[n - 1])), 3) : std::string("");
                    };
                    order << "| " << p.id << " | " << c << " | " << s << " | " << fmt(eR.back(), 3) << " | " << ord(eR) << " | "
                          << fmt(eT.back(), 3) << " | " << ord(eT) << " | " << fmt(eJ.back(), 3) << " | " << ord(eJ) << " |\n";
                    const std::string key = p.id + "-" + c + "-" + s;
                    finestR[key] = eR.back(), finestT[key] = eT.back(), finestJ[key] = eJ.back();
                }
        }
        t.write(out + "/waves");
        std::ostringstream oe;
        for (const auto& [key, byMesh] : oddEvenWorst) {
            oe << "| " << key;
            for (int k : levels) oe << " | " << fmt(byMesh.at(k), 3);
            oe << " |\n";
        }
        summary["odd_even_rows"] = oe.str();
        std::string head = "| pressure_bc | strategy", rule = "|---|---";
        for (int k : levels) head += " | " + std::to_string(300 * k) + " cells", rule += "|---";
        summary["odd_even_head"] = head + " |\n" + rule + "|";
        summary["wave_rows"] = t.markdown();
        summary["wave_orders"] = order.str();
        summary["wave_cells"] = std::to_string(300 * levels.back());
        // The incident, reflected and transmitted signals of the finest steel run (figure)
        const Pair& p = pairs[0];
        const Series sr = readProbes(runner.folder(waveName(p, levels.back(), waveClosures[0], strategies[0])) + "/probes.csv");
        std::ostringstream csv;
        const std::vector<double> fp = faceSignal(sr, "fluid", "p"), sp = faceSignal(sr, "solid", "p"), sxx = faceSignal(sr, "solid", "sxx");
        csv << "t_s,fluid_p_pa,solid_p_pa,solid_sxx_pa,fluid_side_p_pa,solid_side_p_pa,fluid_cell_p_pa\n";
        for (size_t i = 0; i < sr.t.size(); ++i)
            csv << fmt(sr.t[i], 8) << ',' << fmt(fp[i], 8) << ',' << fmt(sp[i], 8) << ',' << fmt(sxx[i], 8) << ','
                << fmt(sr.column("fluid_side_p")[i], 8) << ',' << fmt(sr.column("solid_side_p")[i], 8) << ','
                << fmt(sr.column("fluid_a_p")[i], 8) << '\n';
        writeFileAtomically(out + "/wave_signals.csv", csv.str());
        // The profile along the axis at the snapshot: p in both media, -tr(sigma)/3 = p, sxx
        const CellTable f = readFieldsCsv(runner.folder(snapshotName()) + "/fields.csv");
        std::ostringstream prof;
        prof << "x_m,p_pa,sxx_pa,fluid\n";
        for (size_t i = 0; i < f.column("x").size(); ++i)
            prof << fmt(f.column("x")[i], 8) << ',' << fmt(f.column("p")[i], 8) << ',' << fmt(f.column("sxx")[i], 8) << ','
                 << f.column("fluid")[i] << '\n';
        writeFileAtomically(out + "/wave_profile.csv", prof.str());
    }

    // 2. The cylinder: p_si/p_fi (the wall's first ring over the gas's last), the gas's spread.
    void writeCylinder() {
        const json base = loadJson("studies/scenes/fsi_cylinder.json");
        const double nu = base["material"]["nu"].get<double>(), pIn = base["boundaries"]["left"]["pressure"].get<double>();
        Table t({"h_over_ri", "wall_cells", "pressure_bc", "psi_over_pfi", "exact", "error_pct", "wall_mean_error_pct",
                 "stt_l2_error_pct", "gas_spread", "pfi_over_p_in", "wall_s"},
                {"h/r_i", "wall cells", "pressure_bc", "p_si/p_fi", "exact", "err %", "wall mean err %", "s_tt L2 err %",
                 "gas (max-min)/p_in", "p_fi/p_in", "wall [s]"});
        for (double x : ratios)
            for (const auto& c : cylClosures)
                for (int ns : wallCells(x)) {
                    const std::string name = cylName(x, ns, c);
                    const CellTable f = readFieldsCsv(runner.folder(name) + "/fields.csv");
                    const auto &X = f.column("x"), &Y = f.column("y"), &P = f.column("p"), &F = f.column("fluid"), &STT = f.column("stt");
                    const int nr = cylScene(x, ns, c)["mesh"]["nx"].get<int>(), ng = nr - ns;
                    double gmin = 1e300, gmax = -1e300, pfi = 0, psi = 0, wall = 0, V = 0;
                    int nt = 0;
                    for (size_t i = 0; i < P.size(); ++i) {
                        const int ir = static_cast<int>(i) % nr;
                        if (F[i] > 0.5) gmin = std::min(gmin, P[i]), gmax = std::max(gmax, P[i]);
                        if (ir == ng - 1) pfi += P[i], ++nt;
                        if (ir == ng) psi += P[i];
                        if (ir >= ng) {
                            const double r = std::hypot(X[i], Y[i]);
                            wall += r * P[i], V += r;  // cells of one angle: area ~ r
                        }
                    }
                    pfi /= nt, psi /= nt, wall /= V;
                    // The wall's hoop stress against Lame's for the gas pressure at the interface
                    const an::LameCylinder lame(1.0, x, pfi, base["material"]["E"].get<double>(), nu);
                    double e2 = 0, w2 = 0, smax = std::abs(lame.sigmaTT(1.0));
                    for (size_t i = 0; i < P.size(); ++i) {
                        if (static_cast<int>(i) % nr < ng) continue;
                        const double r = std::hypot(X[i], Y[i]), d = (STT[i] - lame.sigmaTT(r)) / smax;
                        e2 += r * d * d, w2 += r;
                    }
                    const double exact = an::interfacePressureRatio(x, nu);
                    t.add({fmt(x), std::to_string(ns), c, fmt(psi / pfi, 6), fmt(exact, 6), fmt(100 * (psi / pfi / exact - 1), 3),
                           fmt(100 * (wall / pfi / exact - 1), 3), fmt(100 * std::sqrt(e2 / w2), 3), fmt((gmax - gmin) / pIn, 3),
                           fmt(pfi / pIn, 9),
                           fmt(runner.summary(name)["wall_time_s"].get<double>(), 3)});
                    if (ns == wallCells(x).back()) {
                        cylFinest[fmt(x) + c] = 100 * (psi / pfi / exact - 1);
                        cylFinestMean[fmt(x) + c] = 100 * (wall / pfi / exact - 1);
                    }
                }
        t.write(out + "/cylinder");
        // Both strategies on the coarsest wall mesh: the largest pressure difference, and the outer loops
        std::ostringstream seg;
        for (double x : ratios)
            for (const auto& c : cylClosures) {
                if (!segregatedCylinder(x, c)) continue;
                const int ns = solidCells.front();
                const CellTable ta = readFieldsCsv(runner.folder(cylName(x, ns, c)) + "/fields.csv"),
                                tb = readFieldsCsv(runner.folder(cylSegName(x, ns, c)) + "/fields.csv");
                const auto &a = ta.column("p"), &b = tb.column("p");
                double d = 0;
                for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
                const json sm = runner.summary(cylSegName(x, ns, c));
                seg << "| " << fmt(x) << " | " << c << " | " << fmt(d / pIn, 3) << " | " << sm["outer_iterations"]["max"].get<long>()
                    << " | " << fmt(sm["wall_time_s"].get<double>(), 3) << " |\n";
            }
        summary["cylinder_segregated"] = seg.str();
        summary["cylinder_rows"] = t.markdown();
        // The pressure through gas and wall along the first ray, h/r_i = 1, finest mesh
        const double x = 1;
        const std::string name = cylName(x, wallCells(x).back(), cylClosures[0]);
        const CellTable f = readFieldsCsv(runner.folder(name) + "/fields.csv");
        const int nr = cylScene(x, wallCells(x).back(), cylClosures[0])["mesh"]["nx"].get<int>();
        const an::LameCylinder lame(1.0, x, 1.0, base["material"]["E"].get<double>(), nu);
        std::ostringstream csv;
        csv << "r_m,p_pa,exact_p_pa\n";
        for (int i = 0; i < nr; ++i) {
            const double r = std::hypot(f.column("x")[i], f.column("y")[i]);
            const double exact = r < 1 ? pIn : lame.solidPressure(r) * pIn;
            csv << fmt(r, 8) << ',' << fmt(f.column("p")[i], 8) << ',' << fmt(exact, 8) << '\n';
        }
        writeFileAtomically(out + "/cylinder_profile.csv", csv.str());
    }

    // The L2 error of u over the cells at the last period's four phases, over
    // the largest velocity amplitude in the layers, and its observed order.
    void writeShear() {
        const an::OscillatingShear ex = shearExact();
        const double H = ex.Hs + ex.Hf, T = 2 * M_PI / ex.omega;
        double scale = 0;
        for (int i = 0; i <= 1000; ++i) scale = std::max(scale, std::abs(ex.amplitude(H * i / 1000)));
        Table t({"cells", "pressure_bc", "strategy", "phase_deg", "l2_error_pct", "order", "wall_s"},
                {"cells", "pressure_bc", "strategy", "phase [deg]", "L2 err %", "order", "wall [s]"});
        std::ostringstream prof;
        prof << "y_m,phase_deg,u_ms,u_exact_ms\n";
        for (const auto& c : waveClosures)
        for (const auto& s : strategies) {
            std::vector<double> prev(4, NAN);
            for (int ny : shearCells) {
                const std::string name = shearName(ny, c, s);
                const Series sr = readProbes(runner.folder(name) + "/probes.csv");
                const double end = sr.t.back();
                for (int q = 0; q < 4; ++q) {
                    const double tq = end - T + q * T / 4;
                    size_t row = 0;
                    for (size_t i = 0; i < sr.t.size(); ++i)
                        if (std::abs(sr.t[i] - tq) < std::abs(sr.t[row] - tq)) row = i;
                    double e2 = 0;
                    for (int i = 0; i < ny; ++i) {
                        const double y = (i + 0.5) * H / ny, u = sr.column("c" + std::to_string(i) + "_Ux")[row];
                        const double ue = ex.velocity(y, sr.t[row]);
                        e2 += (u - ue) * (u - ue);
                        if (ny == shearCells.back() && s == strategies[0] && c == waveClosures[0])
                            prof << fmt(y, 8) << ',' << 90 * q << ',' << fmt(u, 8) << ',' << fmt(ue, 8) << '\n';
                    }
                    const double e = 100 * std::sqrt(e2 / ny) / scale;
                    const std::string order = std::isfinite(prev[q]) ? fmt(observedOrder(prev[q], e), 3) : "";
                    t.add({std::to_string(ny), c, s, std::to_string(90 * q), fmt(e, 3), order,
                           fmt(runner.summary(name)["wall_time_s"].get<double>(), 3)});
                    if (ny == shearCells.back()) {
                        shearWorst[s] = std::max(shearWorst[s], e);
                        if (s == "coupled") shearWorstOf[c] = std::max(shearWorstOf[c], e);
                        if (std::isfinite(prev[q])) shearOrder[s] = std::min(shearOrder.count(s) ? shearOrder[s] : 1e9, observedOrder(prev[q], e));
                    }
                    prev[q] = e;
                }
            }
        }
        t.write(out + "/shear");
        writeFileAtomically(out + "/shear_profiles.csv", prof.str());
        summary["shear_rows"] = t.markdown();
        summary["shear_delta_mm"] = fmt(1e3 * ex.penetrationDepth(), 3);
        summary["shear_kHs"] = fmt(ex.omega * std::sqrt(ex.rhoS / ex.muS) * ex.Hs, 3);
    }
    std::map<std::string, double> shearWorst, shearOrder, shearWorstOf;

    // The splitting check on the shear layers: per medium, the L2 error over
    // the cells at the last period's four phases (the largest) over that
    // medium's own largest exact amplitude, and what the run's check estimated
    // (summary.json strategy.splitting_check) and whether it warned.
    void writeGels() {
        Table t({"viscosity_pa_s", "gel_speed_pct", "cells", "strategy", "gel_error_pct", "gel_order", "fluid_error_pct", "fluid_order",
                 "gel_splitting_pct", "gel_discretisation_pct", "fluid_splitting_pct", "fluid_discretisation_pct", "warned", "wall_s"},
                {"eta [Pa s]", "gel max/V %", "cells", "strategy", "gel err %", "order", "fluid err %", "order",
                 "gel splitting est %", "gel discr. est %", "fluid splitting est %", "fluid discr. est %", "warned", "wall [s]"});
        for (double eta : gelViscosities) {
            const an::OscillatingShear ex = shearExact(eta);
            const double H = ex.Hs + ex.Hf, T = 2 * M_PI / ex.omega;
            double ampGel = 0, ampFluid = 0;
            for (int i = 0; i <= 1000; ++i) {
                ampGel = std::max(ampGel, std::abs(ex.amplitude(ex.Hs * i / 1000)));
                ampFluid = std::max(ampFluid, std::abs(ex.amplitude(ex.Hs + ex.Hf * i / 1000)));
            }
            for (const char* s : {"coupled", "segregated"}) {
                double prevGel = NAN, prevFluid = NAN;
                for (int ny : gelCells) {
                    const std::string name = gelName(eta, ny, s);
                    const Series sr = readProbes(runner.folder(name) + "/probes.csv");
                    double eGel = 0, eFluid = 0;
                    for (int q = 0; q < 4; ++q) {
                        const double tq = sr.t.back() - T + q * T / 4;
                        size_t row = 0;
                        for (size_t i = 0; i < sr.t.size(); ++i)
                            if (std::abs(sr.t[i] - tq) < std::abs(sr.t[row] - tq)) row = i;
                        double g2 = 0, f2 = 0;
                        int ng = 0, nf = 0;
                        for (int i = 0; i < ny; ++i) {
                            const double y = (i + 0.5) * H / ny;
                            const double d = sr.column("c" + std::to_string(i) + "_Ux")[row] - ex.velocity(y, sr.t[row]);
                            (y < ex.Hs ? g2 : f2) += d * d;
                            ++(y < ex.Hs ? ng : nf);
                        }
                        eGel = std::max(eGel, 100 * std::sqrt(g2 / ng) / ampGel);
                        eFluid = std::max(eFluid, 100 * std::sqrt(f2 / nf) / ampFluid);
                    }
                    const json sum = runner.summary(name);
                    std::string est[4] = {"", "", "", ""}, warned = "";
                    if (std::string(s) == "segregated") {
                        const json& sc = sum["strategy"]["splitting_check"];
                        for (const json& m : sc["media"]) {
                            const int k = m["medium"].get<std::string>().rfind("material", 0) == 0 ? 0 : 2;
                            est[k] = fmt(100 * m["splitting"].get<double>(), 3);
                            est[k + 1] = fmt(100 * m["discretisation"].get<double>(), 3);
                        }
                        bool w = false;
                        for (const json& line : sum["warnings"]) w = w || line.get<std::string>().find("splitting error") != std::string::npos;
                        warned = w ? "yes" : "no";
                        gelWarned[fmt(eta) + "-" + std::to_string(ny)] = w;
                    }
                    gelError[fmt(eta) + "-" + std::to_string(ny) + "-" + s] = eGel;
                    t.add({fmt(eta), fmt(100 * ampGel / ex.V, 3), std::to_string(ny), s, fmt(eGel, 3),
                           std::isfinite(prevGel) ? fmt(observedOrder(prevGel, eGel), 3) : "", fmt(eFluid, 3),
                           std::isfinite(prevFluid) ? fmt(observedOrder(prevFluid, eFluid), 3) : "", est[0], est[1], est[2], est[3], warned,
                           fmt(sum["wall_time_s"].get<double>(), 3)});
                    prevGel = eGel, prevFluid = eFluid;
                }
            }
        }
        t.write(out + "/shear_gels");
        summary["gel_rows"] = t.markdown();
        // The check over every segregated transient run of the study: which it warned of
        int checked = 0;
        std::string warnedList;
        for (const std::string& name : runNames_) {
            const json sum = runner.summary(name);
            if (!sum["strategy"].contains("splitting_check") || sum["strategy"]["splitting_check"].contains("skipped")) continue;
            ++checked;
            for (const json& line : sum["warnings"])
                if (line.get<std::string>().find("splitting error") != std::string::npos) {
                    warnedList += (warnedList.empty() ? "" : ", ") + name;
                    break;
                }
        }
        summary["splitting_checked"] = std::to_string(checked);
        summary["splitting_warned"] = warnedList.empty() ? "none" : warnedList;
    }
    std::vector<std::string> runNames_;
    std::map<std::string, bool> gelWarned;
    std::map<std::string, double> gelError;

    // The steady profile's error (max and RMS over the cells, over U0) and the
    // RMS's observed order; the start-up's error at t = 10 s against the finest
    // step, and its order.
    void writeSuction() {
        const an::SuctionCouette ex = suctionExact();
        Table t({"cells", "scheme", "strategy", "max_error_pct", "rms_error_pct", "order", "wall_s"},
                {"cells", "convection", "strategy", "max err %", "RMS err %", "order", "wall [s]"});
        const int fine = suctionCells.back();
        std::ostringstream prof;
        prof << "y_m,u_exact_ms,u_linear_ms,u_upwind_ms,u_none_ms\n";
        std::map<std::string, std::vector<double>> finest;
        for (const char* k : {"suction_max_upwind_coupled", "suction_order_upwind_coupled", "suction_strategies",
                              "suction_time_order", "suction_max_linear_segregated", "suction_order_linear_segregated",
                              "suction_max_upwind_segregated", "suction_order_upwind_segregated"})
            summary[k] = "-";  // (the quick study has one scheme, one strategy)
        for (const auto& c : suctionSchemes)
            for (const auto& s : strategies) {
                double prev = NAN;
                for (int ny : suctionCells) {
                    const std::string name = suctionName(ny, c, s);
                    const std::vector<double> u = suctionProfile(name, ny);
                    double e2 = 0, emax = 0;
                    for (int i = 0; i < ny; ++i) {
                        const double e = std::abs(u[i] - ex.velocity((i + 0.5) * ex.h / ny)) / ex.U0;
                        e2 += e * e, emax = std::max(emax, e);
                    }
                    const double rms = 100 * std::sqrt(e2 / ny);
                    const std::string order = std::isfinite(prev) ? fmt(observedOrder(prev, rms), 3) : "";
                    t.add({std::to_string(ny), c, s, fmt(100 * emax, 3), fmt(rms, 3), order,
                           fmt(runner.summary(name)["wall_time_s"].get<double>(), 3)});
                    if (ny == fine) {
                        if (s == "coupled") finest[c] = u;
                        summary["suction_max_" + c + "_" + s] = fmt(100 * emax, 3);
                        if (std::isfinite(prev)) summary["suction_order_" + c + "_" + s] = fmt(observedOrder(prev, rms), 3);
                    }
                    prev = rms;
                }
            }
        {  // without the term
            const std::string name = suctionName(fine, "none", "coupled");
            finest["none"] = suctionProfile(name, fine);
            double emax = 0;
            for (int i = 0; i < fine; ++i) emax = std::max(emax, std::abs(finest["none"][i] - ex.velocity((i + 0.5) * ex.h / fine)) / ex.U0);
            t.add({std::to_string(fine), "none", "coupled", fmt(100 * emax, 3), "", "",
                   fmt(runner.summary(name)["wall_time_s"].get<double>(), 3)});
            summary["suction_max_none"] = fmt(100 * emax, 3);
        }
        if (!quick) {  // the strategies' difference on the finest mesh
            double d = 0;
            const std::vector<double> seg = suctionProfile(suctionName(fine, "linear", "segregated"), fine);
            for (int i = 0; i < fine; ++i) d = std::max(d, std::abs(seg[i] - finest["linear"][i]));
            summary["suction_strategies"] = fmt(d / ex.U0, 2);
        }
        for (int i = 0; i < fine; ++i) {
            prof << fmt((i + 0.5) * ex.h / fine, 8) << ',' << fmt(ex.velocity((i + 0.5) * ex.h / fine), 8);
            for (const char* c : {"linear", "upwind"}) prof << ',' << (finest.count(c) ? fmt(finest[c][i], 8) : "nan");
            prof << ',' << fmt(finest["none"][i], 8) << '\n';
        }
        t.write(out + "/suction");
        writeFileAtomically(out + "/suction_profiles.csv", prof.str());
        summary["suction_rows"] = t.markdown();
        summary["suction_cells"] = std::to_string(fine);
        summary["suction_re"] = fmt(ex.reynolds(), 3);
        summary["suction_delta"] = fmt(ex.nu / ex.V, 3);
        // The start-up at t = 10 s
        Table tt({"steps", "dt_s", "max_diff_pct", "order", "wall_s"}, {"steps to 10 s", "dt [s]", "max abs(u - u_ref)/U0 %", "order", "wall [s]"});
        const int ref = quick ? suctionSteps.back() : kSuctionTimeReference;
        const std::vector<double> uref = suctionProfile(suctionTimeName(ref), kSuctionTimeCells);
        double prev = NAN;
        for (int n : suctionSteps) {
            if (n == ref) continue;
            const std::vector<double> u = suctionProfile(suctionTimeName(n), kSuctionTimeCells);
            double d = 0;
            for (int i = 0; i < kSuctionTimeCells; ++i) d = std::max(d, std::abs(u[i] - uref[i]) / ex.U0);
            const std::string order = std::isfinite(prev) ? fmt(observedOrder(prev, d), 3) : "";
            tt.add({std::to_string(n), fmt(10.0 / n, 4), fmt(100 * d, 3), order,
                    fmt(runner.summary(suctionTimeName(n))["wall_time_s"].get<double>(), 3)});
            if (std::isfinite(prev)) summary["suction_time_order"] = fmt(observedOrder(prev, d), 3);
            prev = d;
        }
        tt.write(out + "/suction_time");
        summary["suction_time_rows"] = tt.markdown();
        summary["suction_time_ref"] = std::to_string(ref);
    }

    void writeFigures() const {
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

    std::map<std::string, double> finestR, finestT, finestJ, cylFinest, cylFinestMean;
    std::map<std::string, std::map<int, double>> oddEvenWorst;  // closure | strategy -> mesh k -> % of the pulse

    void writeReadme() {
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
};

}  // namespace

int main(int argc, char** argv) { return studyMain<FsiStudy>(argc, argv, "study_fsi", usage, "reports/fsi"); }
