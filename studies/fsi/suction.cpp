// study_fsi, Part 4: the convective term on Couette flow with uniform suction, steady and the start-up in time.
#include "fsi_study.hpp"
#include <algorithm>
#include <cmath>

namespace unifsi::study::fsi {

std::string FsiStudy::suctionName(int ny, const std::string& scheme, const std::string& s) {
    return "suction-" + std::to_string(ny) + "-" + scheme + "-" + s;
}

json FsiStudy::suctionScene(int ny, const std::string& scheme, const std::string& strategy) const {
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

json FsiStudy::suctionTimeScene(int steps) const {
    json j = suctionScene(kSuctionTimeCells, "linear", "coupled");
    j["time"]["end"] = 10.0;
    j["time"]["dt"] = 10.0 / steps;  // (the ramp's end, 5 s, on a step)
    j["output"] = {{"probe_every", steps}};
    return j;
}

std::vector<Run> FsiStudy::planSuction() const {
    std::vector<Run> runs;
    for (int ny : suctionCells)
        for (const auto& c : suctionSchemes)
            for (const auto& s : strategies) runs.push_back({suctionName(ny, c, s), suctionScene(ny, c, s)});
    runs.push_back({suctionName(suctionCells.back(), "none", "coupled"), suctionScene(suctionCells.back(), "none", "coupled")});
    for (int n : suctionSteps) runs.push_back({suctionTimeName(n), suctionTimeScene(n)});
    if (!quick) runs.push_back({suctionTimeName(kSuctionTimeReference), suctionTimeScene(kSuctionTimeReference)});
    return runs;
}

an::SuctionCouette FsiStudy::suctionExact() const {
    const json j = loadJson("studies/scenes/fsi_suction.json");
    const json& fl = j["regions"][0]["fluid"];
    const json& top = j["boundaries"]["top"]["velocity"];
    return {top[0].get<double>(), top[1].get<double>(), fl["viscosity"].get<double>() / fl["rho"].get<double>(),
            j["mesh"]["height"].get<double>()};
}

std::vector<double> FsiStudy::suctionProfile(const std::string& name, int ny) const {
    const Series sr = readProbes(runner.folder(name) + "/probes.csv");
    std::vector<double> u(ny);
    for (int i = 0; i < ny; ++i) u[i] = sr.column("c" + std::to_string(i) + "_Ux").back();
    return u;
}

void FsiStudy::writeSuction() {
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

}  // namespace unifsi::study::fsi
