// Part 5 of study-fsi (issue 40): plane pulses on pairs the first part did not
// choose -- a solid slower than the fluid (water on a rubber-like solid, c_s =
// 131 m/s against c_f = 1483 m/s) and an extreme impedance ratio (air on
// aluminium, Z_s/Z_f = 4.1e4) -- on a ladder of N cells per pulse length in the
// slower medium, with each error measured where it is meant:
//  - at the interface: R (reflected over incident, both at the far fluid
//    probe) and T at the interface (-sigma_xx of the first solid cells over
//    the incident);
//  - over the path: the incident's change between the two fluid probes and the
//    transmitted's from the interface to the solid probe, each 2 pulse lengths
//    of its own medium.
// Three ladders, both time schemes (BDF2, Euler): space and time refined
// together (Courant number 0.5 in the slower medium: 2N steps per pulse; the
// observed orders); space alone (400 steps per pulse); time alone (N = 80).
// The space ladder's propagation errors are the measured table the scene
// check's resolution warning takes its threshold from (solver/scene/scene.cpp,
// "cells per pulse length").
#pragma once
#include "plane_wave.hpp"
#include "study.hpp"
#include <cmath>
#include <map>
#include <set>

namespace unifsi::study {

// The extreme of v over t in [from, to): the largest value, or (absolute) the
// value of largest modulus, with its sign.
inline double peakOf(const std::vector<double>& t, const std::vector<double>& v, double from, double to, bool absolute) {
    double best = 0;
    for (size_t i = 0; i < t.size(); ++i)
        if (t[i] >= from && t[i] < to && (absolute ? std::abs(v[i]) > std::abs(best) : v[i] > best)) best = v[i];
    return best;
}

// The mean of a quantity on the two cells either side of a probe's point:
// the columns PROBE_a_Q and PROBE_b_Q.
inline std::vector<double> faceSignal(const Series& s, const std::string& probe, const std::string& q) {
    const auto &a = s.column(probe + "_a_" + q), &b = s.column(probe + "_b_" + q);
    std::vector<double> m(a.size());
    for (size_t i = 0; i < a.size(); ++i) m[i] = 0.5 * (a[i] + b[i]);
    return m;
}

struct WavePair {
    std::string id, label;
    analytic::PlaneWaveInterface w;
    double p0;  // the pulse's amplitude [Pa]: 1e5 in water, 100 in air (acoustic)
};

class UnseenPairs {
public:
    // Each medium's lengths are in its own pulse lengths l = c tau, so that
    // the signals' windows are in units of tau alike for every pair: fluid
    // [0, 3.5 l_f] with its probes at 0.5 l_f and 2.5 l_f, solid 3.5 l_s
    // beyond with its probe 2 l_s in; the pulse's peak meets the interface at 4 tau.
    static constexpr double kTau = 1.35e-4, kFluidLengths = 3.5, kNearProbe = 0.5, kFarProbe = 2.5, kSolidLengths = 3.5,
                            kSolidProbe = 2.0;

    static const std::vector<WavePair>& pairs() {
        static const std::vector<WavePair> p = {
            {"rubber", "water on a rubber-like solid (E 5 MPa, nu 0.45, rho 1100: c_s 131 m/s < c_f)", {1000, 2.2e9, 5e6, 0.45, 1100}, 1e5},
            {"air", "air on aluminium (Z_s/Z_f 4.1e4)", {1.2, 1.4 * 101325, 70e9, 0.33, 2700}, 100},
        };
        return p;
    }
    explicit UnseenPairs(bool quick)
        : ladder(quick ? std::vector<int>{5, 10} : std::vector<int>{5, 10, 20, 40, 80}),
          spaceLadder(quick ? std::vector<int>{5, 10} : std::vector<int>{5, 10, 20, 40}),
          timeLadder(quick ? std::vector<int>{10, 20} : std::vector<int>{10, 20, 40, 80, 160, 320, 640, 1280}),
          schemes(quick ? std::vector<std::string>{"bdf2"} : std::vector<std::string>{"bdf2", "euler"}) {}
    // The other resolution of each one-sided ladder: the space ladder's steps
    // per pulse (Euler's first-order damping needs ten times BDF2's to leave
    // the cells' error visible), the time ladder's cells per pulse
    static int spaceSteps(const std::string& scheme) { return scheme == "euler" ? 4000 : 400; }
    static constexpr int kTimeCells = 80;

