// Fluid regions (issue 20): a barotropic fluid on the velocity-
// pressure unknowns, one grid with the solid, against exact answers:
//  - a fluid column on a solid column at rest under a pressure (uniaxial
//    strain): uniform pressures, the jump p_s/p_f = (1+nu)/(3(1-nu)) and
//    piecewise-linear displacements, exact but for the fluid's regularising
//    shear modulus (1e-8 K, fluid.hpp): to 1e-7;
//  - a plane pulse through a water-steel interface: the reflected and
//    transmitted amplitudes against the impedances and the pressure jump;
//  - the Lame cylinder with a gas annulus inside (the paper's Eqs. 17-20);
//  - oscillating shear through a viscous fluid layer into a gel layer;
//  - the convective term on Couette flow with uniform suction;
//  - bad fluid scenes refused with a message naming the key.
#include "lame.hpp"
#include "oscillating_shear.hpp"
#include "plane_wave.hpp"
#include "suction_couette.hpp"
#include "run/run.hpp"
#include "scene/scene.hpp"
#include "scene_message.hpp"
#include "catch.hpp"
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

using namespace unifsi;
namespace an = unifsi::analytic;

namespace {

json loadJson_(const std::string& path) {
    std::ifstream in(path);
    REQUIRE(in);
    return json::parse(in);
}

// The static solution of a scene, handed to check (with its mesh), fields up to date.
void solveStatic(const json& j, const std::function<void(const Mesh&, Formulation&)>& check) {
    Scene s = parseScene(j);
    const Mesh mesh = buildMesh(s.mesh);
    auto f = makeFormulation(s, mesh);
    REQUIRE(f->solveSteady().converged);
    f->prepareOutput();
    check(mesh, *f);
}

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
    // (Also with an incompressible fluid: its displacement is then uniform.)
    const double p0 = 1e6, E = 200e9, nu = 0.3;
    const double M = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));  // lambda + 2 mu of the steel
    const double jump = (1 + nu) / (3 * (1 - nu));                 // p_s / p_f in uniaxial strain
    for (const bool incompressible : {false, true})
        for (const char* strategy : {"coupled", "segregated"})
            for (const char* pbc : {"cell-pressure", "traction-balance", "normal-momentum"}) {
                CAPTURE(incompressible, strategy, pbc);
                json j = fluidOnSolidColumn(pbc, strategy);
                if (incompressible) j["regions"][0]["fluid"]["bulk_modulus"] = "incompressible";
                const double K = incompressible ? std::numeric_limits<double>::infinity() : 2.2e9;
                solveStatic(j, [&](const Mesh& mesh, Formulation& f) {
                    const std::vector<double> p = f.pressure();
                    const VectorField& D = f.displacement();
                    double ep = 0, eD = 0;
                    for (int i = 0; i < mesh.nCells(); ++i) {
                        const double x = mesh.C[i].x();
                        // u(2) = 0, strain -p0/M in the steel (x > 1), -p0/K in the water
                        const double u = x > 1 ? p0 / M * (2 - x) : p0 / M * 1 + p0 / K * (1 - x);
                        const double pe = x > 1 ? jump * p0 : p0;
                        ep = std::max(ep, std::abs(p[i] - pe) / p0);
                        eD = std::max(eD, std::abs(D.cells[i].x() - u) / (p0 / 2.2e9) + std::abs(D.cells[i].y()) / (p0 / 2.2e9));
                    }
                    CHECK(ep < 1e-7);
                    CHECK(eD < 1e-7);
                });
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

namespace {
// The plane-pulse scene of study_fsi (studies/scenes/fsi_plane_wave.json) on
// 600 cells (dx = 2.5 mm, 80 cells over the pulse in water), dt = 0.84375 us.
json planeWave(double E, double nu, double rho) {
    json j = loadJson_("../studies/scenes/fsi_plane_wave.json");
    j["mesh"]["nx"] = 600;
    j["mesh"]["height"] = 0.0025;
    j["regions"][0]["cells"]["box"] = {{0, 0}, {0.5, 0.0025}};
    j["time"]["dt"] = 0.84375e-6;
    j["material"] = {{"E", E}, {"nu", nu}, {"rho", rho}};
    j.erase("probes");
    return j;
}
}  // namespace

// R and T read, as study_fsi reads them, on the mean of the two cells either
// side of 0.25 m (water) and 0.75 m (solid); the jump on the interface cells.
// Measured on this mesh: R within 0.08% (steel) and 0.18% (foam), T 0.17% and
// 0.12%, the jump 0.003% and 0.014% (reports/fsi/waves.md); the bounds leave a
// factor of about 3 (a wrong interface traction moves R by its own size).
namespace {
struct WaveReading { double R, T, jump; };
// A pulse run: R and T on the mean of the two cells either side of 0.25 m and
// 0.75 m, the jump on the interface's cells when the water's peaks.
WaveReading readWave(const json& scene, const an::PlaneWaveInterface& w) {
    Scene s = parseScene(scene);
    const Mesh mesh = buildMesh(s.mesh);
    auto f = makeFormulation(s, mesh);
    const double split = 0.5 / w.fluidSpeed() + 0.5 * 1.35e-4;
    double inc = 0, ref = 0, trs = 0, jumpAtPeak = 0, pfPeak = 0;
    for (long n = 0; n < s.time.steps; ++n) {
        f->advance();
        f->prepareOutput();
        const std::vector<double> p = f->pressure();
        const std::vector<Tensor2> sig = f->stress();
        const double t = f->time(), pf = 0.5 * (p[99] + p[100]), sxx = 0.5 * (sig[299](0, 0) + sig[300](0, 0));
        if (t < split) inc = std::max(inc, pf);
        else if (std::abs(pf) > std::abs(ref)) ref = pf;
        if (std::abs(sxx) > std::abs(trs)) trs = sxx;  // its echo returns after the end
        if (p[199] > pfPeak) pfPeak = p[199], jumpAtPeak = p[200] / p[199];
    }
    return {ref / inc, -trs / inc, jumpAtPeak};
}
struct Solid { double E, nu, rho; };
const Solid kSteel{200e9, 0.3, 7850}, kFoam{5.014e8, 0.3, 300};
}  // namespace

TEST_CASE("plane pulse through water on steel and on foam: R, T and the pressure jump", "[fsi][waves]") {
    for (const Solid& sd : {kSteel, kFoam}) {
        CAPTURE(sd.E);
        const an::PlaneWaveInterface w{1000, 2.2e9, sd.E, sd.nu, sd.rho};
        const WaveReading r = readWave(planeWave(sd.E, sd.nu, sd.rho), w);
        CHECK(r.R == Approx(w.reflection()).epsilon(0.005));
        CHECK(r.T == Approx(w.transmission()).epsilon(0.005));
        CHECK(r.jump == Approx(w.pressureJump()).epsilon(5e-4));
    }
}

// The paper's traction balance at the interface itself, the pulse's side closed
// with the cell pressure (interface_pressure_bc), both strategies.  Measured on
// this mesh: R 0.23% (steel) and 0.011% (foam) off, T 0.008% and 0.13%, the
// jump on the interface cells 1.10% and 0.60% (coupled); the segregated PISO 2x4
// within 2.2e-5 of the coupled R, 4e-6 of T, 1.2e-3 of the jump.  Bounds: R, T
// 0.5% as above, the jump 1.5%, the strategies 1e-4 (R, T) and 3e-3 (the jump:
// PISO's splitting error on the interface cells).
TEST_CASE("plane pulse with traction balance at the interface: both strategies", "[fsi][waves][interface]") {
    for (const Solid& sd : {kSteel, kFoam}) {
        CAPTURE(sd.E);
        const an::PlaneWaveInterface w{1000, 2.2e9, sd.E, sd.nu, sd.rho};
        WaveReading r[2];
        for (int k = 0; k < 2; ++k) {
            json j = planeWave(sd.E, sd.nu, sd.rho);
            j["interface_pressure_bc"] = "traction-balance";
            j["solver"]["strategy"] = k ? "segregated" : "coupled";
            r[k] = readWave(j, w);
            CAPTURE(k);
            CHECK(r[k].R == Approx(w.reflection()).epsilon(0.005));
            CHECK(r[k].T == Approx(w.transmission()).epsilon(0.005));
            CHECK(r[k].jump == Approx(w.pressureJump()).epsilon(0.015));
        }
        CHECK(r[1].R == Approx(r[0].R).epsilon(1e-4));
        CHECK(r[1].T == Approx(r[0].T).epsilon(1e-4));
        CHECK(r[1].jump == Approx(r[0].jump).epsilon(3e-3));
    }
}

TEST_CASE("interface_pressure_bc: defaults to pressure_bc, its own choice, velocity-pressure only", "[fsi][input]") {
    json j = loadJson_("../studies/scenes/fsi_plane_wave.json");
    CHECK(parseScene(j).solver.interfacePressureBC == PressureBC::cellPressure);
    j["pressure_bc"] = "normal-momentum";
    CHECK(parseScene(j).solver.interfacePressureBC == PressureBC::normalMomentum);
    j["interface_pressure_bc"] = "traction-balance";
    const Scene s = parseScene(j);
    CHECK(s.solver.pressureBC == PressureBC::normalMomentum);
    CHECK(s.solver.interfacePressureBC == PressureBC::tractionBalance);
    j["interface_pressure_bc"] = "balance";
    CHECK_THROWS_WITH(parseScene(j), Contains("interface_pressure_bc"));
    json d = loadJson_("../studies/scenes/beam20x5.json");
    d["interface_pressure_bc"] = "cell-pressure";
    CHECK_THROWS_WITH(parseScene(d), Contains("belongs to the \"velocity-pressure\" formulation only"));
}

namespace {
// The gas cylinder's rings (radial index fastest, nGas gas cells then the
// wall's): the gas pressure's spread, the gas's last ring and the wall's first.
struct Rings { double gasMin = 1e300, gasMax = -1e300, pfi = 0, psi = 0; };
Rings rings(const Mesh& mesh, const std::vector<double>& p, int nx, int nGas, int around) {
    Rings r;
    for (int i = 0; i < mesh.nCells(); ++i) {
        const int ir = i % nx;
        if (ir < nGas) r.gasMin = std::min(r.gasMin, p[i]), r.gasMax = std::max(r.gasMax, p[i]);
        if (ir == nGas - 1) r.pfi += p[i] / around;
        if (ir == nGas) r.psi += p[i] / around;
    }
    return r;
}
}  // namespace

// The paper's Eqs. 17-20 with the gas modelled: h/r_i = 0.1, 8 cells through
// the wall and 8 through the gas.  Measured: p_si/p_fi 0.17% off (the first
// ring's pressure, first order; 0.32% on 4 cells), the gas uniform to 5e-11.
TEST_CASE("Lame cylinder with the gas inside: the gas uniform, p_si/p_fi against Eq. 17", "[fsi][lame]") {
    json j = loadJson_("../studies/scenes/fsi_cylinder.json");
    const double x = 0.1, nu = 0.3, pIn = 1e3;
    j["mesh"]["inner_radius"] = 1 - x;
    j["mesh"]["thickness"] = 2 * x;
    j["mesh"]["nx"] = 16;
    j["mesh"]["ny"] = 98;
    j["regions"][0]["cells"]["radius"] = {1 - x - 1e-9, 1.0};
    j.erase("probes");
    solveStatic(j, [&](const Mesh& mesh, Formulation& f) {
        const Rings r = rings(mesh, f.pressure(), 16, 8, 98);
        CHECK((r.gasMax - r.gasMin) / pIn < 1e-9);
        CHECK(r.pfi / pIn == Approx(1.0).epsilon(1e-7));  // the regulariser's share: 1.6e-8
        CHECK(r.psi / r.pfi == Approx(an::interfacePressureRatio(x, nu)).epsilon(0.005));
    });
}

// The paper's pressure conditions at the interface itself (solver/README.md,
// "The interface's pressure conditions"), on a thick wall, h/r_i = 1: 8 gas and
// 16 wall cells radially, 19 around.  Measured p_si/p_fi on the wall's first
// ring: traction balance 0.065% off, cell pressure 2.78%, normal momentum 2.42%
// (both first order: 13.7 -> 6.8 -> 3.5% at h/r_i = 2 for cell pressure).  Bounds:
// traction balance within 0.3%, the others within 4%; the gas uniform in each.
TEST_CASE("Lame cylinder, thick wall: the interface's three pressure conditions", "[fsi][lame][interface]") {
    json j = loadJson_("../studies/scenes/fsi_cylinder.json");
    const double x = 1, nu = 0.3, pIn = 1e3;
    j["mesh"]["inner_radius"] = 0.5;
    j["mesh"]["thickness"] = 1.5;
    j["mesh"]["nx"] = 24;
    j["mesh"]["ny"] = 19;
    j["regions"][0]["cells"]["radius"] = {0.5 - 1e-9, 1.0};
    j.erase("probes");
    for (const auto& closure : {std::pair<std::string, double>{"traction-balance", 0.003}, {"cell-pressure", 0.04},
                                {"normal-momentum", 0.04}}) {
        // Named, not a structured binding: the lambda below captures tol (clang refuses a binding in C++17).
        const std::string& pbc = closure.first;
        const double tol = closure.second;
        CAPTURE(pbc);
        j["pressure_bc"] = pbc;
        solveStatic(j, [&](const Mesh& mesh, Formulation& f) {
            const Rings r = rings(mesh, f.pressure(), 24, 8, 19);
            CHECK((r.gasMax - r.gasMin) / pIn < 1e-7);
            CHECK(r.psi / r.pfi == Approx(an::interfacePressureRatio(x, nu)).epsilon(tol));
        });
    }
}

// Case 3 of study_fsi on its coarsest mesh (30 cells across the layers, dt =
// T/200, 20 periods): measured L2 errors 0.19% (0 and 180 deg) and 0.13% (90,
// 270 deg) of the largest amplitude, 0.050% and 0.031% on 60 cells (order
// 1.9-2.0).  Bounds: 0.3% here; and the error must fall by at least 3 from 30
// to 60 cells (second order gives 4; a first-order interface or wall would
// give 2).  Both strategies.
TEST_CASE("oscillating shear through a viscous fluid into a gel: velocity profiles at four phases", "[fsi][viscous][order]") {
    const json base = loadJson_("../studies/scenes/fsi_shear.json");
    const double E = 290, nu = 0.45, H = 0.03, T = 0.1;
    const an::OscillatingShear ex{1000, 1.0, 0.02, 1000, E / (2 * (1 + nu)), 0.01, 0.1, 2 * M_PI / T};
    double scale = 0;
    for (int i = 0; i <= 1000; ++i) scale = std::max(scale, std::abs(ex.amplitude(H * i / 1000)));
    for (const char* strategy : {"coupled", "segregated"}) {
        CAPTURE(strategy);
        std::vector<double> worst;
        for (int ny : {30, 60}) {
            json j = base;
            j["mesh"]["ny"] = ny;
            j["time"]["dt"] = T / (200.0 * ny / 30);
            j["solver"]["strategy"] = strategy;
            j.erase("probes");
            Scene s = parseScene(j);
            const Mesh mesh = buildMesh(s.mesh);
            auto f = makeFormulation(s, mesh);
            const long quarter = 50L * ny / 30, last = s.time.steps - 4 * quarter;
            double w = 0;
            for (long n = 1; n <= s.time.steps; ++n) {
                f->advance();
                if (n <= last || (n - last) % quarter != 0) continue;
                const VectorField& U = *f->velocity();
                double e2 = 0;
                for (int i = 0; i < ny; ++i) e2 += std::pow(U.cells[i].x() - ex.velocity(mesh.C[i].y(), f->time()), 2);
                w = std::max(w, std::sqrt(e2 / ny) / scale);
            }
            worst.push_back(w);
        }
        CHECK(worst[0] < 0.003);
        CHECK(worst[0] / worst[1] > 3.0);
    }
}

TEST_CASE("a moving wall in a static scene, and velocity without its vector, are refused", "[fsi][input]") {
    json j = loadJson_("../studies/scenes/fsi_shear.json");
    j["time"] = {{"scheme", "static"}};
    j["boundaries"]["top"].erase("history");
    try {
        parseScene(j);
        FAIL("a static scene with a moving wall was accepted");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()).find("boundaries.top.type") != std::string::npos);
        CHECK(std::string(e.what()).find("transient") != std::string::npos);
    }
    j = loadJson_("../studies/scenes/fsi_shear.json");
    j["boundaries"]["top"].erase("velocity");
    try {
        parseScene(j);
        FAIL("a velocity side without its velocity was accepted");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()).find("boundaries.top.velocity") != std::string::npos);
    }
}

