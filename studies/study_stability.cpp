// study_stability: where each formulation and time scheme is stable, measured
// by the spectral radius of the coupled step's map (CoupledStep::stepMatrix):
// the growth per step of the least damped mode, for the discretisation as it
// is solved when the loops converge.  Sweeps of the Courant number, Poisson's
// ratio and Young's modulus (at a fixed Courant number: a scaling check) on the
// 20x5 beam, 20x5 cells (small enough for a dense eigen-decomposition).
//
// Not yet here (issue 6): the segregated strategies' own step maps, the cell
// aspect ratio and slenderness sweeps, and the long runs.
#include "displacement_solver.hpp"
#include "run.hpp"
#include "study.hpp"
#include "velocity_pressure_solver.hpp"
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstring>
#include <iostream>

using namespace unifsi;
using namespace unifsi::study;

namespace {

const char* usage = R"(study_stability - spectral radius of the coupled step map (stability map)

Usage: study_stability [--out DIR] [--quick]
  --out DIR   where to write (default reports/stability)
  --quick     fewer values (for the tests)
Writes stability.csv and stability.md; regenerates reports/index.md.
)";

struct Variant {
    std::string id, formulation, pressureBC;
};

// The spectral radius of the step map after the start-up steps, or NaN with
// the reason when the scene is refused or the system cannot be built.
double spectralRadius(const json& j, std::string& why) {
    try {
        Scene s = parseScene(j);
        const Mesh mesh = buildMesh(s.mesh);
        auto form = makeFormulation(s, mesh);
        for (int i = 0; i < 3; ++i) form->advance();
        const CoupledStep* c = nullptr;
        if (auto* d = dynamic_cast<DisplacementSolver*>(form.get())) c = d->coupledStep();
        if (auto* v = dynamic_cast<VelocityPressureSolver*>(form.get())) c = v->coupledStep();
        if (!c) throw std::runtime_error("no coupled step");
        Eigen::EigenSolver<Eigen::MatrixXd> es(c->stepMatrix(), false);
        return es.eigenvalues().cwiseAbs().maxCoeff();
    } catch (const std::exception& e) {
        why = e.what();
        return NAN;
    }
}

}  // namespace

