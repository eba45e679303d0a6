// study_layered: a solid of several materials on one grid (scene "regions"),
// checked against exact answers and against beam theory:
//  1. a layered bar in uniaxial strain: every field exact to round-off, the
//     pressure jump at the interface included (both formulations, both
//     pressure conditions, both strategies);
//  2. a compound Lame cylinder (two radial layers, E 1:10): u_r, s_tt and the
//     pressure against the exact solution on 4 meshes, with the observed order;
//  3. a layered cantilever (a stiff lower and a soft upper layer, E 10:1):
//     static end deflection on 4 meshes and the first frequency, converged by
//     Richardson, against transformed-section (Timoshenko) beam theory.
// The prose of the report is studies/templates/layered.md.
#include "layered_beam.hpp"
#include "layered_cylinder.hpp"
#include "study.hpp"
#include <cmath>
#include <iostream>
#include <map>

using namespace unifsi;
using namespace unifsi::study;
namespace an = unifsi::analytic;

namespace {

const char* usage = R"(study_layered - several materials on one grid, against exact answers and beam theory

Usage: study_layered [--out DIR] [--quick] [--jobs N]
  --out DIR   where to write (default reports/layered)
  --quick     coarse meshes only (for the tests)
  --jobs N    N runs at a time, each in its own process (default 1)
Writes bar.{csv,md,tex}, cylinder.{csv,md,tex}, cantilever.{csv,md,tex}, profiles.csv,
profiles_exact.csv, fig_layered_cylinder (.png, .svg), README.md and the runs under
DIR/runs/; regenerates reports/index.md.  Runs whose scene and program version are
unchanged are not rerun.
)";

struct Variant {
    std::string id, formulation, pressureBC;  // pressureBC empty for the displacement formulation
};
const std::vector<Variant> variants = {{"displacement", "displacement", ""},
                                       {"vp-traction-balance", "velocity-pressure", "traction-balance"},
                                       {"vp-normal-momentum", "velocity-pressure", "normal-momentum"}};

json withVariant(json j, const Variant& v) {
    j["formulation"] = v.formulation;
    if (!v.pressureBC.empty()) j["pressure_bc"] = v.pressureBC;
    return j;
}

std::string num(double x, int digits) { return std::isfinite(x) ? fmt(x, digits) : ""; }

// --- 1. the layered bar -------------------------------------------------------

struct Bar {
    double t = 1e6, E1 = 200e9, nu1 = 0.3, E2 = 20e9, nu2 = 0.45, split = 1.0;
    json scene(const Variant& v, const std::string& strategy) const {
        json j = {{"title", "Layered bar in uniaxial strain (E 10:1), end traction"},
                  {"plane", "strain"},
                  {"mesh", {{"type", "rectangle"}, {"length", 2}, {"height", 0.5}, {"nx", 10}, {"ny", 2}}},
                  {"material", {{"E", E1}, {"nu", nu1}, {"rho", 7800}}},
                  {"regions", {{{"name", "soft"}, {"material", {{"E", E2}, {"nu", nu2}, {"rho", 2000}}},
                                {"cells", {{"box", {{split, 0}, {2, 0.5}}}}}}}},
                  {"boundaries", {{"left", {{"type", "fixed"}}}, {"right", {{"type", "traction"}, {"traction", {t, 0}}}},
                                  {"bottom", {{"type", "symmetry"}}}, {"top", {{"type", "symmetry"}}}}},
                  {"time", {{"scheme", "static"}}},
                  {"solver", {{"strategy", strategy}}}};
        if (strategy == "segregated")
            j["solver"]["tolerance"] = v.formulation == "displacement" ? 1e-10 : 1e-13, j["solver"]["max_outer"] = 100000;
        return withVariant(j, v);
    }
    // Exact fields at x: u_x, s_xx, s_yy (= s_zz), p
    struct Exact { double ux, sxx, syy, p; };
    Exact at(double x) const {
        auto strain = [&](double E, double nu) {
            const double mu = E / (2 * (1 + nu)), lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
            return std::pair<double, double>{t / (lambda + 2 * mu), lambda};
        };
        const auto [e1, l1] = strain(E1, nu1);
        const auto [e2, l2] = strain(E2, nu2);
        const bool soft = x > split;
        const double e = soft ? e2 : e1, l = soft ? l2 : l1;
        return {soft ? e1 * split + e2 * (x - split) : e1 * x, t, l * e, -(t + 2 * l * e) / 3};
    }
};