namespace {
// Whether the scene's warnings include one that contains the fragment
bool warnedOf(const json& j, const std::string& fragment) {
    for (const auto& w : parseScene(j).warnings)
        if (w.find(fragment) != std::string::npos) return true;
    return false;
}
}  // namespace

TEST_CASE("traction balance on a fluid's pressure side under the segregated loops is warned of", "[fsi][defaults]") {
    json j = loadJson_("../studies/scenes/fsi_plane_wave.json");
    j["solver"]["strategy"] = "segregated";
    j["pressure_bc"] = "traction-balance";
    CHECK(warnedOf(j, "odd-even"));
    j["pressure_bc"] = "cell-pressure";
    CHECK_FALSE(warnedOf(j, "odd-even"));
    j["pressure_bc"] = "traction-balance";
    j["solver"]["strategy"] = "coupled";
    CHECK_FALSE(warnedOf(j, "odd-even"));
}

// The paper's conditions at a fluid interface under the segregated static loop:
// the Lame cylinder with its gas diverged or stalled at each wall thickness
// measured (reports/fsi/README.md), so such a scene is warned of.
TEST_CASE("the interface's normal momentum or traction balance under the segregated static loop is warned of",
          "[fsi][defaults]") {
    const std::string w = "segregated static loop";
    json j = loadJson_("../studies/scenes/fsi_cylinder.json");
    j["solver"] = {{"strategy", "segregated"}};
    for (const char* pbc : {"normal-momentum", "traction-balance"}) {
        CAPTURE(pbc);
        j["pressure_bc"] = pbc;
        CHECK(warnedOf(j, w));
    }
    j["pressure_bc"] = "cell-pressure";
    CHECK_FALSE(warnedOf(j, w));
    j["interface_pressure_bc"] = "normal-momentum";  // the interface's own choice counts
    CHECK(warnedOf(j, w));
    j["pressure_bc"] = "traction-balance";
    j.erase("interface_pressure_bc");
    j["solver"]["strategy"] = "coupled";
    CHECK_FALSE(warnedOf(j, w));
}

