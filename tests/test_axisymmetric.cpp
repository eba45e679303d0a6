// Axisymmetric geometry (mesh.geometry "axisymmetric"): the (r, z) plane
// revolved about the axis x = 0.  Checked against a manufactured solution
// (orthogonal and skewed grids, on the axis and off it), the thick cylinder
// in plane strain as an r-z strip (Lame), and the thick-walled sphere under
// internal pressure on the annulus mesh read in the r-z plane.
#include "formulations/displacement_solver.hpp"
#include "formulations/velocity_pressure_solver.hpp"
#include "lame.hpp"
#include "manufactured.hpp"
#include "run/run.hpp"
#include "scene_message.hpp"
#include <fstream>
#include "catch.hpp"
#include <cmath>
#include "observed_order.hpp"

using namespace unifsi;
using unifsi::analytic::observedOrder;

namespace {

// L2 (volume-weighted) error of the cell displacement on [r0, r0+1] x [0, 1]:
// the axis (r0 = 0) or a fixed side on the left, the bottom fixed, right and
// top given the exact traction.
double axisymmetricMmsError(int n, double skew, double r0) {
    test::ManufacturedAxisymmetric mms{Elasticity{1.0, 0.3, 1.0, Plane::strain}};
    Mesh mesh = rectangleMesh(r0, 0, 1, 1, n, n, 1.0, skew, Geometry::axisymmetric);
    auto exact = [mms](const Vec2& x) { return mms.D(x); };
    auto traction = [mms](const Vec2& x, const Vec2& nrm) { return Vec2(mms.sigma(x) * nrm); };
    DisplacementBCs bcs;
    bcs[0] = r0 == 0 ? symmetryBC() : fixedBC(exact);
    bcs[1] = tractionBC(traction);
    bcs[2] = fixedBC(exact);
    bcs[3] = tractionBC(traction);
    SolverControls controls;
    controls.strategy = Strategy::coupled;
    DisplacementSolver solver(mesh, mms.mat, std::move(bcs), TimeScheme{Scheme::euler, 1.0},
                              controls, atCellCentres(mesh, [mms](const Vec2& x, double) { return mms.bodyForce(x); }));
    REQUIRE(solver.solveSteady().converged);
    double e2 = 0, vol = 0;
    for (int i = 0; i < mesh.nCells(); ++i) {
        e2 += (solver.D().cells[i] - exact(mesh.C[i])).squaredNorm() * mesh.V[i];
        vol += mesh.V[i];
    }
    return std::sqrt(e2 / vol);
}

void checkOrder(double skew, double r0, int n0) {
    const double e1 = axisymmetricMmsError(n0, skew, r0), e2 = axisymmetricMmsError(2 * n0, skew, r0),
                 e3 = axisymmetricMmsError(4 * n0, skew, r0);
    const double p1 = observedOrder(e1, e2), p2 = observedOrder(e2, e3);
    INFO("errors " << e1 << " " << e2 << " " << e3 << "  orders " << p1 << " " << p2);
    CHECK(p1 >= 1.8);
    CHECK(p2 >= 1.8);
}

}  // namespace

TEST_CASE("axisymmetric MMS: second order on an orthogonal grid with the axis", "[axisymmetric][order]") {
    checkOrder(0.0, 0.0, 8);
}
TEST_CASE("axisymmetric MMS: second order on a skewed grid with the axis", "[axisymmetric][order]") {
    checkOrder(0.06, 0.0, 12);
}
TEST_CASE("axisymmetric MMS: second order off the axis (a hollow body)", "[axisymmetric][order]") {
    checkOrder(0.0, 0.5, 8);
    checkOrder(0.06, 0.5, 12);
}

