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
    return coarse > 0 && fine > 0 ? fmt(observedOrder(coarse, fine), 3) : "";
}

const std::vector<Variant> variants = {{"displacement", "displacement", ""},
                                       {"vp-traction-balance", "velocity-pressure", "traction-balance"},
                                       {"vp-normal-momentum", "velocity-pressure", "normal-momentum"},
                                       {"vp-cell-pressure", "velocity-pressure", "cell-pressure"}};

// The study: plan the runs, run (or reuse) them, then one function per report
// file; the tables' prose in studies/templates/cylinder_{convergence,interface}.md,
// the README's in studies/templates/cylinder.md.
class CylinderStudy {
public:
    CylinderStudy(std::string out, bool quick)
        : out(std::move(out)), quick(quick), runner(this->out + "/runs"), base(loadJson("studies/scenes/cylinder.json")),
          E(base["material"]["E"].get<double>()), nu(base["material"]["nu"].get<double>()),
          pfi(base["boundaries"]["left"]["pressure"].get<double>()), lame(1.0, 1.0, pfi, E, nu),
          nrs(quick ? std::vector<int>{4, 8} : std::vector<int>{8, 16, 32, 64}), nrInterface(quick ? 4 : 8) {}

    void run(int jobs) {
        const std::vector<Run> runs = plan();
        runner.runAll(runs, jobs);
        for (const auto& r : runs) sceneOf[r.name] = r.scene;
        writeConvergence();
        writeProfiles();
        writeInterface();
        writeFigures();
        writeReadme();
    }

private:
    const std::string out;
    const bool quick;
    Runner runner;
    const json base;
    const double E, nu, pfi;
    const an::LameCylinder lame;  // h/ri = 1: the convergence runs
    // 1. Convergence: h/ri = 1, meshes nr x 2nr, orthogonal and skewed.
    const std::vector<int> nrs;
    const std::vector<std::pair<std::string, double>> grids = {{"orthogonal", 0.0}, {"skewed", 0.05}};
    // 2. The interface: h/ri from 0.01 to 2, 8 (quick: 4) radial cells,
    //    cells at most ~2:1 along the arc.
    const std::vector<double> ratios = {0.01, 0.05, 0.1, 0.5, 1, 2};
    const int nrInterface;
    std::map<std::string, json> sceneOf;
    std::map<std::string, CellError> finest;  // by variant id + grid
    std::map<std::string, double> orderU;     // the last observed order of u_r

    static std::string convName(const Variant& v, const std::string& g, int nr) { return "conv-" + v.id + "-" + g + "-" + std::to_string(nr); }
    static std::string ifName(const Variant& v, double x) { return "interface-" + v.id + "-" + fmt(x); }

    json scene(const Variant& v, double ri, double h, int nr, int nt, double skew) const {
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
    }

    std::vector<Run> plan() const {
        std::vector<Run> runs;
        for (const auto& v : variants)
            for (const auto& [g, skew] : grids)
                for (int nr : nrs) runs.push_back({convName(v, g, nr), scene(v, 1.0, 1.0, nr, 2 * nr, skew)});
        for (const auto& v : variants)
            for (double x : ratios) {
                const double dr = x / nrInterface;
                const int nt = std::clamp(static_cast<int>(std::lround(0.5 * M_PI * (1 + x / 2) / (2 * dr))), 16, quick ? 64 : 400);
                runs.push_back({ifName(v, x), scene(v, 1.0, x, nrInterface, nt, 0.0)});
            }
        return runs;
    }

    Fields fieldsOf(const std::string& name) const { return readFields(runner.folder(name) + "/fields.csv"); }

