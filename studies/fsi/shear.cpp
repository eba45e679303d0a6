// study_fsi, Part 3: oscillating shear through a viscous layer into a gel, and the gels of the splitting check.
#include "fsi_study.hpp"
#include <algorithm>
#include <cmath>

namespace unifsi::study::fsi {

std::string FsiStudy::shearName(int ny, const std::string& c, const std::string& s) {
    return "shear-" + std::to_string(ny) + "-" + c + "-" + s;
}

std::string FsiStudy::gelName(double eta, int ny, const std::string& s) {
    return eta == 1 ? shearName(ny, "cell-pressure", s) : "gel-" + fmt(eta) + "-" + std::to_string(ny) + "-" + s;
}

json FsiStudy::shearScene(int ny, const std::string& closure, const std::string& strategy, double eta) const {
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

std::vector<Run> FsiStudy::planShear() const {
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

an::OscillatingShear FsiStudy::shearExact(double eta) const {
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

void FsiStudy::writeShear() {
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

void FsiStudy::writeGels() {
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

}  // namespace unifsi::study::fsi
