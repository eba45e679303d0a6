// Several materials on one grid (scene "regions"), against exact answers:
//  - a layered bar in uniaxial strain (symmetry on the long sides, traction
//    at the end): piecewise-linear u_x, piecewise-constant stresses and a
//    pressure that jumps at the interface.  Every discrete equation holds for
//    the exact fields (interior faces: linear fields; the interface: the
//    one-sided closure), so each formulation must reproduce it to round-off on
//    the coarsest mesh, the velocity-pressure one with both pressure conditions;
//  - a compound Lame cylinder (two radial layers, 1:10) with the order of u_r;
//  - a layered cantilever against transformed-section beam theory.
#include "layered_beam.hpp"
#include "layered_cylinder.hpp"
#include "run/run.hpp"
#include "catch.hpp"
#include <cmath>
#include <fstream>
#include "observed_order.hpp"

using namespace unifsi;
using unifsi::analytic::observedOrder;
namespace an = unifsi::analytic;

namespace {

json layeredBar(const std::string& formulation, const std::string& pressureBC, const std::string& strategy) {
    json j = {{"formulation", formulation}, {"plane", "strain"},
              {"mesh", {{"type", "rectangle"}, {"length", 2}, {"height", 0.5}, {"nx", 10}, {"ny", 2}}},
              {"material", {{"E", 200e9}, {"nu", 0.3}, {"rho", 7800}}},
              {"regions", {{{"name", "soft"}, {"material", {{"E", 20e9}, {"nu", 0.45}, {"rho", 2000}}},
                            {"cells", {{"columns", {5, 9}}}}}}},
              {"boundaries", {{"left", {{"type", "fixed"}}}, {"right", {{"type", "traction"}, {"traction", {1e6, 0}}}},
                              {"bottom", {{"type", "symmetry"}}}, {"top", {{"type", "symmetry"}}}}},
              {"time", {{"scheme", "static"}}},
              {"solver", {{"strategy", strategy}}}};
    if (formulation == "velocity-pressure") j["pressure_bc"] = pressureBC;
    if (strategy == "segregated") j["solver"]["tolerance"] = 1e-13, j["solver"]["max_outer"] = 20000;
    if (strategy == "segregated" && formulation == "displacement") j["solver"]["tolerance"] = 1e-10;
    return j;
}

// Plane strain moduli
struct Lame { double mu, lambda; };
Lame lame(double E, double nu) { return {E / (2 * (1 + nu)), E * nu / ((1 + nu) * (1 - 2 * nu))}; }

}  // namespace

TEST_CASE("layered bar: displacement, stresses and the pressure jump exact to round-off", "[layered][exact]") {
    const double t = 1e6;
    const Lame a = lame(200e9, 0.3), b = lame(20e9, 0.45);
    const double ea = t / (a.lambda + 2 * a.mu), eb = t / (b.lambda + 2 * b.mu);
    for (const char* strategy : {"coupled", "segregated"})
        for (const auto& [form, pbc] : {std::pair<std::string, std::string>{"displacement", ""},
                                        {"velocity-pressure", "normal-momentum"}, {"velocity-pressure", "traction-balance"}}) {
            Scene s = parseScene(layeredBar(form, pbc, strategy));
            const Mesh mesh = buildMesh(s.mesh);
            auto f = makeFormulation(s, mesh);
            REQUIRE(f->solveSteady().converged);
            f->prepareOutput();
            const std::vector<Tensor2> sig = f->stress();
            const std::vector<double> p = f->pressure();
            double eu = 0, es = 0, ep = 0, pa = 0, pb = 0;
            for (int i = 0; i < mesh.nCells(); ++i) {
                const double x = mesh.C[i].x();
                const bool soft = x > 1;
                const Lame& m = soft ? b : a;
                const double e = soft ? eb : ea;
                const double ux = soft ? ea * 1.0 + eb * (x - 1) : ea * x;
                const double pExact = -(t + 2 * m.lambda * e) / 3;
                (soft ? pb : pa) = pExact;
                eu = std::max(eu, (f->displacement().cells[i] - Vec2(ux, 0)).norm() / (ea + eb));
                es = std::max({es, std::abs(sig[i](0, 0) - t) / t, std::abs(sig[i](1, 1) - m.lambda * e) / t});
                ep = std::max(ep, std::abs(p[i] - pExact) / t);
            }
            INFO(form << " " << pbc << " " << strategy << ": u " << eu << " sigma " << es << " p " << ep
                      << " (the jump: " << pa << " -> " << pb << " Pa)");
            // Round-off of the solves: 1e-15..1e-13 measured (segregated: the loop's tolerance)
            const double tol = std::string(strategy) == "coupled" ? 1e-12 : 1e-9;
            CHECK(eu < tol);
            CHECK(es < tol);
            CHECK(ep < tol);
            CHECK(std::abs(pb - pa) > 0.1 * t);  // a real jump to reproduce
        }
}