    // N cells per pulse length in the slower medium, S steps per pulse
    static std::string name(const WavePair& p, int n, int steps, const std::string& scheme) {
        return "pair-" + p.id + "-n" + std::to_string(n) + "-s" + std::to_string(steps) + "-" + scheme;
    }
    // The scene: a 1D column (one row of square cells), cell-pressure
    // closures, the coupled strategy.
    static json scene(const WavePair& p, int n, int steps, const std::string& scheme) {
        const double cf = p.w.fluidSpeed(), cs = p.w.solidSpeed(), slow = std::min(cf, cs);
        const double dx = slow * kTau / n;
        const long nf = std::lround(kFluidLengths * cf * kTau / dx), ns = std::lround(kSolidLengths * cs * kTau / dx);
        const double xi = nf * dx;  // the interface
        json probes = json::array();
        auto probe = [&](const std::string& nm, double x, json q) { probes.push_back({{"name", nm}, {"point", {x, dx / 2}}, {"quantity", q}}); };
        // Each signal on the two cells either side of its point, averaged (the odd-even wave: part 1)
        const double xn = dx * std::lround(kNearProbe * cf * kTau / dx), xf = dx * std::lround(kFarProbe * cf * kTau / dx),
                     xs = xi + dx * std::lround(kSolidProbe * cs * kTau / dx);
        probe("near_a", xn - dx / 2, {"p"});
        probe("near_b", xn + dx / 2, {"p"});
        probe("fluid_a", xf - dx / 2, {"p"});
        probe("fluid_b", xf + dx / 2, {"p"});
        probe("side_a", xi + dx / 2, {"sigma"});  // the first two solid cells: the interface's value
        probe("side_b", xi + 1.5 * dx, {"sigma"});
        probe("solid_a", xs - dx / 2, {"sigma"});
        probe("solid_b", xs + dx / 2, {"sigma"});
        const double dt = kTau / steps;
        return {{"title", "plane pulse, " + p.label + ", " + std::to_string(n) + " cells per pulse length in the slower medium, " +
                              std::to_string(steps) + " steps per pulse"},
                {"formulation", "velocity-pressure"}, {"plane", "strain"}, {"pressure_bc", "cell-pressure"},
                {"mesh", {{"type", "rectangle"}, {"length", (nf + ns) * dx}, {"height", dx}, {"nx", nf + ns}, {"ny", 1}}},
                {"material", {{"E", p.w.E}, {"nu", p.w.nu}, {"rho", p.w.rhoS}}},
                {"regions", {{{"name", p.id == "air" ? "air" : "water"}, {"fluid", {{"rho", p.w.rhoF}, {"bulk_modulus", p.w.K}}},
                              {"cells", {{"box", {{0, 0}, {xi, dx}}}}}}}},
                {"boundaries", {{"left", {{"type", "pressure"}, {"pressure", p.p0}, {"history", {{"type", "pulse"}, {"duration", kTau}}}}},
                                {"right", {{"type", "fixed"}}}, {"bottom", {{"type", "symmetry"}}}, {"top", {{"type", "symmetry"}}}}},
                {"time", {{"scheme", scheme}, {"dt", dt}, {"end", dt * std::lround(7.5 * kTau / dt)}}},
                {"solver", {{"strategy", "coupled"}}},
                {"probes", probes}};
    }
    // Each ladder's (N, S)
    std::vector<std::pair<int, int>> together() const { return map(ladder, [](int n) { return std::pair{n, 2 * n}; }); }
    std::vector<std::pair<int, int>> space(const std::string& scheme) const {
        const int st = spaceSteps(scheme);
        return map(spaceLadder, [st](int n) { return std::pair{n, st}; });
    }
    std::vector<std::pair<int, int>> time() const { return map(timeLadder, [](int s) { return std::pair{kTimeCells, s}; }); }
    std::vector<Run> plan() const {
        std::vector<Run> runs;
        std::set<std::string> seen;
        for (const auto& p : pairs())
            for (const auto& s : schemes)
                for (const auto& l : {together(), space(s), time()})
                    for (const auto& [n, st] : l)
                        if (seen.insert(name(p, n, st, s)).second) runs.push_back({name(p, n, st, s), scene(p, n, st, s)});
        return runs;
    }