    // The errors on every mesh and their observed orders.
    void writeConvergence() {
        std::ostringstream csv, rows;
        csv << "formulation,pressure_bc,grid,mesh,cells,l2_ur,max_ur,l2_stt,max_stt,l2_p,max_p,order_l2_ur,order_l2_stt,order_l2_p\n";
        for (const auto& v : variants)
            for (const auto& [g, skew] : grids) {
                CellError prev;
                bool first = true;
                for (int nr : nrs) {
                    const std::string name = convName(v, g, nr);
                    const Scene sc = parseScene(sceneOf.at(name));
                    const Mesh mesh = buildMesh(sc.mesh);
                    const CellError e = errors(fieldsOf(name), mesh, lame);
                    const std::string ou = first ? "" : order(prev.l2u, e.l2u), ot = first ? "" : order(prev.l2t, e.l2t),
                                      op = first ? "" : order(prev.l2p, e.l2p);
                    const std::string m = std::to_string(nr) + "x" + std::to_string(2 * nr);
                    csv << v.formulation << ',' << v.pressureBC << ',' << g << ',' << m << ',' << mesh.nCells() << ','
                        << fmt(e.l2u, 4) << ',' << fmt(e.maxu, 4) << ',' << fmt(e.l2t, 4) << ',' << fmt(e.maxt, 4) << ','
                        << fmt(e.l2p, 4) << ',' << fmt(e.maxp, 4) << ',' << ou << ',' << ot << ',' << op << '\n';
                    rows << "| " << v.id << " | " << g << " | " << m << " | " << fmt(e.l2u, 3) << " | " << fmt(e.maxu, 3) << " | "
                         << fmt(e.l2t, 3) << " | " << fmt(e.maxt, 3) << " | " << fmt(e.l2p, 3) << " | " << fmt(e.maxp, 3) << " | "
                         << ou << " | " << ot << " | " << op << " |\n";
                    if (!first) orderU[v.id + g] = observedOrder(prev.l2u, e.l2u);
                    finest[v.id + g] = e;
                    prev = e;
                    first = false;
                }
            }
        std::ostringstream nuText;
        nuText << nu;
        writeFileAtomically(out + "/convergence.csv", csv.str());
        writeFileAtomically(out + "/convergence.md", fillTemplate("studies/templates/cylinder_convergence.md",
                                                                  {{"pfi", fmt(pfi)}, {"E", fmt(E)}, {"nu", nuText.str()}, {"rows", rows.str()}}));
    }