// --- 2. the compound cylinder ---------------------------------------------------

struct Cylinder {
    double pIn = 1e6, split = 1.5;
    an::CylinderLayer inner{4e9, 0.3, 1.5}, outer{40e9, 0.2, 2.0};
    an::LayeredCylinder exact() const { return an::LayeredCylinder(1.0, {inner, outer}, true, pIn); }
    json scene(const Variant& v, int nr) const {
        json j = {{"title", "Compound Lame cylinder: two radial layers (E 1:10), internal pressure, a quarter"},
                  {"plane", "strain"},
                  {"mesh", {{"type", "annulus"}, {"inner_radius", 1.0}, {"thickness", 1.0}, {"nx", nr}, {"ny", 2 * nr}}},
                  {"material", {{"E", inner.E}, {"nu", inner.nu}, {"rho", 1450}}},
                  {"regions", {{{"name", "outer"}, {"material", {{"E", outer.E}, {"nu", outer.nu}, {"rho", 7800}}},
                                {"cells", {{"radius", {split, 2.0}}}}}}},
                  {"boundaries", {{"left", {{"type", "traction"}, {"pressure", pIn}}}, {"right", {{"type", "traction"}}},
                                  {"bottom", {{"type", "symmetry"}}}, {"top", {{"type", "symmetry"}}}}},
                  {"time", {{"scheme", "static"}}},
                  {"solver", {{"strategy", "coupled"}}}};
        return withVariant(j, v);
    }
};
struct CylinderErrors { double ur = 0, stt = 0, p = 0; };
CylinderErrors cylinderErrors(const CellTable& f, const Mesh& mesh, const an::LayeredCylinder& c, double pIn) {
    const std::vector<double> x = f.column("x"), y = f.column("y"), Dr = f.column("Dr"), stt = f.column("stt"), p = f.column("p");
    CylinderErrors e;
    double V = 0;
    const double uScale = std::abs(c.radialDisplacement(1.0));
    for (size_t i = 0; i < x.size(); ++i) {
        const double r = std::hypot(x[i], y[i]), w = mesh.V[i];
        e.ur += w * std::pow((Dr[i] - c.radialDisplacement(r)) / uScale, 2);
        e.stt += w * std::pow((stt[i] - c.sigmaTT(r)) / pIn, 2);
        e.p += w * std::pow((p[i] - c.solidPressure(r)) / pIn, 2);
        V += w;
    }
    return {std::sqrt(e.ur / V), std::sqrt(e.stt / V), std::sqrt(e.p / V)};
}

// --- 3. the layered cantilever ------------------------------------------------------

// The beam-theory layers of the scene in its plane (plane strain: E/(1-nu^2), nu/(1-nu)).
std::vector<an::Layer> layersOf(const json& base, const std::string& plane) {
    const double h = base["mesh"]["height"].get<double>();
    const double split = base["regions"][0]["cells"]["box"][0][1].get<double>();
    std::vector<an::Layer> layers;
    for (const auto& [m, thickness] : {std::pair<json, double>{base["material"], split}, {base["regions"][0]["material"], h - split}}) {
        double E = m["E"].get<double>(), nu = m["nu"].get<double>();
        if (plane == "strain") {
            const an::PlaneMaterial pm = an::planeStrainEquivalent(E, nu);
            E = pm.E, nu = pm.nu;
        }
        layers.push_back({E, nu, m["rho"].get<double>(), thickness});
    }
    return layers;
}

double summaryTip(const json& sum, const char* what) {
    const json& v = sum["probes"]["tip"]["y"][what];
    return v.is_number() ? v.get<double>() : std::nan("");
}

// The study: its cases, their runs, and one function per report section.
class LayeredStudy {
public:
    LayeredStudy(std::string out, bool quick)
        : out(std::move(out)), quick(quick), runner(this->out + "/runs"),
          nrs(quick ? std::vector<int>{4, 8} : std::vector<int>{8, 16, 32, 64}),
          base(loadJson("studies/scenes/layered_cantilever.json")), L(base["mesh"]["length"].get<double>()),
          staticNy(quick ? std::vector<int>{4, 8} : std::vector<int>{8, 16, 32, 64}),
          transientNy(quick ? std::vector<int>{4} : std::vector<int>{8, 16, 32, 64}) {}