    struct Errors {
        double R = NAN, Tiface = NAN, Tpath = NAN, fluidPath = NAN, solidPath = NAN;  // % each
    };
    // The errors of one run (every % of its exact value).
    static Errors errorsOf(const WavePair& p, const Series& sr) {
        // the largest |v| in [from, to) tau
        auto peak = [&](const std::vector<double>& v, double from, double to) { return peakOf(sr.t, v, from * kTau, to * kTau, true); };
        // Windows (tau): the incident passes the near probe in [0.5, 1.5] (the
        // reflected: after 6.5), the far one in [2.5, 3.5], the reflected the
        // far one in [4.5, 5.5]; the transmitted the first solid cells in
        // [3.5, 4.5], the solid probe in [5.5, 6.5] (its echo: after 8.5).
        const std::vector<double> fp = faceSignal(sr, "fluid", "p"), side = faceSignal(sr, "side", "sxx"),
                                  solid = faceSignal(sr, "solid", "sxx");
        const double inc = peak(fp, 0, 4), ref = peak(fp, 4, 7.5), sSide = -peak(side, 0, 6), sPath = -peak(solid, 0, 7.75);
        const double near = peak(faceSignal(sr, "near", "p"), 0, 2.5);
        Errors e;
        e.R = 100 * (ref / inc / p.w.reflection() - 1);
        e.Tiface = 100 * (sSide / inc / p.w.transmission() - 1);
        e.Tpath = 100 * (sPath / inc / p.w.transmission() - 1);
        e.fluidPath = 100 * (inc / near - 1);
        e.solidPath = 100 * (sPath / sSide - 1);
        return e;
    }