namespace {
struct SphereErrors { double ur, stt, srr, hoop; };

// L2 errors (volume-weighted, relative to u_R(a) and p) of the sphere scene
// on nr x 2nr cells: u_R, the meridional and radial stresses, and the hoop
// stress -3p - tr(sigma) (the out-of-plane one; = sigma_tt for the sphere).
SphereErrors sphereErrors(const std::string& formulation, int nr, const std::string& strategy = "coupled") {
    std::ifstream in("../studies/scenes/sphere.json");
    REQUIRE(in.good());
    json j = json::parse(in);
    j["formulation"] = formulation;
    if (formulation == "velocity-pressure") j["pressure_bc"] = "traction-balance";
    j["mesh"]["nx"] = nr;
    j["mesh"]["ny"] = 2 * nr;
    j["solver"]["strategy"] = strategy;
    Scene s = parseScene(j);
    const Mesh mesh = buildMesh(s.mesh);
    REQUIRE(mesh.axisymmetric());
    auto form = makeFormulation(s, mesh);
    REQUIRE(form->solveSteady().converged);
    form->prepareOutput();
    const analytic::LameSphere lame(1.0, 1.0, 1e6, s.material.E, s.material.nu);
    const std::vector<Tensor2> sig = form->stress();
    const std::vector<double> p = form->pressure();
    double eu = 0, et = 0, er = 0, eh = 0, V = 0;
    const double u0 = lame.radialDisplacement(1.0), p0 = 1e6;
    for (int i = 0; i < mesh.nCells(); ++i) {
        const Vec2 x = mesh.C[i];
        const double R = x.norm();
        const Vec2 eR = x / R, eT(-eR.y(), eR.x());
        const double uR = form->displacement().cells[i].dot(eR);
        eu += mesh.V[i] * std::pow((uR - lame.radialDisplacement(R)) / u0, 2);
        et += mesh.V[i] * std::pow((eT.dot(sig[i] * eT) - lame.sigmaTT(R)) / p0, 2);
        er += mesh.V[i] * std::pow((eR.dot(sig[i] * eR) - lame.sigmaRR(R)) / p0, 2);
        eh += mesh.V[i] * std::pow((-3 * p[i] - sig[i].trace() - lame.sigmaTT(R)) / p0, 2);
        V += mesh.V[i];
    }
    return {std::sqrt(eu / V), std::sqrt(et / V), std::sqrt(er / V), std::sqrt(eh / V)};
}
}  // namespace

TEST_CASE("axisymmetric sphere under internal pressure: u_R and the stresses against Lame, order >= 1.8 in u_R",
          "[axisymmetric][sphere]") {
    for (const char* f : {"displacement", "velocity-pressure"}) {
        const SphereErrors a = sphereErrors(f, 8), b = sphereErrors(f, 16), c = sphereErrors(f, 32);
        const double p1 = observedOrder(a.ur, b.ur), p2 = observedOrder(b.ur, c.ur);
        INFO(f << ": L2 u_R " << a.ur << " " << b.ur << " " << c.ur << " (orders " << p1 << " " << p2 << "); at 32: s_tt "
               << c.stt << ", s_RR " << c.srr << ", hoop " << c.hoop << "; at 16: " << b.stt << " " << b.srr << " " << b.hoop);
        CHECK(p1 >= 1.8);
        CHECK(p2 >= 1.8);
        // The stresses at 32 x 64 (measured L2, of p: s_tt 4.7e-4, s_RR 1.06e-3, hoop 4.5e-4 displacement;
        // 4.5e-4, 3.1e-4, 4.5e-4 velocity-pressure): within twice the largest
        CHECK(c.stt < 2e-3);
        CHECK(c.srr < 2e-3);
        CHECK(c.hoop < 2e-3);
    }
}

TEST_CASE("axisymmetric sphere: the segregated loop converges to the coupled answer", "[axisymmetric][sphere]") {
    const SphereErrors a = sphereErrors("displacement", 8, "coupled"), b = sphereErrors("displacement", 8, "segregated");
    CHECK(b.ur == Approx(a.ur).epsilon(1e-3));
}