    void run(int jobs) {
        const std::vector<Run> runs = plan();
        runner.runAll(runs, jobs);
        for (const auto& r : runs) sceneOf[r.name] = r.scene;
        barReport();
        cylinderReport();
        cantileverReport();
        readme();
    }

private:
    const std::string out;
    const bool quick;
    Runner runner;
    const Bar bar;
    const Cylinder cyl;
    const std::vector<int> nrs;  // the cylinder's meshes
    const json base;             // the cantilever
    const double L;
    const std::vector<std::string> planes = {"stress", "strain"};
    const std::vector<int> staticNy, transientNy;
    std::map<std::string, double> y0, timoshenko, y0nu;  // by plane
    std::map<std::string, json> sceneOf;
    std::map<std::string, std::string> text;  // the template's values

    static std::string barName(const Variant& v, const std::string& st) { return "bar-" + v.id + "-" + st; }
    static std::string cylName(const Variant& v, int nr) { return "cylinder-" + v.id + "-" + std::to_string(nr); }
    static std::string beamName(const std::string& kind, const Variant& v, const std::string& plane, int ny) {
        return kind + "-" + v.id + "-" + plane + "-ny" + std::to_string(ny);
    }

    // Every run: the bar (3 variants x 2 strategies), the cylinder (3 x 4 meshes),
    // the cantilever (static on 4 meshes, controls, step responses on 3).
    std::vector<Run> plan() {
        std::vector<Run> runs;
        // 1. the bar
        for (const auto& v : variants)
            for (const char* st : {"coupled", "segregated"}) runs.push_back({barName(v, st), bar.scene(v, st)});
        // 2. the cylinder
        for (const auto& v : variants)
            for (int nr : nrs) runs.push_back({cylName(v, nr), cyl.scene(v, nr)});
        // 3. the cantilever: static on 4 meshes, transient (the frequency) on 4 too
        for (const auto& plane : planes) {
            const std::vector<an::Layer> layers = layersOf(base, plane);
            y0[plane] = an::neutralAxis(layers);
            json equalNu = base;
            equalNu["regions"][0]["material"]["nu"] = base["material"]["nu"];
            y0nu[plane] = an::neutralAxis(layersOf(equalNu, plane));
            timoshenko[plane] = an::timoshenkoFrequency(an::layeredSection(layers), L);
            for (const auto& v : variants) {
                json j = withVariant(base, v);
                j["plane"] = plane;
                j["probes"] = {{{"name", "tip"}, {"point", {L, y0[plane]}}}};
                j.erase("output");
                for (int ny : staticNy) {
                    json s = j;
                    s["mesh"]["nx"] = 5 * ny, s["mesh"]["ny"] = ny;
                    if (v.formulation == "displacement") s["output"] = {{"fundamental_frequency", true}};
                    runs.push_back({beamName("static", v, plane, ny), s});
                }
                // The control: the same beam of the lower material alone (its
                // own beam theory), to show what the clamp alone does.
                if (v.formulation == "displacement")
                    for (int ny : staticNy) {
                        json s = j;
                        s.erase("regions");
                        s["probes"] = {{{"name", "tip"}, {"point", {L, 0.5 * base["mesh"]["height"].get<double>()}}}};
                        s["mesh"]["nx"] = 5 * ny, s["mesh"]["ny"] = ny;
                        s["output"] = {{"fundamental_frequency", true}};
                        runs.push_back({beamName("homogeneous", v, plane, ny), s});
                        // ...and the layers with the lower one's nu: beam theory ignores
                        // the layers' different Poisson contraction
                        json e = j;
                        e["regions"][0]["material"]["nu"] = base["material"]["nu"];
                        e["mesh"]["nx"] = 5 * ny, e["mesh"]["ny"] = ny;
                        e["probes"] = {{{"name", "tip"}, {"point", {L, y0nu[plane]}}}};
                        runs.push_back({beamName("equal-nu", v, plane, ny), e});
                    }
                // About 1000 steps per period of the Timoshenko frequency, 4 periods, BDF2
                // (its period error ~(omega dt)^2/... ~1e-5), from rest under the end load.
                const double T = 1 / timoshenko[plane];
                for (int ny : transientNy) {
                    json s = j;
                    s["mesh"]["nx"] = 5 * ny, s["mesh"]["ny"] = ny;
                    s["time"] = {{"scheme", "bdf2"}, {"dt", T / 1000}, {"end", 4 * T}};
                    runs.push_back({beamName("transient", v, plane, ny), s});
                }
            }
        }
        return runs;
    }