int main(int argc, char** argv) {
    StudyArgs args{"reports/stability"};
    if (int rc = parseStudyArgs(argc, argv, "study_stability", usage, args); rc >= 0) return rc;
    const std::string out = args.out;
    const bool quick = args.quick;
    try {
        json base = loadJson("studies/scenes/beam20x5.json");
        base["mesh"]["nx"] = 20;
        base["mesh"]["ny"] = 5;
        base["solver"] = {{"strategy", "coupled"}};
        const double E = base["material"]["E"].get<double>(), rho = base["material"]["rho"].get<double>();
        const double dx = base["mesh"]["length"].get<double>() / 20;
        const std::vector<Variant> variants = {{"displacement", "displacement", ""},
                                               {"vp-traction-balance", "velocity-pressure", "traction-balance"},
                                               {"vp-normal-momentum", "velocity-pressure", "normal-momentum"}};
        // The dilatational (fastest) wave speed, plane strain: sqrt((lambda + 2mu)/rho).
        auto waveSpeed = [](double E_, double nu, double rho_) {
            return std::sqrt(E_ * (1 - nu) / ((1 + nu) * (1 - 2 * nu)) / rho_);
        };
        struct Case { std::string sweep; double value, E, nu, dt; };
        std::vector<Case> cases;
        const std::vector<double> courants = quick ? std::vector<double>{0.1, 10} : std::vector<double>{0.01, 0.1, 1, 10, 100};
        for (double C : courants) cases.push_back({"courant", C, E, 0.3, C * dx / waveSpeed(E, 0.3, rho)});
        const std::vector<double> nus = quick ? std::vector<double>{0.3, 0.5} : std::vector<double>{0, 0.3, 0.49, 0.499, 0.4999, 0.5};
        for (double nu : nus) cases.push_back({"poisson", nu, E, nu, 1e-4});
        const std::vector<double> Es = quick ? std::vector<double>{1e6, 1e9} : std::vector<double>{1e3, 1e6, 1e9, 1e12};
        for (double e : Es) cases.push_back({"young_at_courant_1", e, e, 0.3, dx / waveSpeed(e, 0.3, rho)});

        std::ostringstream csv, md;
        csv << "sweep,value,formulation,pressure_bc,scheme,dt_s,courant,spectral_radius,growth_per_1000_steps,stable,note\n";
        md << "# Stability map: spectral radius of the step map\n\nThe 20x5 beam, 20x5 cells, plane strain, coupled "
              "strategy (the converged equations). Spectral radius: the largest |eigenvalue| of the step's homogeneous "
              "map; stable: at most 1 + 1e-8 (the probes' round-off is ~1e-11). Courant number: c dt/dx with c the "
              "dilatational wave speed. Young's modulus sweep at Courant number 1: a scaling check (the radius must not "
              "change).\n\n| sweep | value | formulation | scheme | dt [s] | spectral radius - 1 | stable |\n|---|---|---|---|---|---|---|\n";
        int done = 0;
        const int total = static_cast<int>(cases.size() * variants.size() * 2);
        for (const Case& c : cases)
            for (const Variant& v : variants)
                for (const char* scheme : {"euler", "bdf2"}) {
                    std::fprintf(stderr, "[%d/%d] %s %g, %s, %s\n", ++done, total, c.sweep.c_str(), c.value, v.id.c_str(), scheme);
                    json j = base;
                    j["formulation"] = v.formulation;
                    if (!v.pressureBC.empty()) j["pressure_bc"] = v.pressureBC;
                    j["material"]["E"] = c.E;
                    j["material"]["nu"] = c.nu;
                    j["time"] = {{"scheme", scheme}, {"dt", c.dt}, {"end", 10 * c.dt}};
                    std::string why;
                    const double r = spectralRadius(j, why);
                    for (char& ch : why)
                        if (ch == ',' || ch == '\n' || ch == '|') ch = ';';
                    const double courant = c.dt * waveSpeed(c.E, std::min(c.nu, 0.49999), rho) / dx;
                    const bool stable = std::isfinite(r) && r <= 1 + 1e-8;
                    csv << c.sweep << ',' << fmt(c.value, 6) << ',' << v.formulation << ',' << v.pressureBC << ',' << scheme << ','
                        << fmt(c.dt, 6) << ',' << fmt(courant, 4) << ',' << (std::isfinite(r) ? fmt(r, 15) : "") << ','
                        << (std::isfinite(r) ? fmt(std::pow(r, 1000.0), 6) : "") << ',' << (std::isfinite(r) ? (stable ? "yes" : "no") : "")
                        << ',' << why << '\n';
                    md << "| " << c.sweep << " | " << fmt(c.value, 4) << " | " << v.id << " | " << scheme << " | " << fmt(c.dt, 3)
                       << " | " << (std::isfinite(r) ? fmt(r - 1, 3) : "refused: " + why) << " | "
                       << (std::isfinite(r) ? (stable ? "yes" : "**no**") : "") << " |\n";
                }
        makeDirectories(out);
        writeFileAtomically(out + "/stability.csv", csv.str());
        writeFileAtomically(out + "/stability.md", md.str());
        if (!quick)
            writeIndex("reports", "stability", "make study-stability",
                       {{"stability.md", "stability map: spectral radius of the coupled step map against the Courant number, Poisson's ratio and Young's modulus, per formulation and scheme (also .csv)"}});
        std::fprintf(stderr, "study_stability: wrote %s/stability.md\n", out.c_str());
    } catch (const std::exception& e) {
        std::cerr << "study_stability: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