TEST_CASE("axisymmetric r-z strip of a thick cylinder in plane strain is Lame's cylinder", "[axisymmetric][cylinder]") {
    // r in [1, 2], z in [0, 0.25], the ends z = 0 and 0.25 symmetry planes (eps_zz = 0)
    json j = json::parse(R"({
      "formulation": "displacement",
      "mesh": {"type": "rectangle", "geometry": "axisymmetric", "origin": [1, 0], "length": 1, "height": 0.25, "nx": 16, "ny": 2},
      "material": {"E": 4e9, "nu": 0.3, "rho": 1450},
      "boundaries": {"left": {"type": "traction", "pressure": 1e6}, "right": {"type": "traction"},
                     "bottom": {"type": "symmetry"}, "top": {"type": "symmetry"}},
      "time": {"scheme": "static"}, "solver": {"strategy": "coupled"}})");
    auto errors = [&](const std::string& formulation, int n) {
        j["formulation"] = formulation;
        if (formulation == "velocity-pressure") j["pressure_bc"] = "traction-balance";
        j["mesh"]["nx"] = n;
        Scene s = parseScene(j);
        const Mesh mesh = buildMesh(s.mesh);
        auto form = makeFormulation(s, mesh);
        REQUIRE(form->solveSteady().converged);
        form->prepareOutput();
        const analytic::LameCylinder lame(1.0, 1.0, 1e6, s.material.E, s.material.nu);
        const std::vector<Tensor2> sig = form->stress();
        const std::vector<double> p = form->pressure();
        double eu = 0, ez = 0;
        for (int i = 0; i < mesh.nCells(); ++i) {
            const double r = mesh.C[i].x();
            eu = std::max(eu, std::abs(form->displacement().cells[i].x() - lame.radialDisplacement(r)) / lame.radialDisplacement(1.0));
            // sigma_zz (the axial stress, in plane here) is nu (s_rr + s_tt) = 2 nu A
            ez = std::max(ez, std::abs(sig[i](1, 1) - lame.sigmaZZ(r)) / 1e6);
            CHECK(std::abs(form->displacement().cells[i].y()) < 1e-9 * lame.radialDisplacement(1.0));
        }
        return std::make_pair(eu, ez);
    };
    for (const char* f : {"displacement", "velocity-pressure"}) {
        const auto a = errors(f, 16), b = errors(f, 32);
        INFO(f << ": max u_r error " << a.first << " -> " << b.first << ", s_zz " << a.second << " -> " << b.second);
        CHECK(observedOrder(a.first, b.first) >= 1.8);
        CHECK(b.first < 1e-3);
        CHECK(b.second < 0.01);
    }
}

TEST_CASE("axisymmetric scenes: a mesh crossing r < 0, an axis condition off the axis and the axis without it are refused",
          "[axisymmetric][scene]") {
    std::ifstream in("../studies/scenes/sphere.json");
    REQUIRE(in.good());
    const json sphere = json::parse(in);
    CHECK(sceneMessage(sphere) == "accepted");
    json rect = json::parse(R"({
      "formulation": "displacement",
      "mesh": {"type": "rectangle", "geometry": "axisymmetric", "origin": [0, 0], "length": 1, "height": 1, "nx": 4, "ny": 4},
      "material": {"E": 1e9, "nu": 0.3, "rho": 1000},
      "boundaries": {"left": {"type": "axis"}, "right": {"type": "traction", "pressure": 1e5},
                     "bottom": {"type": "fixed"}, "top": {"type": "traction"}},
      "time": {"scheme": "static"}})");
    CHECK(sceneMessage(rect) == "accepted");
    json j = rect;
    j["mesh"]["origin"] = json::array({-0.5, 0});
    CHECK_THAT(sceneMessage(j), Contains("mesh.origin") && Contains("r < 0"));
    j = rect;
    j["mesh"]["origin"] = json::array({0.5, 0});  // off the axis: the left side is not on it
    CHECK_THAT(sceneMessage(j), Contains("boundaries.left.type") && Contains("does not lie on it"));
    j = rect;
    j["boundaries"]["left"] = json{{"type", "symmetry"}};  // on the axis, another condition
    CHECK_THAT(sceneMessage(j), Contains("boundaries.left.type") && Contains("must be \"axis\""));
    j = rect;
    j["boundaries"]["right"] = json{{"type", "axis"}};
    CHECK_THAT(sceneMessage(j), Contains("boundaries.right.type") && Contains("does not lie on it"));
    j = sphere;
    j["boundaries"]["bottom"] = json{{"type", "axis"}};
    CHECK_THAT(sceneMessage(j), Contains("boundaries.bottom.type") && Contains("top side"));
    j = rect;
    j["mesh"].erase("geometry");  // planar: no axis
    j["plane"] = "strain";
    CHECK_THAT(sceneMessage(j), Contains("boundaries.left.type") && Contains("needs mesh.geometry"));
    j = rect;
    j["plane"] = "strain";
    CHECK_THAT(sceneMessage(j), Contains("plane") && Contains("no meaning"));
    j = rect;
    j["mesh"]["depth"] = 2.0;
    CHECK_THAT(sceneMessage(j), Contains("mesh.depth") && Contains("no meaning"));
    j = rect;
    j["mesh"]["geometry"] = "cylindrical";
    CHECK_THAT(sceneMessage(j), Contains("mesh.geometry"));
    // A static body of revolution with nothing holding its axial translation
    j = rect;
    j["boundaries"]["bottom"] = json{{"type", "traction"}};
    CHECK_THAT(sceneMessage(j), Contains("rigid-body"));
    // A loaded bore narrower than half a cell is refused, one narrower than four cells warned of
    j = rect;
    j["mesh"]["origin"] = json::array({0.01, 0});
    j["mesh"]["nx"] = 16;
    j["boundaries"]["left"] = json{{"type", "traction"}, {"pressure", 1e5}};
    CHECK_THAT(sceneMessage(j), Contains("boundaries.left") && Contains("bore") && Contains("mesh.nx at least"));
    j["mesh"]["nx"] = 64;
    const Scene warned = parseScene(j);
    REQUIRE(warned.warnings.size() == 1);
    CHECK_THAT(warned.warnings[0], Contains("bore") && Contains("not resolved well"));
    // The Mesh itself refuses a node at r < 0
    CHECK_THROWS_AS(rectangleMesh(-0.1, 0, 1, 1, 2, 2, 1.0, 0.0, Geometry::axisymmetric), InputError);
}

