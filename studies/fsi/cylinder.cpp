// study_fsi, Part 2: the Lame cylinder with its gas inside (Eqs. 17-20): the interface ratio p_si/p_fi over h/r_i.
#include "fsi_study.hpp"
#include <algorithm>
#include <cmath>

namespace unifsi::study::fsi {

json FsiStudy::cylSegScene(double x, int ns, const std::string& c) const {
    json j = cylScene(x, ns, c);
    j["solver"] = {{"strategy", "segregated"}, {"tolerance", 2e-9}, {"max_outer", 20000}};
    return j;
}

json FsiStudy::cylScene(double x, int ns, const std::string& closure) const {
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

std::vector<int> FsiStudy::wallCells(double x) const {
    std::vector<int> v = solidCells;
    if (!quick && x >= 0.5) v.push_back(2 * v.back());
    return v;
}

std::vector<Run> FsiStudy::planCylinder() const {
    std::vector<Run> runs;
    for (double x : ratios)
        for (int ns : wallCells(x))
            for (const auto& c : cylClosures) runs.push_back({cylName(x, ns, c), cylScene(x, ns, c)});
    for (double x : ratios)
        for (const auto& c : cylClosures)
            if (segregatedCylinder(x, c)) runs.push_back({cylSegName(x, solidCells.front(), c), cylSegScene(x, solidCells.front(), c)});
    return runs;
}

void FsiStudy::writeCylinder() {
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

}  // namespace unifsi::study::fsi