    // 1. The bar: the largest errors of each variant against the exact fields.
    void barReport() {
        Table t{{"formulation", "pressure_bc", "strategy", "max_err_u", "max_err_sxx", "max_err_syy", "max_err_p", "p_stiff_pa", "p_soft_pa"},
                {"formulation", "strategy", "max error u", "max error s_xx", "max error s_yy", "max error p", "p stiff [Pa]", "p soft [Pa]"}};
        t.headers.insert(t.headers.begin() + 1, "pressure condition");
        double worstCoupled = 0;
        for (const auto& v : variants)
            for (const char* st : {"coupled", "segregated"}) {
                const CellTable f = readFieldsCsv(runner.folder(barName(v, st)) + "/fields.csv");
                const std::vector<double> x = f.column("x"), Dx = f.column("Dx"), Dy = f.column("Dy"), sxx = f.column("sxx"),
                                          syy = f.column("syy"), p = f.column("p");
                const double uScale = bar.at(2.0).ux;
                double eu = 0, ex = 0, ey = 0, ep = 0;
                for (size_t i = 0; i < x.size(); ++i) {
                    const Bar::Exact e = bar.at(x[i]);
                    eu = std::max(eu, std::hypot(Dx[i] - e.ux, Dy[i]) / uScale);
                    ex = std::max(ex, std::abs(sxx[i] - e.sxx) / bar.t);
                    ey = std::max(ey, std::abs(syy[i] - e.syy) / bar.t);
                    ep = std::max(ep, std::abs(p[i] - e.p) / bar.t);
                }
                if (std::string(st) == "coupled") worstCoupled = std::max({worstCoupled, eu, ex, ey, ep});
                t.add({v.formulation, v.pressureBC.empty() ? "-" : v.pressureBC, st, fmt(eu, 3), fmt(ex, 3), fmt(ey, 3),
                       fmt(ep, 3), fmt(bar.at(0.5).p, 7), fmt(bar.at(1.5).p, 7)});
            }
        t.write(out + "/bar");
        text["bar_table"] = t.markdown();
        text["bar_worst_coupled"] = fmt(worstCoupled, 2);
        text["bar_p_stiff"] = fmt(bar.at(0.5).p, 6);
        text["bar_p_soft"] = fmt(bar.at(1.5).p, 6);
    }

