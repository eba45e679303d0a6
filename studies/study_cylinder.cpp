// study_cylinder: the Lame thick-walled cylinder (the paper's Eq. 17 and
// Figure 2) on a curvilinear quarter annulus -- radial profiles, mesh
// convergence on orthogonal and skewed grids for both formulations and both
// pressure conditions, and the solid-gas pressure jump at the interface as the
// wall thins.
//
// Static solves with the coupled strategy: each mesh's converged answer of
// its own equations (the velocity-pressure one solves for U and p, it does not
// copy the displacement solution).
#include "lame.hpp"
#include "study.hpp"
#include <cmath>
#include <cstring>
#include <iostream>
#include <map>

using namespace unifsi;
using namespace unifsi::study;
namespace an = unifsi::analytic;

namespace {

const char* usage = R"(study_cylinder - the Lame cylinder on a curvilinear grid (the paper's Eq. 17)

Usage: study_cylinder [--out DIR] [--quick] [--jobs N]
  --out DIR   where to write (default reports/cylinder)
  --quick     coarse meshes only (for the tests)
  --jobs N    N runs at a time, each in its own process (default 1)
Writes convergence.csv/.md, interface.csv/.md, profiles_45deg.csv, fig_profiles_45deg,
fig_interface (.png, .svg), README.md and the runs under DIR/runs/; regenerates
reports/index.md.  Runs whose scene and program version are unchanged are not rerun.
)";

struct Variant {
    std::string id, formulation, pressureBC;  // pressureBC empty for the displacement formulation
};

// Cell values of one run, with the analytic solution at each centroid.
struct CellError {
    double l2u = 0, maxu = 0, l2t = 0, maxt = 0, l2p = 0, maxp = 0;
};

// The cells of one run (fields.csv: the polar components about the centre).
struct Fields {
    std::vector<double> x, y, Dr, srr, stt, szz, p;
};

Fields readFields(const std::string& path) {
    const CellTable t = readFieldsCsv(path);
    return {t.column("x"), t.column("y"), t.column("Dr"), t.column("srr"), t.column("stt"), t.column("szz"), t.column("p")};
}

// Polar components at cell i: radius, u_r, sigma_rr, sigma_tt.
struct Polar { double r, ur, srr, stt; };
Polar polar(const Fields& f, size_t i) { return {std::hypot(f.x[i], f.y[i]), f.Dr[i], f.srr[i], f.stt[i]}; }

// Volume-weighted L2 and max errors, each relative to the largest analytic magnitude.
CellError errors(const Fields& f, const Mesh& mesh, const an::LameCylinder& c) {
    CellError e;
    double V = 0, maxU = 0, maxT = 0, maxP = std::abs(c.solidPressure(c.a));
    for (size_t i = 0; i < f.x.size(); ++i) {
        const Polar q = polar(f, i);
        maxU = std::max(maxU, std::abs(c.radialDisplacement(q.r)));
        maxT = std::max(maxT, std::abs(c.sigmaTT(q.r)));
    }
    for (size_t i = 0; i < f.x.size(); ++i) {
        const Polar q = polar(f, i);
        const double eu = (q.ur - c.radialDisplacement(q.r)) / maxU, et = (q.stt - c.sigmaTT(q.r)) / maxT,
                     ep = (f.p[i] - c.solidPressure(q.r)) / maxP;
        const double w = mesh.V[i];
        V += w;
        e.l2u += w * eu * eu; e.l2t += w * et * et; e.l2p += w * ep * ep;
        e.maxu = std::max(e.maxu, std::abs(eu)); e.maxt = std::max(e.maxt, std::abs(et)); e.maxp = std::max(e.maxp, std::abs(ep));
    }
    e.l2u = std::sqrt(e.l2u / V); e.l2t = std::sqrt(e.l2t / V); e.l2p = std::sqrt(e.l2p / V);
    return e;
}

std::string order(double coarse, double fine) {
    return coarse > 0 && fine > 0 ? fmt(std::log2(coarse / fine), 3) : "";
}

}  // namespace