// The convective term (Eq. 2) on Couette flow with uniform suction, Re = 10
// (studies/scenes/fsi_suction.json, 300 steps to the steady state): measured
// max |u - u_exact|/U0 = 0.0441 on 16 cells and 0.0116 on 32 (order 1.93; 64:
// 0.00302, 256: 1.9e-4, reports/fsi), both strategies to 1e-10 (the same
// equations: the flux of the extrapolated velocity is fixed in a step).
// Bounds: 0.015 on 32 cells and a fall by at least 3.3 from 16 (order >= 1.7;
// upwind, first order, gives 1.8).  Without the term the computed profile is
// the linear Couette one, exact on the mesh (to 1e-9, after 300 s).
TEST_CASE("convection: Couette flow with suction against the exact profile, both strategies", "[fsi][convection][order]") {
    const json base = loadJson_("../studies/scenes/fsi_suction.json");
    const an::SuctionCouette ex{1.0, 0.1, 0.01, 1.0};
    auto profile = [&](json j, int ny, const std::string& strategy) {
        j["mesh"]["ny"] = ny;
        j["solver"]["strategy"] = strategy;
        Scene s = parseScene(j);
        const Mesh mesh = buildMesh(s.mesh);
        auto f = makeFormulation(s, mesh);
        for (long n = 0; n < s.time.steps; ++n) f->advance();
        std::vector<double> u;
        for (int i = 0; i < mesh.nCells(); ++i) u.push_back(f->velocity()->cells[i].x());
        for (int i = 0; i < mesh.nCells(); ++i) CHECK(f->velocity()->cells[i].y() == Approx(0.1).epsilon(1e-3));
        return std::make_pair(mesh.C, u);
    };
    auto maxError = [&](const std::pair<std::vector<Vec2>, std::vector<double>>& r) {
        double e = 0;
        for (size_t i = 0; i < r.second.size(); ++i) e = std::max(e, std::abs(r.second[i] - ex.velocity(r.first[i].y())));
        return e;
    };
    const auto c16 = profile(base, 16, "coupled"), c32 = profile(base, 32, "coupled");
    const double e16 = maxError(c16), e32 = maxError(c32);
    CAPTURE(e16, e32);
    CHECK(e32 < 0.015);
    CHECK(e16 / e32 > 3.3);
    const auto s32 = profile(base, 32, "segregated");
    for (size_t i = 0; i < s32.second.size(); ++i) CHECK(s32.second[i] == Approx(c32.second[i]).margin(1e-8));
    json off = base;
    off["regions"][0]["fluid"].erase("convection");
    off["time"]["dt"] = 1.0, off["time"]["end"] = 300.0;  // its slowest mode decays as exp(-nu pi^2 t / h^2): slower
    const auto o = profile(off, 16, "coupled");
    for (size_t i = 0; i < o.second.size(); ++i) CHECK(o.second[i] == Approx(o.first[i].y()).margin(1e-9));
}