    // 2. The cylinder: errors and orders on the meshes, the profiles and their figure.
    void cylinderReport() {
        const an::LayeredCylinder exact = cyl.exact();
        Table t{{"formulation", "pressure_bc", "mesh", "cells", "l2_ur", "l2_stt", "l2_p", "order_ur", "order_stt", "order_p"},
                {"formulation", "pressure condition", "mesh", "cells", "L2 u_r", "L2 s_tt", "L2 p", "order u_r", "order s_tt", "order p"}};
        std::map<std::string, double> lastOrder;
        for (const auto& v : variants) {
            CylinderErrors prev;
            for (size_t k = 0; k < nrs.size(); ++k) {
                const int nr = nrs[k];
                const Mesh mesh = buildMesh(parseScene(sceneOf.at(cylName(v, nr))).mesh);
                const CylinderErrors e =
                    cylinderErrors(readFieldsCsv(runner.folder(cylName(v, nr)) + "/fields.csv"), mesh, exact, cyl.pIn);
                auto order = [&](double a, double b) { return k == 0 ? std::string() : fmt(observedOrder(a, b), 3); };
                t.add({v.formulation, v.pressureBC.empty() ? "-" : v.pressureBC, std::to_string(nr) + "x" + std::to_string(2 * nr),
                       std::to_string(mesh.nCells()), fmt(e.ur, 3), fmt(e.stt, 3), fmt(e.p, 3), order(prev.ur, e.ur),
                       order(prev.stt, e.stt), order(prev.p, e.p)});
                if (k > 0) lastOrder[v.id] = observedOrder(prev.ur, e.ur);
                prev = e;
            }
        }
        t.write(out + "/cylinder");
        text["cylinder_table"] = t.markdown();
        double worstOrder = 10;
        for (const auto& [id, o] : lastOrder) worstOrder = std::min(worstOrder, o);
        text["cylinder_worst_order"] = fmt(worstOrder, 3);
        // Profiles: the cell row next to 45 degrees of the 32x64 mesh (quick: the finest)
        const int nr = quick ? nrs.back() : 32;
        std::ostringstream p, pe;
        p << "formulation,r_m,p_pa,stt_pa\n";
        for (const auto& v : variants) {
            const CellTable f = readFieldsCsv(runner.folder(cylName(v, nr)) + "/fields.csv");
            const std::vector<double> x = f.column("x"), y = f.column("y"), pp = f.column("p"), stt = f.column("stt");
            for (int i = 0; i < nr; ++i) {
                const size_t c = static_cast<size_t>(i + nr * nr);  // row j = ny/2 = nr
                p << v.id << ',' << fmt(std::hypot(x[c], y[c]), 8) << ',' << fmt(pp[c], 8) << ',' << fmt(stt[c], 8) << '\n';
            }
        }
        pe << "r_m,p_pa,stt_pa\n";
        for (int i = 0; i <= 400; ++i) {
            const double r = 1.0 + i / 400.0;
            pe << fmt(r, 8) << ',' << fmt(exact.solidPressure(r), 8) << ',' << fmt(exact.sigmaTT(r), 8) << '\n';
        }
        writeFileAtomically(out + "/profiles.csv", p.str());
        writeFileAtomically(out + "/profiles_exact.csv", pe.str());
        text["cylinder_p_inner"] = fmt(exact.solidPressure(1.2), 5);
        text["cylinder_p_outer"] = fmt(exact.solidPressure(1.7), 5);
        text["cylinder_stt_below"] = fmt(exact.sigmaTT(cyl.split * (1 - 1e-12)), 5);
        text["cylinder_stt_above"] = fmt(exact.sigmaTT(cyl.split), 5);
        text["profile_mesh"] = std::to_string(nr) + "x" + std::to_string(2 * nr);
        gnuplot("studies/plot_layered.gp", {{"dir", out}});
    }