namespace {
// The velocity-pressure formulation on the same manufactured field (the static
// problem div(dev sigma) - grad p + f = 0 with p = -K (tr grad D + u_r/r) is the
// same equilibrium): L2 errors of D and p on [0, 1]^2 with the axis.
std::pair<double, double> axisymmetricVpError(int n, double skew, PressureBC closure) {
    test::ManufacturedAxisymmetric mms{Elasticity{1.0, 0.3, 1.0, Plane::strain}};
    Mesh mesh = rectangleMesh(0, 0, 1, 1, n, n, 1.0, skew, Geometry::axisymmetric);
    auto exact = [mms](const Vec2& x) { return mms.D(x); };
    auto traction = [mms](const Vec2& x, const Vec2& nrm) { return Vec2(mms.sigma(x) * nrm); };
    DisplacementBCs bcs;
    bcs[0] = symmetryBC();
    bcs[1] = tractionBC(traction);
    bcs[2] = fixedBC(exact);
    bcs[3] = tractionBC(traction);
    SolverControls controls;
    controls.pressureBC = closure;
    controls.strategy = Strategy::coupled;
    VelocityPressureSolver solver(mesh, mms.mat, std::move(bcs), TimeScheme{Scheme::euler, 1.0}, controls,
                                  atCellCentres(mesh, [mms](const Vec2& x, double) { return mms.bodyForce(x); }));
    REQUIRE(solver.solveSteady().converged);
    const double K = mms.mat.pressureModulus();
    double eD = 0, ep = 0, vol = 0;
    for (int i = 0; i < mesh.nCells(); ++i) {
        const Vec2& x = mesh.C[i];
        eD += (solver.D().cells[i] - exact(x)).squaredNorm() * mesh.V[i];
        ep += std::pow(solver.p().cells[i] + K * (mms.gradD(x).trace() + mms.hoop(x)), 2) * mesh.V[i];
        vol += mesh.V[i];
    }
    return {std::sqrt(eD / vol), std::sqrt(ep / vol)};
}
}  // namespace

TEST_CASE("axisymmetric MMS with the velocity-pressure formulation: second order in D with the axis, orthogonal and skewed",
          "[axisymmetric][vp][order]") {
    for (double skew : {0.0, 0.06})
        for (PressureBC closure : {PressureBC::cellPressure, PressureBC::tractionBalance}) {
            const int n0 = skew > 0 ? 12 : 8;
            const auto a = axisymmetricVpError(n0, skew, closure), b = axisymmetricVpError(2 * n0, skew, closure),
                       c = axisymmetricVpError(4 * n0, skew, closure);
            const double o1 = observedOrder(a.first, b.first), o2 = observedOrder(b.first, c.first);
            INFO(pressureBCName(closure) << ", skew " << skew << ": D errors " << a.first << " " << b.first << " " << c.first
                                         << " orders " << o1 << " " << o2 << "; p errors " << a.second << " " << b.second << " "
                                         << c.second << " order " << observedOrder(b.second, c.second));
            CHECK(o1 >= 1.8);
            CHECK(o2 >= 1.8);
            // The pressure: first order in the boundary cells, as planar (test_vp_mms); measured 1.40-1.50 here
            CHECK(observedOrder(b.second, c.second) >= 1.3);
        }
}
