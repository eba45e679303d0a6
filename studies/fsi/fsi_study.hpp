// study_fsi's shared part (studies/study_fsi.cpp: its parts, main, the
// figures and the README): the study's class, its meshes and closures, and
// the wave pairs.  One file per case: waves.cpp (part 1), cylinder.cpp (2),
// shear.cpp (3, and the gels of the splitting check), suction.cpp (4); part 5
// is fsi_pairs.hpp.
#pragma once
#include "../fsi_pairs.hpp"
#include "lame.hpp"
#include "oscillating_shear.hpp"
#include "plane_wave.hpp"
#include "suction_couette.hpp"
#include "../study.hpp"
#include <map>
#include <string>
#include <vector>

namespace unifsi::study::fsi {

namespace an = unifsi::analytic;


struct Pair {
    std::string id, label;
    an::PlaneWaveInterface w;
};
// Water on three solids: steel (Z_s/Z_f = 31), PMMA (2.2) and a light foam
// (0.30, R < 0).  Steel 1020 and PMMA as the ultrasonic tables give them
// (c_L 5890 and 2750 m/s); the foam's moduli chosen for c_L = 1500 m/s.
inline const std::vector<Pair> pairs = {
    {"steel", "water on steel", {1000, 2.2e9, 200e9, 0.3, 7850}},
    {"pmma", "water on PMMA", {1000, 2.2e9, 5.6e9, 0.35, 1190}},
    {"foam", "water on a light foam", {1000, 2.2e9, 5.014e8, 0.3, 300}},
};
inline const std::vector<std::string> closures = {"cell-pressure", "traction-balance", "normal-momentum"};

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

    void run(int jobs);

private:
    const std::string out;
    const bool quick;
    Runner runner;
    const std::vector<int> levels;  // mesh k: dx = 5 mm / k, dt = 1.6875 us / k (fluid Courant 0.5)
    const std::vector<std::string> waveClosures, waveVariants, strategies, cylClosures;
    // The waves also with the side's and the interface's conditions apart:
    // "a+b" is pressure_bc a at the pulse's side, interface_pressure_bc b.
    static std::vector<std::string> withMixed(std::vector<std::string> v);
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

    static std::string waveName(const Pair& p, int k, const std::string& c, const std::string& s);
    static std::string cylName(double x, int ns, const std::string& c) { return "cyl-" + fmt(x) + "-" + std::to_string(ns) + "-" + c; }
    // The segregated static loop on the coarsest wall mesh (its residual stalls
    // near 1e-9 with a fluid: tolerance 2e-9).
    static std::string cylSegName(double x, int ns, const std::string& c) { return cylName(x, ns, c) + "-segregated"; }
    // Cell pressure only: the others lag the interface's pressure correction,
    // which the gas answers with a gain of about K/mu; the scene is warned of.
    // Not in the quick study: on 4 wall cells at h/r_i = 2 the loop stalls at
    // a residual of 4.2e-9 (tolerance 2e-9).
    bool segregatedCylinder(double, const std::string& c) const { return !quick && c == "cell-pressure"; }
    json cylSegScene(double x, int ns, const std::string& c) const;

    json waveScene(const Pair& p, int k, const std::string& closure, const std::string& strategy) const;

    // The snapshot: water on steel on the third mesh, stopped when the pulse's
    // peak reaches the interface (0.5 m / c_f + T/2: its fields.csv is the
    // profile along the axis, both media, with the jump).
    static std::string snapshotName() { return "wave-steel-snapshot"; }
    json snapshotScene() const;

    std::vector<Run> planWaves() const;

    // The gas annulus [r_i - g, r_i] inside the wall [r_i, r_i + h] (r_i = 1),
    // g = min(h, 0.5) so that the radial cells are of one size, the wall's ns.
    static double gasThickness(double x) { return std::min(x, 0.5); }
    json cylScene(double x, int ns, const std::string& closure) const;
    // 3. The shear layers: probes at every cell centre, recorded every quarter
    // period; 20 periods, the last one compared.
    static std::string shearName(int ny, const std::string& c, const std::string& s);
    static std::string gelName(double eta, int ny, const std::string& s);
    json shearScene(int ny, const std::string& closure, const std::string& strategy, double eta = 1) const;
    std::vector<Run> planShear() const;
    an::OscillatingShear shearExact(double eta = 1) const;

    // 4. Couette flow with suction: probes at every cell centre.  Steady runs
    // (60 s, 300 steps: the slowest mode decays as exp(-0.35 t/s)) per mesh,
    // scheme and strategy; one without the term (300 s: its slowest mode decays
    // as exp(-nu pi^2 t/h^2), 0.099/s); the start-up read at t = 10 s on 64
    // cells with 20 to 160 steps, against 640.
    static std::string suctionName(int ny, const std::string& scheme, const std::string& s);
    static std::string suctionTimeName(int steps) { return "suction-t10-" + std::to_string(steps); }
    static constexpr int kSuctionTimeCells = 64, kSuctionTimeReference = 640;
    json suctionScene(int ny, const std::string& scheme, const std::string& strategy) const;
    json suctionTimeScene(int steps) const;
    std::vector<Run> planSuction() const;
    an::SuctionCouette suctionExact() const;
    // The last recorded u of every cell of a run
    std::vector<double> suctionProfile(const std::string& name, int ny) const;

    // The wall cells of a ratio: one more level for the thick walls, whose
    // first ring's pressure is first order with a large constant.
    std::vector<int> wallCells(double x) const;
    std::vector<Run> planCylinder() const;

    // 1. The waves: per pair, mesh, closure and strategy, R, T and the jump.
    void writeWaves();

    // 2. The cylinder: p_si/p_fi (the wall's first ring over the gas's last), the gas's spread.
    void writeCylinder();

    // The L2 error of u over the cells at the last period's four phases, over
    // the largest velocity amplitude in the layers, and its observed order.
    void writeShear();
    std::map<std::string, double> shearWorst, shearOrder, shearWorstOf;

    // The splitting check on the shear layers: per medium, the L2 error over
    // the cells at the last period's four phases (the largest) over that
    // medium's own largest exact amplitude, and what the run's check estimated
    // (summary.json strategy.splitting_check) and whether it warned.
    void writeGels();
    std::vector<std::string> runNames_;
    std::map<std::string, bool> gelWarned;
    std::map<std::string, double> gelError;

    // The steady profile's error (max and RMS over the cells, over U0) and the
    // RMS's observed order; the start-up's error at t = 10 s against the finest
    // step, and its order.
    void writeSuction();

    void writeFigures() const;

    std::map<std::string, double> finestR, finestT, finestJ, cylFinest, cylFinestMean;
    std::map<std::string, std::map<int, double>> oddEvenWorst;  // closure | strategy -> mesh k -> % of the pulse

    void writeReadme();
};

}  // namespace unifsi::study::fsi