TEST_CASE("convection: needs a viscous fluid, one scheme, and a regulariser that stays small", "[fsi][convection][input]") {
    const json base = loadJson_("../studies/scenes/fsi_suction.json");
    const auto message = sceneMessage;
    REQUIRE(message(base) == "accepted");
    json j = base;
    j["regions"][0]["fluid"]["viscosity"] = 0;
    CHECK_THAT(message(j), Contains("regions[0].fluid.convection") && Contains("viscous"));
    j = base;
    j["regions"][0]["fluid"]["convection"] = "yes";
    CHECK_THAT(message(j), Contains("convection") && Contains("true or false"));
    j = base;
    j["regions"][0]["fluid"]["convection_scheme"] = "quick";
    CHECK_THAT(message(j), Contains("convection_scheme"));
    j["regions"][0]["fluid"]["convection"] = false;
    j["regions"][0]["fluid"]["convection_scheme"] = "upwind";
    CHECK_THAT(message(j), Contains("convection_scheme") && Contains("needs"));
    // Two convective fluids, two schemes
    j = base;
    j["regions"][0]["cells"] = {{"box", {{0, 0}, {0.05, 0.5}}}};
    j["regions"].push_back(j["regions"][0]);
    j["regions"][1]["name"] = "upper";
    j["regions"][1]["cells"] = {{"box", {{0, 0.5}, {0.05, 1}}}};
    j["regions"][1]["fluid"]["convection_scheme"] = "upwind";
    CHECK_THAT(message(j), Contains("regions[1].fluid.convection_scheme") && Contains("one scheme"));
    // A stiff solid makes the regulariser 1e-8 of it: 0.0038 Pa here, 23 times
    // the viscous stress by t = 60 s (measured: the profile 68% off): refused.
    j = base;
    j["material"]["E"] = 1e6;
    CHECK_THAT(message(j), Contains("regions[0].fluid.convection") && Contains("regularising"));
    j["time"]["end"] = 0.2;  // 0.077 of it at 0.2 s: still refused; 2e-3 at 6 ms (warned)
    CHECK_THAT(message(j), Contains("regularising"));
    j["time"]["end"] = 0.006;
    j["time"]["dt"] = 0.002;
    REQUIRE(message(j) == "accepted");
    CHECK(parseScene(j).warnings.size() == 1);
}