    // pairs.md (space and time together), pairs_space.md, pairs_time.md
    // (.csv, .tex), and the README's values
    void write(const Runner& runner, const std::string& out, std::map<std::string, std::string>& summary) {
        Table t({"pair", "zs_over_zf", "cs_over_cf", "scheme", "cells_per_pulse", "steps_per_pulse", "cells", "R_error_pct",
                 "T_interface_error_pct", "T_path_error_pct", "fluid_path_error_pct", "solid_path_error_pct", "wall_s"},
                {"pair", "Z_s/Z_f", "c_s/c_f", "scheme", "cells per pulse (slower medium)", "steps per pulse", "cells", "R err %",
                 "T at the interface err %", "T after the path err %", "fluid path %", "solid path %", "wall [s]"});
        std::ostringstream orders;
        auto errorsOfRun = [&](const WavePair& p, int n, int st, const std::string& s) {
            const std::string nm = name(p, n, st, s);
            const Errors e = errorsOf(p, readProbes(runner.folder(nm) + "/probes.csv"));
            const json sm = runner.summary(nm);
            t.add({p.id, fmt(p.w.solidImpedance() / p.w.fluidImpedance(), 3), fmt(p.w.solidSpeed() / p.w.fluidSpeed(), 3), s,
                   std::to_string(n), std::to_string(st), std::to_string(sm["cells"].get<long>()), fmt(e.R, 3), fmt(e.Tiface, 3),
                   fmt(e.Tpath, 3), fmt(e.fluidPath, 3), fmt(e.solidPath, 3), fmt(sm["wall_time_s"].get<double>(), 3)});
            return e;
        };
        // The slower medium's propagation error (the solid's path for the rubber, the fluid's for the air)
        auto slowPath = [](const WavePair& p, const Errors& e) { return p.w.solidSpeed() < p.w.fluidSpeed() ? e.solidPath : e.fluidPath; };
        Table sp({"pair", "slower_medium", "scheme", "cells_per_pulse", "steps_per_pulse", "path_error_pct"},
                 {"pair", "slower medium", "scheme", "cells per pulse", "steps per pulse", "propagation error over 2 pulse lengths %"});
        Table tp(sp.columns, sp.headers);
        std::ostringstream spaceRows, timeRows;
        for (const auto& p : pairs()) {
            const std::string slow = p.w.solidSpeed() < p.w.fluidSpeed() ? "solid" : "fluid";
            for (const auto& s : schemes) {
                std::vector<Errors> es;
                for (const auto& [n, st] : together()) es.push_back(errorsOfRun(p, n, st, s));
                auto ord = [&](double Errors::*m) {  // the observed order from the last two meshes
                    const size_t k = es.size();
                    const double a = std::abs(es[k - 2].*m), b = std::abs(es[k - 1].*m);
                    return b > 0 && a > 0 ? fmt(observedOrder(a, b), 3) : std::string("-");
                };
                const Errors& f = es.back();
                orders << "| " << p.id << " | " << s << " | " << fmt(f.R, 3) << " | " << ord(&Errors::R) << " | " << fmt(f.Tiface, 3)
                       << " | " << ord(&Errors::Tiface) << " | " << fmt(f.Tpath, 3) << " | " << ord(&Errors::Tpath) << " |\n";
                std::vector<double> e1, e2;
                spaceRows << "| " << p.id << " (" << slow << ") | " << s;
                for (const auto& [n, st] : space(s)) {
                    e1.push_back(slowPath(p, errorsOf(p, readProbes(runner.folder(name(p, n, st, s)) + "/probes.csv"))));
                    sp.add({p.id, slow, s, std::to_string(n), std::to_string(st), fmt(e1.back(), 3)});
                    spaceRows << " | " << fmt(e1.back(), 3);
                }
                const std::string n1 = levelFor(spaceLadder, e1, 1.0);
                spaceRows << " | " << n1 << " |\n";
                timeRows << "| " << p.id << " (" << slow << ") | " << s;
                for (const auto& [n, st] : time()) {
                    e2.push_back(slowPath(p, errorsOf(p, readProbes(runner.folder(name(p, n, st, s)) + "/probes.csv"))));
                    tp.add({p.id, slow, s, std::to_string(n), std::to_string(st), fmt(e2.back(), 3)});
                    timeRows << " | " << fmt(e2.back(), 3);
                }
                timeRows << " | " << levelFor(timeLadder, e2, 1.0) << " |\n";
            }
        }
        t.write(out + "/pairs");
        sp.write(out + "/pairs_space");
        tp.write(out + "/pairs_time");
        summary["pairs_rows"] = t.markdown();
        summary["pairs_orders"] = orders.str();
        auto head = [](const std::string& what, const std::vector<int>& l) {
            std::string h = "| pair (slower medium) | scheme", r = "|---|---";
            for (int n : l) h += " | " + std::to_string(n), r += "|---";
            return h + " | " + what + " for 1% |\n" + r + "|---|";
        };
        summary["pairs_space_head"] = head("N", spaceLadder);
        summary["pairs_space"] = spaceRows.str();
        summary["pairs_time_head"] = head("S", timeLadder);
        summary["pairs_time"] = timeRows.str();
        summary["pairs_finest"] = std::to_string(ladder.back());
        summary["pairs_space_steps"] = std::to_string(spaceSteps("bdf2")) + " (BDF2) or " + std::to_string(spaceSteps("euler")) + " (Euler)";
        summary["pairs_time_cells"] = std::to_string(kTimeCells);
    }

private:
    const std::vector<int> ladder;                 // cells per pulse length in the slower medium (2N steps per pulse)
    const std::vector<int> spaceLadder, timeLadder;  // N at kSpaceSteps; S at kTimeCells
    const std::vector<std::string> schemes;

    template <class F>
    static std::vector<std::pair<int, int>> map(const std::vector<int>& v, F f) {
        std::vector<std::pair<int, int>> r;
        for (int x : v) r.push_back(f(x));
        return r;
    }
    // The level (N or S) at which |error| falls to `target` %, interpolated in
    // log-log between the ladder's points; "> last" if it is not reached.
    static std::string levelFor(const std::vector<int>& levels, const std::vector<double>& errors, double target) {
        for (size_t i = 0; i < errors.size(); ++i) {
            const double e = std::abs(errors[i]);
            if (e > target) continue;
            if (i == 0) return "< " + std::to_string(levels[0]);
            const double e0 = std::abs(errors[i - 1]);
            const double s = std::log(target / e0) / std::log(e / e0);
            return fmt(std::exp(std::log(levels[i - 1]) + s * std::log(double(levels[i]) / levels[i - 1])), 3);
        }
        return "> " + std::to_string(levels.back());
    }
};

}  // namespace unifsi::study