    // Radial profiles along 45 degrees: the cell row just above it, finest orthogonal mesh.
    void writeProfiles() const {
        std::ostringstream p;
        p << "formulation,r_m,srr_pa,stt_pa,szz_pa,p_pa,srr_exact_pa,stt_exact_pa,szz_exact_pa,p_exact_pa\n";
        const int nr = nrs.back(), nt = 2 * nr;
        for (const auto& v : variants) {
            const Fields f = fieldsOf(convName(v, "orthogonal", nr));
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

    // The solid pressure and the hoop stress at the inner surface, over the gas pressure.
    void writeInterface() const {
        std::ostringstream icsv, rows;
        icsv << "h_over_ri,psi_over_pfi_analytic,psi_over_pfi_vp_traction_balance,psi_over_pfi_vp_normal_momentum,"
                "psi_over_pfi_displacement,stt_over_pfi_analytic,stt_over_pfi_vp_traction_balance,"
                "stt_over_pfi_vp_normal_momentum,stt_over_pfi_displacement,psi_over_pfi_vp_cell_pressure,"
                "stt_over_pfi_vp_cell_pressure\n";
        for (double x : ratios) {
            std::vector<double> ps, st;
            for (const auto& v : variants) {
                const std::string name = ifName(v, x);
                const json& scn = sceneOf.at(name);
                const int nr = scn["mesh"]["nx"].get<int>(), nt = scn["mesh"]["ny"].get<int>();
                const Fields f = fieldsOf(name);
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
                 << fmt(sa, 7) << ',' << fmt(st[1], 7) << ',' << fmt(st[2], 7) << ',' << fmt(st[0], 7) << ',' << fmt(ps[3], 7) << ','
                 << fmt(st[3], 7) << '\n';
            rows << "| " << fmt(x) << " | " << fmt(pa, 5) << " | " << fmt(ps[1], 5) << " | " << fmt(ps[2], 5) << " | " << fmt(ps[3], 5)
                 << " | " << fmt(100 * (ps[3] / ps[1] - 1), 3) << " | " << fmt(ps[0], 5) << " | " << fmt(sa, 5) << " | " << fmt(st[1], 5)
                 << " | " << fmt(st[2], 5) << " | " << fmt(st[3], 5) << " | " << fmt(100 * (st[3] / st[1] - 1), 3) << " | " << fmt(st[0], 5)
                 << " |\n";
        }
        std::ostringstream nuText;
        nuText << nu;
        writeFileAtomically(out + "/interface.csv", icsv.str());
        writeFileAtomically(out + "/interface.md", fillTemplate("studies/templates/cylinder_interface.md",
                                                                {{"nu", nuText.str()}, {"cells", std::to_string(nrInterface)}, {"rows", rows.str()}}));
    }

    void writeFigures() const {
        for (const char* term : {"png", "svg"}) {
            gnuplot("studies/plot_cylinder.gp", {{"what", "profiles"}, {"data", out + "/profiles_45deg.csv"},
                                                 {"out", out + "/fig_profiles_45deg." + term}, {"term", term}});
            gnuplot("studies/plot_cylinder.gp", {{"what", "interface"}, {"data", out + "/interface.csv"},
                                                 {"out", out + "/fig_interface." + term}, {"term", term}});
        }
        // The hoop stress map, both formulations side by side (16x32, orthogonal).
        const int nr = quick ? nrs.back() : 16;
        const std::string m = std::to_string(nr) + "x" + std::to_string(2 * nr);
        drawPicture(fieldPicture("stt", {runner.folder(convName(variants[0], "orthogonal", nr)), runner.folder(convName(variants[1], "orthogonal", nr))},
                                 {variants[0].id + ", " + m, variants[1].id + ", " + m}),
                    out + "/fig_hoop_stress");
    }

    // What the numbers say, and the index.
    void writeReadme() const {
        const std::string m = std::to_string(nrs.back()) + "x" + std::to_string(2 * nrs.back());
        const CellError &tb = finest.at("vp-traction-balanceorthogonal"), &nm = finest.at("vp-normal-momentumorthogonal"),
                        &df = finest.at("displacementorthogonal"), &cp = finest.at("vp-cell-pressureorthogonal");
        const bool tbBetter = tb.l2p < nm.l2p;
        const std::map<std::string, std::string> v = {
            {"version", unifsiVersion()}, {"mesh", m},
            {"df_u", fmt(df.l2u, 2)}, {"df_t", fmt(df.l2t, 2)}, {"df_p", fmt(df.l2p, 2)},
            {"tb_u", fmt(tb.l2u, 2)}, {"tb_t", fmt(tb.l2t, 2)}, {"tb_p", fmt(tb.l2p, 2)},
            {"nm_u", fmt(nm.l2u, 2)}, {"nm_t", fmt(nm.l2t, 2)}, {"nm_p", fmt(nm.l2p, 2)},
            {"cp_u", fmt(cp.l2u, 2)}, {"cp_t", fmt(cp.l2t, 2)}, {"cp_p", fmt(cp.l2p, 2)},
            {"order_cp", fmt(orderU.at("vp-cell-pressureorthogonal"), 3)},
            {"order_cp_skewed", fmt(orderU.at("vp-cell-pressureskewed"), 3)},
            {"order_df", fmt(orderU.at("displacementorthogonal"), 3)}, {"order_tb", fmt(orderU.at("vp-traction-balanceorthogonal"), 3)},
            {"order_nm", fmt(orderU.at("vp-normal-momentumorthogonal"), 3)}, {"order_df_skewed", fmt(orderU.at("displacementskewed"), 3)},
            {"order_tb_skewed", fmt(orderU.at("vp-traction-balanceskewed"), 3)},
            {"order_nm_skewed", fmt(orderU.at("vp-normal-momentumskewed"), 3)},
            {"better", tbBetter ? "Traction balance" : "Normal momentum"},
            {"p_ratio", fmt(std::min(tb.l2p, nm.l2p) / std::max(tb.l2p, nm.l2p), 2)}, {"t_ratio", fmt(tb.l2t / nm.l2t, 2)}};
        writeFileAtomically(out + "/README.md", fillTemplate("studies/templates/cylinder.md", v));
        if (quick) return;
        writeIndex(out, "reports", "cylinder", "make study-cylinder",
                   {{"convergence.md", "Lame cylinder: L2 and max errors of u_r, s_tt, p and observed orders, 4 meshes, orthogonal and skewed, both formulations and both pressure conditions (also .csv)"},
                    {"interface.md", "p_si/p_fi and s_tt(r_i)/p_fi against h/r_i, analytic and computed (also .csv)"},
                    {"fig_profiles_45deg.png", "radial profiles of s_rr, s_tt, s_zz, p along 45 degrees, computed and analytic (data profiles_45deg.csv)"},
                    {"fig_interface.png", "the interface pressure and hoop-stress ratios against h/r_i"},
                    {"fig_hoop_stress.png", "the hoop stress s_tt over the quarter cylinder (16x32, deformed), two formulations side by side (also .svg)"},
                    {"README.md", "what the cylinder study shows, and which pressure condition is more accurate on the curved boundary"}});
    }
};

}  // namespace

int main(int argc, char** argv) { return studyMain<CylinderStudy>(argc, argv, "study_cylinder", usage, "reports/cylinder"); }