int main(int argc, char** argv) {
    StudyArgs args{"reports/cylinder"};
    if (int rc = parseStudyArgs(argc, argv, "study_cylinder", usage, args); rc >= 0) return rc;
    const std::string out = args.out;
    const bool quick = args.quick;
    try {
        const json base = loadJson("studies/scenes/cylinder.json");
        const double E = base["material"]["E"].get<double>(), nu = base["material"]["nu"].get<double>();
        const double pfi = base["boundaries"]["left"]["pressure"].get<double>();
        const std::vector<Variant> variants = {{"displacement", "displacement", ""},
                                               {"vp-traction-balance", "velocity-pressure", "traction-balance"},
                                               {"vp-normal-momentum", "velocity-pressure", "normal-momentum"}};
        auto scene = [&](const Variant& v, double ri, double h, int nr, int nt, double skew) {
            json j = base;
            j["mesh"]["inner_radius"] = ri;
            j["mesh"]["thickness"] = h;
            j["mesh"]["nx"] = nr;
            j["mesh"]["ny"] = nt;
            j["mesh"]["skew"] = skew;
            j["formulation"] = v.formulation;
            if (!v.pressureBC.empty()) j["pressure_bc"] = v.pressureBC;
            j.erase("probes");
            return j;
        };
        // 1. Convergence: h/ri = 1, meshes nr x 2nr, orthogonal and skewed.
        const std::vector<int> nrs = quick ? std::vector<int>{4, 8} : std::vector<int>{8, 16, 32, 64};
        const std::vector<std::pair<std::string, double>> grids = {{"orthogonal", 0.0}, {"skewed", 0.05}};
        std::vector<Run> runs;
        auto convName = [](const Variant& v, const std::string& g, int nr) { return "conv-" + v.id + "-" + g + "-" + std::to_string(nr); };
        for (const auto& v : variants)
            for (const auto& [g, skew] : grids)
                for (int nr : nrs) runs.push_back({convName(v, g, nr), scene(v, 1.0, 1.0, nr, 2 * nr, skew)});
        // 2. The interface: h/ri from 0.01 to 2, 8 (quick: 4) radial cells,
        //    cells at most ~2:1 along the arc.
        const std::vector<double> ratios = {0.01, 0.05, 0.1, 0.5, 1, 2};
        const int nrInterface = quick ? 4 : 8;
        auto ifName = [](const Variant& v, double x) { return "interface-" + v.id + "-" + fmt(x); };
        for (const auto& v : variants)
            for (double x : ratios) {
                const double dr = x / nrInterface;
                const int nt = std::clamp(static_cast<int>(std::lround(0.5 * M_PI * (1 + x / 2) / (2 * dr))), 16, quick ? 64 : 400);
                runs.push_back({ifName(v, x), scene(v, 1.0, x, nrInterface, nt, 0.0)});
            }
        Runner runner(out + "/runs");
        runner.runAll(runs, args.jobs);
        std::map<std::string, json> sceneOf;
        for (const auto& r : runs) sceneOf[r.name] = r.scene;

        // Convergence table.
        const an::LameCylinder lame(1.0, 1.0, pfi, E, nu);
        std::ostringstream csv, md;
        csv << "formulation,pressure_bc,grid,mesh,cells,l2_ur,max_ur,l2_stt,max_stt,l2_p,max_p,order_l2_ur,order_l2_stt,order_l2_p\n";
        md << "# Lame cylinder: mesh convergence\n\nQuarter annulus r_i = 1 m, h = 1 m, internal pressure " << fmt(pfi)
           << " Pa, E = " << fmt(E) << " Pa, nu = " << nu << ", plane strain; meshes nr x 2nr; skewed: the mapping "
              "perturbed with amplitude 0.05 (non-orthogonal, smooth). Errors at the cell centroids against Eq. 17, "
              "relative to the largest analytic value: L2 volume-weighted, max over the cells; order: log2 of the "
              "L2 ratio between successive meshes. Static, coupled strategy.\n\n"
           << "| formulation | grid | mesh | L2 u_r | max u_r | L2 s_tt | max s_tt | L2 p | max p | order u_r | order s_tt | order p |\n"
           << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        std::map<std::string, CellError> finest, coarsest;  // by variant id + grid
        std::map<std::string, double> orderU;                // the last observed order of u_r
        for (const auto& v : variants)
            for (const auto& [g, skew] : grids) {
                CellError prev;
                bool first = true;
                for (int nr : nrs) {
                    const std::string name = convName(v, g, nr);
                    const Scene sc = parseScene(sceneOf.at(name));
                    const Mesh mesh = buildMesh(sc.mesh);
                    const CellError e = errors(readFields(runner.folder(name) + "/fields.csv"), mesh, lame);
                    const std::string ou = first ? "" : order(prev.l2u, e.l2u), ot = first ? "" : order(prev.l2t, e.l2t),
                                      op = first ? "" : order(prev.l2p, e.l2p);
                    const std::string m = std::to_string(nr) + "x" + std::to_string(2 * nr);
                    csv << v.formulation << ',' << v.pressureBC << ',' << g << ',' << m << ',' << mesh.nCells() << ','
                        << fmt(e.l2u, 4) << ',' << fmt(e.maxu, 4) << ',' << fmt(e.l2t, 4) << ',' << fmt(e.maxt, 4) << ','
                        << fmt(e.l2p, 4) << ',' << fmt(e.maxp, 4) << ',' << ou << ',' << ot << ',' << op << '\n';
                    md << "| " << v.id << " | " << g << " | " << m << " | " << fmt(e.l2u, 3) << " | " << fmt(e.maxu, 3) << " | "
                       << fmt(e.l2t, 3) << " | " << fmt(e.maxt, 3) << " | " << fmt(e.l2p, 3) << " | " << fmt(e.maxp, 3) << " | "
                       << ou << " | " << ot << " | " << op << " |\n";
                    if (first) coarsest[v.id + g] = e;
                    else orderU[v.id + g] = std::log2(prev.l2u / e.l2u);
                    finest[v.id + g] = e;
                    prev = e;
                    first = false;
                }
            }
        writeFileAtomically(out + "/convergence.csv", csv.str());
        writeFileAtomically(out + "/convergence.md", md.str());

        // Radial profiles along 45 degrees: the cell row just above it, finest orthogonal mesh.
        {
            std::ostringstream p;
            p << "formulation,r_m,srr_pa,stt_pa,szz_pa,p_pa,srr_exact_pa,stt_exact_pa,szz_exact_pa,p_exact_pa\n";
            const int nr = nrs.back(), nt = 2 * nr;
            for (const auto& v : variants) {
                const Fields f = readFields(runner.folder(convName(v, "orthogonal", nr)) + "/fields.csv");
                for (int i = 0; i < nr; ++i) {
                    const size_t c = static_cast<size_t>(i + nr * (nt / 2));
                    const Polar q = polar(f, c);
                    p << v.id << ',' << fmt(q.r, 8) << ',' << fmt(q.srr, 8) << ',' << fmt(q.stt, 8) << ',' << fmt(f.szz[c], 8) << ','
                      << fmt(f.p[c], 8) << ',' << fmt(lame.sigmaRR(q.r), 8) << ',' << fmt(lame.sigmaTT(q.r), 8) << ','
                      << fmt(lame.sigmaZZ(q.r), 8) << ',' << fmt(lame.solidPressure(q.r), 8) << '\n';
                }
            }
            writeFileAtomically(out + "/profiles_45deg.csv", p.str());
        }

        // The interface table.
        std::ostringstream icsv, imd;
        icsv << "h_over_ri,psi_over_pfi_analytic,psi_over_pfi_vp_traction_balance,psi_over_pfi_vp_normal_momentum,"
                "psi_over_pfi_displacement,stt_over_pfi_analytic,stt_over_pfi_vp_traction_balance,"
                "stt_over_pfi_vp_normal_momentum,stt_over_pfi_displacement\n";
        imd << "# The solid pressure at the interface is not the gas pressure\n\n"
            << "p_si: the solid pressure -(s_rr + s_tt + s_zz)/3 at the inner surface (the mean over the first ring of "
               "cells: the exact p is uniform through the wall); s_tt(r_i): the hoop stress extrapolated linearly from the "
               "first two rings; both over the gas pressure p_fi. nu = " << nu << ", " << nrInterface
            << " radial cells. Analytic: p_si/p_fi = -(2/3)(1+nu) r_i^2/(r_o^2 - r_i^2), s_tt(r_i)/p_fi = (r_o^2 + r_i^2)/(r_o^2 - r_i^2).\n\n"
            << "| h/r_i | p_si/p_fi analytic | VP traction-balance | VP normal-momentum | displacement | s_tt/p_fi analytic | VP t-b | VP n-m | displacement |\n"
            << "|---|---|---|---|---|---|---|---|---|\n";
        for (double x : ratios) {
            std::vector<double> ps, st;
            for (const auto& v : variants) {
                const std::string name = ifName(v, x);
                const json& scn = sceneOf.at(name);
                const int nr = scn["mesh"]["nx"].get<int>(), nt = scn["mesh"]["ny"].get<int>();
                const Fields f = readFields(runner.folder(name) + "/fields.csv");
                double pm = 0, sm = 0;
                for (int j = 0; j < nt; ++j) {
                    const size_t c1 = static_cast<size_t>(nr * j), c2 = c1 + 1;
                    pm += f.p[c1];
                    const Polar q1 = polar(f, c1), q2 = polar(f, c2);
                    sm += q1.stt + (q1.stt - q2.stt) * (1.0 - q1.r) / (q1.r - q2.r);
                }
                ps.push_back(pm / nt / pfi);
                st.push_back(sm / nt / pfi);
            }
            const double pa = an::interfacePressureRatio(x, nu), sa = an::interfaceHoopRatio(x);
            icsv << fmt(x) << ',' << fmt(pa, 7) << ',' << fmt(ps[1], 7) << ',' << fmt(ps[2], 7) << ',' << fmt(ps[0], 7) << ','
                 << fmt(sa, 7) << ',' << fmt(st[1], 7) << ',' << fmt(st[2], 7) << ',' << fmt(st[0], 7) << '\n';
            imd << "| " << fmt(x) << " | " << fmt(pa, 5) << " | " << fmt(ps[1], 5) << " | " << fmt(ps[2], 5) << " | " << fmt(ps[0], 5)
                << " | " << fmt(sa, 5) << " | " << fmt(st[1], 5) << " | " << fmt(st[2], 5) << " | " << fmt(st[0], 5) << " |\n";
        }
        writeFileAtomically(out + "/interface.csv", icsv.str());
        writeFileAtomically(out + "/interface.md", imd.str());

        for (const char* term : {"png", "svg"}) {
            gnuplot("studies/plot_cylinder.gp", {{"what", "profiles"}, {"data", out + "/profiles_45deg.csv"},
                                                 {"out", out + "/fig_profiles_45deg." + term}, {"term", term}});
            gnuplot("studies/plot_cylinder.gp", {{"what", "interface"}, {"data", out + "/interface.csv"},
                                                 {"out", out + "/fig_interface." + term}, {"term", term}});
        }
        // The hoop stress map, both formulations side by side (16x32, orthogonal).
        {
            const int nr = quick ? nrs.back() : 16;
            const std::string m = std::to_string(nr) + "x" + std::to_string(2 * nr);
            drawPicture(fieldPicture("stt", {runner.folder(convName(variants[0], "orthogonal", nr)), runner.folder(convName(variants[1], "orthogonal", nr))},
                                     {variants[0].id + ", " + m, variants[1].id + ", " + m}),
                        out + "/fig_hoop_stress");
        }
        // What the numbers say.
        {
            const std::string m = std::to_string(nrs.back()) + "x" + std::to_string(2 * nrs.back());
            const CellError &tb = finest["vp-traction-balance" + std::string("orthogonal")],
                            &nm = finest["vp-normal-momentum" + std::string("orthogonal")],
                            &df = finest["displacement" + std::string("orthogonal")];
            const bool tbBetter = tb.l2p < nm.l2p;
            const std::map<std::string, std::string> v = {
                {"version", unifsiVersion()}, {"mesh", m},
                {"df_u", fmt(df.l2u, 2)}, {"df_t", fmt(df.l2t, 2)}, {"df_p", fmt(df.l2p, 2)},
                {"tb_u", fmt(tb.l2u, 2)}, {"tb_t", fmt(tb.l2t, 2)}, {"tb_p", fmt(tb.l2p, 2)},
                {"nm_u", fmt(nm.l2u, 2)}, {"nm_t", fmt(nm.l2t, 2)}, {"nm_p", fmt(nm.l2p, 2)},
                {"order_df", fmt(orderU["displacementorthogonal"], 3)}, {"order_tb", fmt(orderU["vp-traction-balanceorthogonal"], 3)},
                {"order_nm", fmt(orderU["vp-normal-momentumorthogonal"], 3)}, {"order_df_skewed", fmt(orderU["displacementskewed"], 3)},
                {"order_tb_skewed", fmt(orderU["vp-traction-balanceskewed"], 3)},
                {"order_nm_skewed", fmt(orderU["vp-normal-momentumskewed"], 3)},
                {"better", tbBetter ? "Traction balance" : "Normal momentum"},
                {"p_ratio", fmt(std::min(tb.l2p, nm.l2p) / std::max(tb.l2p, nm.l2p), 2)}, {"t_ratio", fmt(tb.l2t / nm.l2t, 2)}};
            writeFileAtomically(out + "/README.md", fillTemplate("studies/templates/cylinder.md", v));
        }
        if (!quick)
            writeIndex("reports", "cylinder", "make study-cylinder",
                       {{"convergence.md", "Lame cylinder: L2 and max errors of u_r, s_tt, p and observed orders, 4 meshes, orthogonal and skewed, both formulations and both pressure conditions (also .csv)"},
                        {"interface.md", "p_si/p_fi and s_tt(r_i)/p_fi against h/r_i, analytic and computed (also .csv)"},
                        {"fig_profiles_45deg.png", "radial profiles of s_rr, s_tt, s_zz, p along 45 degrees, computed and analytic (data profiles_45deg.csv)"},
                        {"fig_interface.png", "the interface pressure and hoop-stress ratios against h/r_i"},
                        {"fig_hoop_stress.png", "the hoop stress s_tt over the quarter cylinder (16x32, deformed), two formulations side by side (also .svg)"},
                        {"README.md", "what the cylinder study shows, and which pressure condition is more accurate on the curved boundary"}});
        std::fprintf(stderr, "study_cylinder: wrote %s/\n", out.c_str());
    } catch (const std::exception& e) {
        std::cerr << "study_cylinder: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
