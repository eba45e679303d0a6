// study_fsi, Part 1: a plane pulse at normal incidence on a fluid-solid interface (three pairs), R, T and the pressure jump.
#include "fsi_study.hpp"
#include <algorithm>
#include <cmath>

namespace unifsi::study::fsi {

std::string FsiStudy::waveName(const Pair& p, int k, const std::string& c, const std::string& s) {
    return "wave-" + p.id + "-k" + std::to_string(k) + "-" + c + "-" + s;
}

json FsiStudy::waveScene(const Pair& p, int k, const std::string& closure, const std::string& strategy) const {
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

json FsiStudy::snapshotScene() const {
    const int k = levels.size() > 2 ? levels[2] : levels.back();
    json j = waveScene(pairs[0], k, waveClosures[0], strategies[0]);
    const double dt = j["time"]["dt"].get<double>();
    j["time"]["end"] = dt * std::lround((kInterface / pairs[0].w.fluidSpeed() + 0.5 * kPulse) / dt);
    j.erase("probes");
    return j;
}

std::vector<Run> FsiStudy::planWaves() const {
    std::vector<Run> runs{{snapshotName(), snapshotScene()}};
    for (const auto& p : pairs)
        for (int k : levels)
            for (const auto& c : waveVariants)
                for (const auto& s : strategies) runs.push_back({waveName(p, k, c, s), waveScene(p, k, c, s)});
    return runs;
}

void FsiStudy::writeWaves() {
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

}  // namespace unifsi::study::fsi