// A run that grows without bound stops as diverged while its values are still
// finite: the channel of reports/waves (K_f e/(a M) = 3) with its inlet as a
// second water region (density 1000.001, so that it stays apart) and traction
// balance at the interfaces grows at the corner where that interface meets the
// wall; measured: stopped at t = 1.397 ms (step 828), the pressure past 1000 times the
// stiffest modulus (2.2e12 Pa).  Before the check it reached 4e18 Pa by 2.1 ms
// and the run said ok.  The scene is warned of.
TEST_CASE("a pressure past 1000 times the stiffest modulus stops the run as diverged", "[fsi][divergence]") {
    json j = loadJson_("../studies/scenes/waves_channel.json");
    const double M = 2.2e9 * 0.005 / (0.01 * 3);  // K_f e/(a M) = 3
    j["material"]["E"] = M * (1 + 0.3) * (1 - 0.6) / (1 - 0.3);
    j["regions"][1]["fluid"]["rho"] = 1000.001;
    j["time"]["end"] = 900 * 1.6875e-6;
    Scene s = parseScene(j);
    REQUIRE(s.warnings.size() == 1);
    CHECK_THAT(s.warnings[0], Contains("between two fluid regions"));
    const Mesh mesh = buildMesh(s.mesh);
    auto f = makeFormulation(s, mesh);
    long n = 0;
    try {
        for (; n < s.time.steps; ++n) f->advance();
        FAIL("no divergence in " << n << " steps");
    } catch (const DivergenceError& e) {
        CAPTURE(e.what());
        CHECK_THAT(e.what(), Contains("1000 times the stiffest modulus"));
        CHECK(n > 700);  // not at once: a growth
    }
}

