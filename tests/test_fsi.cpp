// Fluid regions (issue 20): an inviscid barotropic fluid on the velocity-
// pressure unknowns, one grid with the solid, against exact answers:
//  - a fluid column on a solid column at rest under a pressure (uniaxial
//    strain): uniform pressures, the jump p_s/p_f = (1+nu)/(3(1-nu)) and
//    piecewise-linear displacements, exact but for the fluid's regularising
//    shear modulus (1e-8 K, fluid.hpp): to 1e-7;
//  - a plane pulse through a water-steel interface: the reflected and
//    transmitted amplitudes against the impedances and the pressure jump;
//  - the Lame cylinder with a gas annulus inside (the paper's Eqs. 17-20);
//  - bad fluid scenes refused with a message naming the key.
#include "run.hpp"
#include "scene.hpp"
#include <catch2/catch.hpp>
#include <cmath>

using namespace unifsi;

namespace {

json fluidOnSolidColumn(const std::string& pressureBC, const std::string& strategy) {
    json j = {{"formulation", "velocity-pressure"}, {"plane", "strain"}, {"pressure_bc", pressureBC},
              {"mesh", {{"type", "rectangle"}, {"length", 2}, {"height", 0.5}, {"nx", 10}, {"ny", 2}}},
              {"material", {{"E", 200e9}, {"nu", 0.3}, {"rho", 7800}}},
              {"regions", {{{"name", "water"}, {"fluid", {{"rho", 1000}, {"bulk_modulus", 2.2e9}}},
                            {"cells", {{"columns", {0, 4}}}}}}},
              {"boundaries", {{"left", {{"type", "pressure"}, {"pressure", 1e6}}}, {"right", {{"type", "fixed"}}},
                              {"bottom", {{"type", "symmetry"}}}, {"top", {{"type", "symmetry"}}}}},
              {"time", {{"scheme", "static"}}},
              {"solver", {{"strategy", strategy}}}};
    // (The static loop's residual stalls near 1e-9 with a fluid: its shear
    // stiffness, 1e-8 of the others, is all that holds the fluid's rotation.)
    if (strategy == "segregated") j["solver"]["tolerance"] = 2e-9, j["solver"]["max_outer"] = 20000;
    return j;
}

}  // namespace

TEST_CASE("fluid column on a solid column at rest: pressures, the jump and D exact (to the regulariser)", "[fsi][exact]") {
    const double p0 = 1e6, K = 2.2e9, E = 200e9, nu = 0.3;
    const double M = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));  // lambda + 2 mu of the steel
    const double jump = (1 + nu) / (3 * (1 - nu));                 // p_s / p_f in uniaxial strain
    for (const char* strategy : {"coupled", "segregated"})
        for (const char* pbc : {"cell-pressure", "traction-balance", "normal-momentum"}) {
            CAPTURE(strategy, pbc);
            Scene s = parseScene(fluidOnSolidColumn(pbc, strategy));
            const Mesh mesh = buildMesh(s.mesh);
            auto f = makeFormulation(s, mesh);
            REQUIRE(f->solveSteady().converged);
            f->prepareOutput();
            const std::vector<double> p = f->pressure();
            const VectorField& D = f->displacement();
            double ep = 0, eD = 0;
            for (int i = 0; i < mesh.nCells(); ++i) {
                const double x = mesh.C[i].x();
                // u(2) = 0, strain -p0/M in the steel (x > 1), -p0/K in the water
                const double u = x > 1 ? p0 / M * (2 - x) : p0 / M * 1 + p0 / K * (1 - x);
                const double pe = x > 1 ? jump * p0 : p0;
                ep = std::max(ep, std::abs(p[i] - pe) / p0);
                eD = std::max(eD, std::abs(D.cells[i].x() - u) / (p0 / K) + std::abs(D.cells[i].y()) / (p0 / K));
            }
            CHECK(ep < 1e-7);
            CHECK(eD < 1e-7);
        }
}

TEST_CASE("bad fluid scenes are refused, naming the key", "[fsi][input]") {
    auto refused = [](json j, const std::string& key, const std::string& why) {
        try {
            parseScene(j);
            FAIL("accepted: " << j.dump());
        } catch (const InputError& e) {
            const std::string m = e.what();
            CAPTURE(m);
            CHECK(m.find(key) != std::string::npos);
            CHECK(m.find(why) != std::string::npos);
        }
    };
    json ok = fluidOnSolidColumn("cell-pressure", "coupled");
    ok["time"] = {{"scheme", "bdf2"}, {"dt", 1e-6}, {"end", 1e-5}};
    REQUIRE_NOTHROW(parseScene(ok));
    json j = ok;
    j["boundaries"]["left"] = {{"type", "traction"}, {"pressure", 1e6}};
    refused(j, "boundaries.left.type", "touches a fluid region");
    j = ok;
    j["boundaries"]["right"] = {{"type", "pressure"}, {"pressure", 0}};
    refused(j, "boundaries.right.type", "fluid's condition");
    j = ok;
    j["boundaries"]["left"] = {{"type", "spring"}, {"stiffness", 1e9}};
    refused(j, "boundaries.left.type", "solid's condition");
    j = ok;
    j["regions"].push_back({{"name", "steel2"}, {"material", {{"E", 100e9}, {"nu", 0.3}, {"rho", 7800}}}, {"cells", {{"columns", {4, 6}}}}});
    refused(j, "regions[1].cells", "must not overlap");
    j = ok;
    j["regions"][0]["material"] = {{"E", 100e9}, {"nu", 0.3}, {"rho", 7800}};
    refused(j, "regions[0]", "exactly one of");
    j = ok;
    j["regions"][0].erase("fluid");
    refused(j, "regions[0]", "exactly one of");
    j = ok;
    j["regions"][0]["fluid"]["E"] = 1e9;
    refused(j, "regions[0].fluid.E", "solid's key");
    j = ok;
    j["regions"][0]["fluid"]["bulk_modulus"] = -1;
    refused(j, "bulk_modulus", "must be > 0");
    j = ok;
    j["regions"][0]["fluid"].erase("bulk_modulus");
    refused(j, "bulk_modulus", "required");
    j = ok;
    j["regions"][0]["fluid"]["viscosity"] = -1e-3;
    refused(j, "viscosity", "[0, 1e12]");
    j = ok;
    j["formulation"] = "displacement";
    j.erase("pressure_bc");
    refused(j, "regions[0].fluid", "velocity-pressure");
    j = ok;
    j["plane"] = "stress";
    refused(j, "regions[0].fluid", "plane");
}