namespace {
json layeredCylinder(const std::string& formulation, int nr) {
    json j = {{"formulation", formulation}, {"plane", "strain"},
              {"mesh", {{"type", "annulus"}, {"inner_radius", 1.0}, {"thickness", 1.0}, {"nx", nr}, {"ny", 2 * nr}}},
              {"material", {{"E", 4e9}, {"nu", 0.3}, {"rho", 1450}}},
              {"regions", {{{"name", "outer"}, {"material", {{"E", 40e9}, {"nu", 0.2}, {"rho", 7800}}},
                            {"cells", {{"radius", {1.5, 2.0}}}}}}},
              {"boundaries", {{"left", {{"type", "traction"}, {"pressure", 1e6}}}, {"right", {{"type", "traction"}}},
                              {"bottom", {{"type", "symmetry"}}}, {"top", {{"type", "symmetry"}}}}},
              {"time", {{"scheme", "static"}}},
              {"solver", {{"strategy", "coupled"}}}};
    if (formulation == "velocity-pressure") j["pressure_bc"] = "traction-balance";
    return j;
}
struct CylinderErrors { double ur, p; };
CylinderErrors cylinderErrors(const std::string& formulation, int nr) {
    Scene s = parseScene(layeredCylinder(formulation, nr));
    const Mesh mesh = buildMesh(s.mesh);
    auto f = makeFormulation(s, mesh);
    REQUIRE(f->solveSteady().converged);
    f->prepareOutput();
    const an::LayeredCylinder exact(1.0, {{4e9, 0.3, 1.5}, {40e9, 0.2, 2.0}}, true, 1e6);
    const std::vector<double> p = f->pressure();
    double eu = 0, ep = 0, V = 0;
    const double uScale = exact.radialDisplacement(1.0), pScale = 1e6;
    for (int i = 0; i < mesh.nCells(); ++i) {
        const double r = mesh.C[i].norm();
        const double ur = f->displacement().cells[i].dot(mesh.C[i] / r);
        eu += mesh.V[i] * std::pow((ur - exact.radialDisplacement(r)) / uScale, 2);
        ep += mesh.V[i] * std::pow((p[i] - exact.solidPressure(r)) / pScale, 2);
        V += mesh.V[i];
    }
    return {std::sqrt(eu / V), std::sqrt(ep / V)};
}
}  // namespace

TEST_CASE("compound Lame cylinder (two layers, E 1:10): u_r and p against the exact solution, order >= 1.8",
          "[layered][cylinder]") {
    for (const char* form : {"displacement", "velocity-pressure"}) {
        const CylinderErrors a = cylinderErrors(form, 8), b = cylinderErrors(form, 16);
        const double order = observedOrder(a.ur, b.ur);
        INFO(form << ": L2 u_r " << a.ur << " -> " << b.ur << " (order " << order << "), L2 p/p_in " << a.p << " -> " << b.p);
        CHECK(order >= 1.8);
        CHECK(b.ur < 2e-3);
        CHECK(b.p < 2e-2);
    }
}

TEST_CASE("spring support (Winkler bed): a layered bar pulled by a spring to its rest position", "[layered][spring]") {
    // The right end on a bed of stiffness k whose rest position is delta: the
    // traction -k (u_L - delta) stretches the bar, uniform stress s = M_i eps_i,
    // u_L = delta k C / (1 + k C) with C = L1/M1 + L2/M2 (M = lambda + 2mu, per
    // unit area).  Linear in each material: exact to round-off.  k C = 1 and
    // 1e4 (nearly fixed); both formulations, both strategies.
    const Lame a = lame(200e9, 0.3), b = lame(20e9, 0.45);
    const double C = 1.0 / (a.lambda + 2 * a.mu) + 1.0 / (b.lambda + 2 * b.mu), delta = 1e-4;
    for (double kC : {1.0, 1e4})
        for (const char* strategy : {"coupled", "segregated"})
            for (const auto& [form, pbc] : {std::pair<std::string, std::string>{"displacement", ""},
                                            {"velocity-pressure", "normal-momentum"}, {"velocity-pressure", "traction-balance"}}) {
                json j = layeredBar(form, pbc, strategy);
                j["boundaries"]["right"] = {{"type", "spring"}, {"stiffness", kC / C}, {"rest", {delta, 0}}};
                Scene s = parseScene(j);
                const Mesh mesh = buildMesh(s.mesh);
                auto f = makeFormulation(s, mesh);
                REQUIRE(f->solveSteady().converged);
                f->prepareOutput();
                const double uL = delta * kC / (1 + kC), t = uL / C;  // the end displacement, the stress
                const double ea = t / (a.lambda + 2 * a.mu), eb = t / (b.lambda + 2 * b.mu);
                const std::vector<Tensor2> sig = f->stress();
                double eu = 0, es = 0;
                for (int i = 0; i < mesh.nCells(); ++i) {
                    const double x = mesh.C[i].x(), ux = x > 1 ? ea + eb * (x - 1) : ea * x;
                    eu = std::max(eu, (f->displacement().cells[i] - Vec2(ux, 0)).norm() / uL);
                    es = std::max(es, std::abs(sig[i](0, 0) - t) / t);
                }
                INFO(form << " " << pbc << " " << strategy << ", kC = " << kC << ": u " << eu << " s_xx " << es);
                const double tol = std::string(strategy) == "coupled" ? 1e-10 : 1e-7;
                CHECK(eu < tol);
                CHECK(es < tol);
            }
}