    // 3. The cantilever: converged values against beam theory, with the controls.
    void cantileverReport() {
        Table t{{"plane", "formulation", "pressure_bc", "quantity", "mesh1", "mesh2", "mesh3", "mesh4", "last_change_pct", "order",
                 "richardson", "beam_theory", "theory_minus_richardson_pct"},
                {"plane", "formulation", "pressure condition", "quantity", "ny = " + std::to_string(staticNy[0]), "/2", "/4", "/8",
                 "last change %", "order", "Richardson", "beam theory", "theory - Richardson %"}};
        std::ostringstream theory;
        for (const auto& plane : planes) {
            const std::vector<an::Layer> layers = layersOf(base, plane);
            const an::BeamSection sec = an::layeredSection(layers);
            const double F = -base["boundaries"]["right"]["traction"][1].get<double>() * base["mesh"]["height"].get<double>();
            const double delta = an::layeredCantileverDeflection(F, L, layers), bending = F * L * L * L / (3 * sec.EI);
            const double x1 = an::cantileverRoot(), eb = x1 * x1 * std::sqrt(sec.EI / sec.rhoA) / (2 * M_PI * L * L);
            theory << "| " << plane << " | " << fmt(y0[plane], 5) << " | " << fmt(sec.EI, 5) << " | " << fmt(sec.shearStiffness, 5)
                   << " | " << fmt(bending, 5) << " | " << fmt(delta, 5) << " | " << fmt(eb, 5) << " | " << fmt(timoshenko[plane], 5)
                   << " |\n";
            for (const auto& v : variants) {
                auto row = [&](const std::string& q, const std::vector<double>& vals, double ref, const char* control = nullptr) {
                    const Convergence c = converge(vals);
                    std::vector<std::string> r{plane, control ? std::string("displacement, ") + control + " (control)" : v.formulation,
                                               v.pressureBC.empty() ? "-" : v.pressureBC, q};
                    for (size_t k = 0; k < 4; ++k) r.push_back(k < vals.size() ? fmt(vals[k], 6) : "");
                    r.insert(r.end(), {num(c.change, 3), num(c.order, 3), num(c.richardson, 5), fmt(ref, 5),
                                       std::isfinite(c.richardson) ? fmt(100 * (ref / c.richardson - 1), 3) : ""});
                    t.add(r);
                };
                std::vector<double> deflection, freqEigen, freqTransient;
                for (int ny : staticNy) {
                    const json sum = loadJson(runner.folder(beamName("static", v, plane, ny)) + "/summary.json");
                    deflection.push_back(-summaryTip(sum, "final"));
                    if (v.formulation == "displacement") freqEigen.push_back(sum["fundamental_frequency_hz"].get<double>());
                }
                for (int ny : transientNy)
                    freqTransient.push_back(summaryTip(loadJson(runner.folder(beamName("transient", v, plane, ny)) + "/summary.json"),
                                                       "frequency_hz"));
                row("static deflection [m]", deflection, delta);
                if (!freqEigen.empty()) row("frequency, semi-discrete [Hz]", freqEigen, timoshenko[plane]);
                row("frequency, step response [Hz]", freqTransient, timoshenko[plane]);
                if (v.formulation != "displacement") continue;
                // The control: one material (the lower layer's) over the whole height
                std::vector<an::Layer> one{layers[0]};
                one[0].thickness = base["mesh"]["height"].get<double>();
                std::vector<double> hd, hf;
                for (int ny : staticNy) {
                    const json sum = loadJson(runner.folder(beamName("homogeneous", v, plane, ny)) + "/summary.json");
                    hd.push_back(-summaryTip(sum, "final"));
                    hf.push_back(sum["fundamental_frequency_hz"].get<double>());
                }
                row("static deflection [m]", hd, an::layeredCantileverDeflection(F, L, one), "one material");
                row("frequency, semi-discrete [Hz]", hf, an::timoshenkoFrequency(an::layeredSection(one), L), "one material");
                json equalNu = base;
                equalNu["regions"][0]["material"]["nu"] = base["material"]["nu"];
                std::vector<double> ed;
                for (int ny : staticNy)
                    ed.push_back(-summaryTip(loadJson(runner.folder(beamName("equal-nu", v, plane, ny)) + "/summary.json"), "final"));
                row("static deflection [m]", ed, an::layeredCantileverDeflection(F, L, layersOf(equalNu, plane)), "layers of one nu");
            }
        }
        t.write(out + "/cantilever");
        text["cantilever_table"] = t.markdown();
        text["theory_table"] = theory.str();
        text["static_meshes"] = std::to_string(5 * staticNy[0]) + "x" + std::to_string(staticNy[0]) + " to " +
                                std::to_string(5 * staticNy.back()) + "x" + std::to_string(staticNy.back());
        text["transient_meshes"] = std::to_string(5 * transientNy[0]) + "x" + std::to_string(transientNy[0]) + " to " +
                                   std::to_string(5 * transientNy.back()) + "x" + std::to_string(transientNy.back());
    }

    // The prose (studies/templates/layered.md) with the tables, and the index.
    void readme() {
        text["version"] = unifsiVersion();
        text["mode"] = quick ? " (quick: coarse meshes only)" : "";
        writeFileAtomically(out + "/README.md", fillTemplate("studies/templates/layered.md", text));
        if (!quick)
            writeIndex(out, "reports", "layered", "make study-layered",
                   {{"bar.md", "a layered bar in uniaxial strain: every field and the pressure jump exact to round-off, both formulations, both pressure conditions, both strategies (also .csv, .tex)"},
                    {"cylinder.md", "the compound Lame cylinder (two layers, E 1:10): errors of u_r, s_tt and p on 4 meshes and their order (also .csv, .tex)"},
                    {"cantilever.md", "the layered cantilever: static deflection and first frequency on refined meshes, Richardson values against transformed-section beam theory (also .csv, .tex)"},
                    {"fig_layered_cylinder.png", "the pressure and the hoop stress across the compound cylinder's interface, computed and exact"}});
    }
};

}  // namespace

int main(int argc, char** argv) { return studyMain<LayeredStudy>(argc, argv, "study_layered", usage, "reports/layered"); }