namespace {
// The warnings of a scene that name `what`
int warningsNaming(const Scene& s, const std::string& what) {
    int n = 0;
    for (const auto& w : s.warnings) n += w.find(what) != std::string::npos;
    return n;
}
}  // namespace

// Water on a rubber-like solid slower than the water (issue 40), as shipped:
// 40 cells per pulse length in the solid, 80 steps per pulse.  Measured (the
// cell either side of the far fluid probe, the first solid cell): R -0.82139
// against -0.82252 (-0.14%), T 0.17789 against 0.17748 (+0.23%); bound 1% each.
// With 10 cells per pulse length (nx 430) the solid's resolution is warned of
// (the measured 1% threshold: 26 cells), naming the material and the cells
// needed; with 40 it is not; 20 steps per pulse are warned of (28 needed).
TEST_CASE("water on rubber as shipped: R and T, and the resolution warned of where it is short", "[fsi][waves][resolution]") {
    const json j = loadJson_("../studies/scenes/fsi_rubber_wave.json");
    const Scene s = parseScene(j);
    CHECK(warningsNaming(s, "cells or more") == 0);
    CHECK(warningsNaming(s, "steps or more") == 0);
    const an::PlaneWaveInterface w{1000, 2.2e9, 5e6, 0.45, 1100};
    const RunResult r = runScene(s, false);
    REQUIRE(r.divergence.empty());
    auto series = [&](const std::string& probe, const std::string& c) -> const std::vector<double>& {
        for (const auto& p : r.probes)
            if (p.name == probe)
                for (size_t k = 0; k < p.columns.size(); ++k)
                    if (p.columns[k] == c) return p.series[k];
        FAIL("no probe " + probe + " " + c);
        throw;
    };
    const auto& pf = series("fluid_a", "p");
    const auto& sx = series("side_a", "sxx");
    const double incident = *std::max_element(pf.begin(), pf.end()), reflected = *std::min_element(pf.begin(), pf.end());
    const double transmitted = -*std::min_element(sx.begin(), sx.end());
    CAPTURE(incident, reflected / incident, transmitted / incident);
    CHECK(reflected / incident == Approx(w.reflection()).epsilon(0.01));
    CHECK(transmitted / incident == Approx(w.transmission()).epsilon(0.01));

    json coarse = j;
    coarse["mesh"]["nx"] = 430;
    const Scene c = parseScene(coarse);
    REQUIRE(warningsNaming(c, "cells or more") == 1);
    for (const auto& m : c.warnings)
        if (m.find("cells or more") != std::string::npos)
            CHECK_THAT(m, Contains("material") && Contains("is 9.99 cells long") && Contains("131 m/s") && Contains("26 cells"));
    json fast = j;
    fast["time"]["dt"] = 1.35e-4 / 20;
    CHECK(warningsNaming(parseScene(fast), "28 steps or more") == 1);
}

