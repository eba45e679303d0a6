// Bad input: each malformed scene gets one clear message that names the key
// and the reason, and the program exits non-zero.
#include "beam_scene.hpp"
#include "catch.hpp"
#include <cstdlib>
#include <fstream>
#include <map>

using namespace unifsi;

namespace {
// A small valid scene: the paper's beam on 8x2 cells, plane stress, 100 steps.
json validScene() { return test::beamScene(8, 2, "stress", 0.01); }

// The message of the InputError thrown by parsing the mutated scene.
std::string errorOf(const std::vector<std::string>& sets, const std::vector<std::string>& removes = {}) {
    json j = validScene();
    for (const auto& s : sets) applyOverride(j, s);
    for (const auto& r : removes) {
        auto dot = r.find('.');
        if (dot == std::string::npos) j.erase(r);
        else j[r.substr(0, dot)].erase(r.substr(dot + 1));
    }
    try {
        parseScene(j);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}
}  // namespace

TEST_CASE("the valid scene parses, with defaults filled into the resolved scene", "[scene]") {
    Scene s = parseScene(validScene());
    CHECK(s.time.steps == 100);
    CHECK(s.resolved["solver"]["tolerance"] == 1e-6);
    CHECK(s.resolved["mesh"]["depth"] == 1.0);
    CHECK(s.material.plane == Plane::stress);
}

TEST_CASE("malformed scenes: each message names the key and the reason", "[scene][input]") {
    CHECK_THAT(errorOf({"colour=\"red\""}), Contains("colour: unknown key"));
    CHECK_THAT(errorOf({"material.Young=1"}), Contains("material.Young: unknown key"));
    CHECK_THAT(errorOf({"material.E=\"4e9\""}), Contains("material.E: must be a number"));
    CHECK_THAT(errorOf({"material.E=-4e9"}), Contains("material.E: must be > 0"));
    CHECK_THAT(errorOf({"material.nu=0.7"}), Contains("material.nu: must be in (-1, 0.5]"));
    CHECK_THAT(errorOf({"material.nu=-1"}), Contains("material.nu: must be in (-1, 0.5]"));
    CHECK_THAT(errorOf({"material.rho=0"}), Contains("material.rho: must be > 0"));
    CHECK_THAT(errorOf({"time.dt=0"}), Contains("time.dt: must be > 0"));
    CHECK_THAT(errorOf({"time.dt=3e-3"}), Contains("time.dt: does not fit"));
    CHECK_THAT(errorOf({"time.scheme=\"rk4\""}), Contains("time.scheme: must be one of"));
    CHECK_THAT(errorOf({"solver.strategy=\"monolithic\""}), Contains("solver.strategy: must be one of"));
    CHECK_THAT(errorOf({"solver.strategy=\"segregated\"", "solver.propagate=true"}), Contains("solver.propagate: needs solver.strategy"));
    CHECK_THAT(errorOf({"solver.strategy=\"coupled\"", "solver.propagate=true"}), Contains("needs output.probe_every >= 2"));
    CHECK_THAT(errorOf({"solver.propagate=1"}), Contains("solver.propagate: must be true or false"));
    CHECK_THAT(errorOf({"solver.strategy=\"segregated\"", "solver.factorisation=\"band\""}), Contains("solver.factorisation: needs solver.strategy"));
    CHECK_THAT(errorOf({"solver.strategy=\"coupled\"", "solver.factorisation=\"lu\""}),
               Contains("solver.factorisation: must be one of"));
    CHECK_THAT(errorOf({"mesh.nx=0"}), Contains("mesh.nx: must be in [1, 100000], got 0"));
    CHECK_THAT(errorOf({"mesh.ny=2.5"}), Contains("mesh.ny: must be an integer"));
    CHECK_THAT(errorOf({"probes=[{\"name\":\"p\",\"point\":[25,0]}]"}), Contains("probes[0].point"));
    CHECK_THAT(errorOf({"probes=[{\"name\":\"p\",\"point\":[25,0]}]"}), Contains("outside the domain"));
    CHECK_THAT(errorOf({}, {"plane"}), Contains("plane: is required"));
    CHECK_THAT(errorOf({"plane=\"strain\"", "material.nu=0.5"}), Contains("material.nu: nu = 0.5 in plane strain"));
    CHECK_THAT(errorOf({"boundaries.left.type=\"clamped\""}), Contains("boundaries.left.type: must be one of"));
    CHECK_THAT(errorOf({}, {"boundaries.top"}), Contains("boundaries.top: is required"));
    CHECK_THAT(errorOf({"boundaries.left.traction=[0,0]"}), Contains("boundaries.left.traction: unknown key"));
    CHECK_THAT(errorOf({"boundaries.left={\"type\":\"traction\"}", "time={\"scheme\":\"static\"}"}),
               Contains("a static solve needs a \"fixed\" boundary, or symmetry"));
    CHECK_THAT(errorOf({"time={\"scheme\":\"static\",\"dt\":1e-4}"}), Contains("time.dt: has no meaning"));
    CHECK_THAT(errorOf({"mesh.length=[20]"}), Contains("mesh.length: must be a number"));
    CHECK_THAT(errorOf({"solver.max_outer=0"}), Contains("solver.max_outer: must be in [1, 100000000]"));
    // the velocity-pressure formulation's keys
    CHECK_THAT(errorOf({"formulation=\"velocity-pressure\""}), Contains("pressure_bc: is required"));
    // a spring side gives the traction too: its closure is required, not defaulted (issue 41)
    CHECK_THAT(errorOf({"formulation=\"velocity-pressure\"", "boundaries.right={\"type\":\"spring\",\"stiffness\":1e9}",
                        "boundaries.top={\"type\":\"symmetry\"}", "boundaries.bottom={\"type\":\"symmetry\"}"}),
               Contains("pressure_bc: is required"));
    CHECK_THAT(errorOf({"formulation=\"velocity-pressure\"", "pressure_bc=\"zero\""}), Contains("pressure_bc: must be one of"));
    CHECK_THAT(errorOf({"piso.outer=4"}), Contains("piso: belongs to the \"velocity-pressure\" formulation only"));
    CHECK_THAT(errorOf({"formulation=\"velocity-pressure\"", "pressure_bc=\"normal-momentum\"", "piso.correctors=0"}),
               Contains("piso.correctors: must be in [1, 100]"));
    CHECK_THAT(errorOf({"formulation=\"velocity-pressure\"", "pressure_bc=\"normal-momentum\"", "solver.tolerance=1e-6"}),
               Contains("solver.tolerance: a transient velocity-pressure run uses piso.outer and piso.tolerance"));
    CHECK_THAT(errorOf({"formulation=\"velocity-pressure\"", "pressure_bc=\"normal-momentum\"", "piso.typo=1"}),
               Contains("piso.typo: unknown key"));
}

TEST_CASE("a velocity-pressure scene accepts nu = 0.5 in plane strain", "[scene]") {
    json j = validScene();
    applyOverride(j, "formulation=\"velocity-pressure\"");
    applyOverride(j, "pressure_bc=\"traction-balance\"");
    applyOverride(j, "plane=\"strain\"");
    applyOverride(j, "material.nu=0.5");
    Scene s = parseScene(j);
    CHECK(s.material.compressibility() == 0.0);
    CHECK(s.solver.piso.correctors == 2);
    CHECK(s.solver.piso.outer == 4);
}

TEST_CASE("the program exits 2 with the message on bad input, 0 on a valid scene", "[scene][input][cli]") {
    // The tests run from build/, beside the program.
    {
        std::ofstream("bad_scene.json") << "{ \"formulation\": \"displacement\", ";
        std::ofstream("good_scene.json") << validScene().dump();
    }
    CHECK(WEXITSTATUS(std::system("./unifsi check bad_scene.json 2>/dev/null")) == 2);  // not JSON
    CHECK(WEXITSTATUS(std::system("./unifsi check missing_file.json 2>/dev/null")) == 2);
    CHECK(WEXITSTATUS(std::system("./unifsi check good_scene.json --set material.E=-1 2>/dev/null")) == 2);
    CHECK(WEXITSTATUS(std::system("./unifsi check good_scene.json --bogus 2>/dev/null")) == 2);
    CHECK(WEXITSTATUS(std::system("./unifsi check good_scene.json >/dev/null")) == 0);
}

TEST_CASE("the resolved scene (summary.json's \"scene\") reads back as the same scene", "[scene]") {
    json vp = validScene();
    vp["formulation"] = "velocity-pressure";
    vp["pressure_bc"] = "traction-balance";
    json seg = validScene();
    seg["solver"] = {{"strategy", "segregated"}};
    json coupled = vp;
    coupled["solver"] = {{"strategy", "coupled"}, {"propagate", true}};
    coupled["output"] = {{"probe_every", 5}};
    json statik = validScene();
    statik["time"] = {{"scheme", "static"}};
    for (const json& j : {validScene(), vp, seg, coupled, statik}) {
        const Scene a = parseScene(j);
        INFO(a.resolved.dump());
        const Scene b = parseScene(a.resolved);
        CHECK(b.resolved == a.resolved);
        CHECK(b.solver.strategy == a.solver.strategy);
    }
}

// Every condition of the registry (boundary_types.cpp), checked by its
// properties: the scene's checks must agree with what each BoundaryType says
// of itself, for every condition there is (a new one is covered the day it
// is listed), not for the names the checks were once written with.
TEST_CASE("each condition's properties are what the scene's checks enforce", "[scene][input]") {
    // The smallest valid keys of each condition on the right side.
    const std::map<std::string, json> keys = {
        {"fixed", {}}, {"traction", {}}, {"symmetry", {}}, {"spring", {{"stiffness", 1e9}}},
        {"pressure", {{"pressure", 0.0}}}, {"velocity", {{"velocity", {0.0, 0.0}}}}, {"zero-gradient", {}}, {"axis", {}}};
    REQUIRE(keys.size() == boundaryTypes().size());
    for (const BoundaryType& t : boundaryTypes()) {
        INFO("boundaries.right.type = " << t.name);
        REQUIRE(keys.count(t.name) == 1);
        json side = keys.at(t.name);
        side["type"] = t.name;
        auto errorWith = [&](json j) {
            j["boundaries"]["right"] = side;
            try {
                parseScene(j);
            } catch (const InputError& e) {
                return std::string(e.what());
            }
            return std::string("(no error)");
        };
        const bool refusedElsewhere = t.axis;  // the axis's condition is refused off the axis whatever else
        // The axis's own condition, on a planar mesh's right side.
        CHECK((errorWith(validScene()).find("needs mesh.geometry \"axisymmetric\"") != std::string::npos) == t.axis);
        if (refusedElsewhere) continue;
        // A moving wall needs a transient scheme.
        json steady = validScene();
        steady["time"] = {{"scheme", "static"}};
        CHECK((errorWith(steady).find("needs a transient time scheme") != std::string::npos) == t.moves);
        // A loaded side needs the velocity-pressure formulation's pressure condition.
        // (the other sides not loaded: the left fixed, top and bottom symmetry planes)
        json vp = validScene();
        vp["formulation"] = "velocity-pressure";
        vp.erase("pressure_bc");
        vp["boundaries"]["top"] = {{"type", "symmetry"}};
        vp["boundaries"]["bottom"] = {{"type", "symmetry"}};
        BoundarySpec spec;
        spec.type = t.name;
        spec.stiffness = 1e9;
        INFO(errorWith(vp));
        CHECK((errorWith(vp).find("pressure_bc: is required") != std::string::npos) == loadsSide(spec));
        // A solid's condition on a side that touches a fluid; a fluid's on a side that touches none.
        json fluid = vp;
        fluid["pressure_bc"] = "cell-pressure";
        fluid["plane"] = "strain";
        fluid["regions"] = {{{"name", "water"},
                             {"fluid", {{"rho", 1000}, {"bulk_modulus", 2.2e9}, {"viscosity", 1e-3}}},
                             {"cells", {{"box", {{-1e3, -1e3}, {1e3, 1e3}}}}}}};
        INFO(errorWith(fluid));
        CHECK((errorWith(fluid).find("is a solid's condition, and this side touches a fluid region") != std::string::npos) ==
              (t.medium == SideMedium::solid));
        CHECK((errorWith(validScene()).find("is a fluid's condition, and this side touches no fluid") != std::string::npos) ==
              (t.medium == SideMedium::fluid));
    }
}