namespace {
// The N (or S) at which |error| falls to 1% in a reports/fsi ladder (CSV rows
// of pair, scheme, N, S, error), log-log interpolated: the largest over the pairs
double onePercentLevel(const std::string& path, const std::string& scheme, bool cells) {
    std::ifstream in(path);
    REQUIRE(in);
    std::string line;
    std::getline(in, line);  // pair,slower_medium,scheme,cells_per_pulse,steps_per_pulse,path_error_pct
    std::map<std::string, std::vector<std::pair<double, double>>> byPair;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
        REQUIRE(f.size() == 6);
        if (f[2] == scheme) byPair[f[0]].push_back({std::stod(cells ? f[3] : f[4]), std::abs(std::stod(f[5]))});
    }
    REQUIRE(byPair.size() == 2);
    double worst = 0;
    for (const auto& [pair, v] : byPair) {
        double level = NAN;
        for (size_t i = 1; i < v.size() && std::isnan(level); ++i)
            if (v[i].second <= 1 && v[i - 1].second > 1)
                level = v[i - 1].first * std::pow(v[i].first / v[i - 1].first, std::log(1 / v[i - 1].second) / std::log(v[i].second / v[i - 1].second));
        REQUIRE(std::isfinite(level));
        worst = std::max(worst, level);
    }
    return worst;
}
}  // namespace

// The warning's thresholds are the committed report's measurements (reports/fsi
// part 5), rounded up: regenerating the report with other numbers fails this.
TEST_CASE("the resolution warning's thresholds are those reports/fsi measured", "[fsi][resolution]") {
    const ResolutionThresholds t = resolutionThresholds();
    for (const char* scheme : {"bdf2", "euler"}) {
        const double cells = onePercentLevel("../reports/fsi/pairs_space.csv", scheme, true);
        CAPTURE(scheme, cells);
        CHECK(t.cellsPerPulse >= cells);
        CHECK(t.cellsPerPulse < 1.1 * cells + 1);
    }
    const double bdf2 = onePercentLevel("../reports/fsi/pairs_time.csv", "bdf2", false), euler = onePercentLevel("../reports/fsi/pairs_time.csv", "euler", false);
    CAPTURE(bdf2, euler);
    CHECK(t.stepsBdf2 >= bdf2);
    CHECK(t.stepsBdf2 < 1.1 * bdf2 + 1);
    CHECK(t.stepsEuler >= euler);
    CHECK(t.stepsEuler < 1.1 * euler + 1);
}
