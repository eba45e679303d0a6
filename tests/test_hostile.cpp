// The catalogue of hostile input: each case runs the program (build/unifsi)
// on a malformed scene, a bad option or an unusable output directory, and
// checks its exit status (2 bad input, 3 cannot write) and a fragment of its
// message -- never a crash, a hang, or a silent default.
#include "beam_scene.hpp"
#include "io/output.hpp"
#include "catch.hpp"
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/file.h>
#include <unistd.h>

using namespace unifsi;

namespace {

const std::string dir = "hostile";

// A small valid scene: the 20x5 beam on 8x2 cells, plane stress, 100 steps.
std::string validText() { return test::beamScene(8, 2, "stress", 0.01).dump(); }

struct Outcome {
    int status;
    std::string err;
};

// Runs "./unifsi ARGS" with stderr captured; "{}" in ARGS is the scene file.
Outcome run(const std::string& args, const std::string& sceneText, const std::string& name) {
    std::filesystem::create_directories(dir);
    const std::string scene = dir + "/" + name + ".json", err = dir + "/" + name + ".err";
    {
        std::ofstream o(scene, std::ios::binary);
        o << sceneText;
    }
    std::string a = args;
    for (size_t at; (at = a.find("{}")) != std::string::npos;) a.replace(at, 2, scene);
    const int rc = std::system(("timeout 60 ./unifsi " + a + " > /dev/null 2> " + err).c_str());
    std::ifstream in(err);
    std::stringstream ss;
    ss << in.rdbuf();
    return {WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc), ss.str()};
}

struct Case {
    std::string name, args, text;  // text empty: the valid scene
    int status;
    std::string fragment;
};

std::string nested(int depth) { return "{\"title\":" + std::string(depth, '[') + std::string(depth, ']') + "}"; }

std::string withKey(const std::string& k, const std::string& v) {
    json j = json::parse(validText());
    j[k] = json::parse(v);
    return j.dump();
}

// The valid scene with one textual replacement (for what JSON cannot build).
std::string replaced(const std::string& from, const std::string& to) {
    std::string s = validText();
    const size_t at = s.find(from);
    if (at == std::string::npos) throw std::logic_error("replaced: no " + from);
    return s.replace(at, from.size(), to);
}

std::vector<Case> catalogue() {
    const std::string c = "check {} ", r = "run {} --quiet --out " + dir + "/out ";
    std::vector<Case> k = {
        // malformed JSON
        {"empty-file", c, " ", 2, "is not valid JSON"},
        {"unclosed-object", c, "{", 2, "is not valid JSON"},
        {"trailing-comma", c, "{\"title\": \"a\",}", 2, "is not valid JSON"},
        {"comment", c, "// a comment\n{}", 2, "is not valid JSON"},
        {"nan-literal", c, replaced("4000000000.0", "NaN"), 2, "is not valid JSON"},
        {"binary-garbage", c, std::string("\x00\x01\xff\xfe{", 5), 2, "is not valid JSON"},
        {"top-level-array", c, "[1, 2]", 2, "(top level): must be an object"},
        {"top-level-null", c, "null", 2, "(top level): must be an object"},
        {"top-level-string", c, "\"beam\"", 2, "(top level): must be an object"},
        {"duplicate-key", c, replaced("{", "{\"plane\":\"strain\","), 2, "\"plane\" appears twice"},
        {"duplicate-nested-key", c, replaced("\"nx\":8", "\"nx\":8,\"nx\":9"), 2, "\"nx\" appears twice"},
        {"deep-nesting-100000-check", c, nested(100000), 2, "nested more than 64 levels"},
        {"deep-nesting-100000-run", r, nested(100000), 2, "nested more than 64 levels"},
        {"deep-nesting-65", c, nested(65), 2, "nested more than 64 levels"},
        {"invalid-utf8-string", c, replaced("\"title\":\"", "\"title\":\"\xc3\x28"), 2, "is not valid JSON"},
        {"overlong-utf8", c, replaced("\"title\":\"", "\"title\":\"\xc0\xaf"), 2, "is not valid JSON"},
        {"number-overflow", c, replaced("4000000000.0", "1e400"), 2, "is not valid JSON"},
        {"directory-as-scene", "check " + dir, "", 2, "is a directory"},
        {"missing-scene", "check " + dir + "/no-such-scene.json", "", 2, "no such file"},
        // wrong types
        {"formulation-number", c, withKey("formulation", "5"), 2, "formulation: must be a string"},
        {"mesh-string", c, withKey("mesh", "\"abc\""), 2, "mesh: must be an object"},
        {"nx-string", c + "--set mesh.nx='\"40\"'", "", 2, "mesh.nx: must be an integer"},
        {"nx-fraction", c + "--set mesh.nx=2.5", "", 2, "mesh.nx: must be an integer"},
        {"E-string", c + "--set material.E='\"4e9\"'", "", 2, "material.E: must be a number"},
        {"bc-type-number", c + "--set boundaries.left.type=1", "", 2, "boundaries.left.type: must be a string"},
        {"probes-object", c + "--set probes={}", "", 2, "probes: must be an array"},
        {"probe-point-short", c + "--set 'probes=[{\"name\":\"a\",\"point\":[1]}]'", "", 2, "probes[0].point: must be an array of two numbers"},
        {"propagate-number", c + "--set solver.propagate=1", "", 2, "solver.propagate: must be true or false"},
        {"time-string", c + "--set time=static", "", 2, "time: must be an object"},
        {"title-array", c + "--set title=[1]", "", 2, "title: must be a string"},
        // out of range and non-finite
        {"E-negative", c + "--set material.E=-4e9", "", 2, "material.E: must be > 0"},
        {"E-huge", c + "--set material.E=1e300", "", 2, "material.E: must be at most 1e15"},
        {"nu-high", c + "--set material.nu=0.7", "", 2, "material.nu: must be in (-1, 0.5]"},
        {"nu-almost-half", c + "--set material.nu=0.4999999999999", "", 2, "material.nu: is within 1e-12 of 0.5"},
        {"rho-zero", c + "--set material.rho=0", "", 2, "material.rho: must be > 0"},
        {"nx-zero", c + "--set mesh.nx=0", "", 2, "mesh.nx: must be in [1, 100000], got 0"},
        {"nx-negative", c + "--set mesh.nx=-5", "", 2, "mesh.nx: must be in [1, 100000], got -5"},
        {"nx-2^64-1", c + "--set mesh.nx=18446744073709551615", "", 2, "got 18446744073709551615"},
        {"max-outer-wraps", c + "--set solver.max_outer=4294967301", "", 2, "solver.max_outer: must be in [1, 100000000]"},
        {"probe-every-wraps", c + "--set output.probe_every=4294967297", "", 2, "output.probe_every: must be in [1, 2000000000]"},
        {"correctors-wraps", c + "--set formulation=velocity-pressure --set pressure_bc=traction-balance --set piso.correctors=4294967298", "", 2,
         "piso.correctors: must be in [1, 100]"},
        {"outer-zero", c + "--set formulation=velocity-pressure --set pressure_bc=traction-balance --set piso.outer=0", "", 2,
         "piso.outer: must be in [1, 100000]"},
        {"residual-limit-zero", c + "--set formulation=velocity-pressure --set pressure_bc=traction-balance --set piso.residual_limit=0", "", 2,
         "piso.residual_limit: must be in (0, 1]"},
        {"too-many-cells", c + "--set mesh.nx=100000 --set mesh.ny=1000", "", 2, "nx*ny must be at most 2e7 cells"},
        {"length-zero", c + "--set mesh.length=0", "", 2, "mesh.length: must be > 0"},
        {"length-tiny", c + "--set mesh.length=1e-20", "", 2, "mesh.length: must be in [1e-9, 1e9] m"},
        {"origin-far", c + "--set mesh.origin=[1e308,0]", "", 2, "mesh.origin: is too far from 0"},
        {"origin-infinite", c, replaced("\"origin\":[0,-2.5]", "\"origin\":[1e400,0]"), 2, "is not valid JSON"},
        {"skew-large", c + "--set mesh.skew=0.5", "", 2, "mesh.skew: must be in [0, 0.1]"},
        {"grading-annulus", c + "--set 'mesh={\"type\":\"annulus\",\"inner_radius\":1,\"thickness\":1,\"nx\":4,\"ny\":4,\"grading\":100}'", "", 2,
         "mesh.grading: the ratio"},
        {"dt-zero", c + "--set time.dt=0", "", 2, "time.dt: must be > 0"},
        {"dt-does-not-fit", c + "--set time.dt=3e-3", "", 2, "time.dt: does not fit"},
        {"end-huge", c + "--set time.end=1e308", "", 2, "time.dt: gives more than 2e9 steps (end / dt = infinity)"},
        {"traction-overflow", c + "--set boundaries.right.traction=[0,1e300]", "", 2, "boundaries.right.traction: is more than 1000 times E"},
        {"pressure-overflow", c + "--set boundaries.right.pressure=-1e300", "", 2, "boundaries.right.pressure: is more than 1000 times E"},
        {"displacement-huge", c + "--set 'boundaries.left.displacement=[1e9,0]'", "", 2, "boundaries.left.displacement: is more than 1000 times"},
        // regions and the spring support
        {"region-selects-nothing", c + "--set 'regions=[{\"name\":\"a\",\"material\":{\"E\":1e9,\"nu\":0.3,\"rho\":1000},\"cells\":{\"box\":[[100,100],[101,101]]}}]'", "", 2,
         "regions[0].cells: selects no cell of the mesh"},
        {"region-two-selections", c + "--set 'regions=[{\"name\":\"a\",\"material\":{\"E\":1e9,\"nu\":0.3,\"rho\":1000},\"cells\":{\"rows\":[0,0],\"columns\":[0,0]}}]'", "", 2,
         "regions[0].cells: must give exactly one of"},
        {"region-rows-out-of-mesh", c + "--set 'regions=[{\"name\":\"a\",\"material\":{\"E\":1e9,\"nu\":0.3,\"rho\":1000},\"cells\":{\"rows\":[0,1000]}}]'", "", 2,
         "regions[0].cells.rows: must satisfy 0 <= from <= to <"},
        {"region-E-negative", c + "--set 'regions=[{\"name\":\"a\",\"material\":{\"E\":-1,\"nu\":0.3,\"rho\":1000},\"cells\":{\"rows\":[0,0]}}]'", "", 2,
         "regions[0].material.E: must be > 0"},
        // fluid regions (issue 20)
        {"fluid-on-traction-side", c + "--set formulation=velocity-pressure --set plane=strain --set pressure_bc=cell-pressure " "--set 'regions=[{\"name\":\"w\",\"fluid\":{\"rho\":1000,\"bulk_modulus\":2.2e9},\"cells\":{\"columns\":[6,7]}}]'", "", 2,
         "boundaries.right.type: \"traction\" is a solid's condition, and this side touches a fluid region"},
        {"fluid-displacement-formulation", c + "--set plane=strain --set 'regions=[{\"name\":\"w\",\"fluid\":{\"rho\":1000,\"bulk_modulus\":2.2e9},\"cells\":{\"columns\":[2,3]}}]'", "", 2,
         "regions[0].fluid: a fluid region needs the \"velocity-pressure\" formulation"},
        {"fluid-solid-key", c + "--set formulation=velocity-pressure --set plane=strain --set pressure_bc=cell-pressure " "--set 'regions=[{\"name\":\"w\",\"fluid\":{\"rho\":1000,\"bulk_modulus\":2.2e9,\"E\":1e9},\"cells\":{\"columns\":[2,3]}}]'", "", 2, "regions[0].fluid.E: is a solid's key"},
        {"traction-balance-two-incompressible", c + "--set formulation=velocity-pressure --set plane=strain --set pressure_bc=traction-balance --set 'boundaries.bottom={\"type\":\"symmetry\"}' --set 'boundaries.top={\"type\":\"symmetry\"}' " "--set 'regions=[{\"name\":\"a\",\"fluid\":{\"rho\":1000,\"bulk_modulus\":\"incompressible\"},\"cells\":{\"columns\":[0,1]}},{\"name\":\"b\",\"fluid\":{\"rho\":800,\"bulk_modulus\":\"incompressible\"},\"cells\":{\"columns\":[2,3]}}]'", "", 2, "between two incompressible media"},
        {"fluid-overlap", c + "--set formulation=velocity-pressure --set plane=strain --set pressure_bc=cell-pressure " "--set 'regions=[{\"name\":\"w\",\"fluid\":{\"rho\":1000,\"bulk_modulus\":2.2e9},\"cells\":{\"columns\":[2,3]}},{\"name\":\"s\",\"material\":{\"E\":1e9,\"nu\":0.3,\"rho\":1000},\"cells\":{\"columns\":[3,4]}}]'", "", 2, "regions[1].cells: overlaps regions[0]"},
        {"convection-inviscid", c + "--set formulation=velocity-pressure --set plane=strain --set pressure_bc=cell-pressure " "--set 'regions=[{\"name\":\"w\",\"fluid\":{\"rho\":1000,\"bulk_modulus\":2.2e9,\"convection\":true},\"cells\":{\"columns\":[2,3]}}]'", "", 2, "regions[0].fluid.convection: needs a viscous fluid"},
        {"convection-scheme-alone", c + "--set formulation=velocity-pressure --set plane=strain --set pressure_bc=cell-pressure " "--set 'regions=[{\"name\":\"w\",\"fluid\":{\"rho\":1000,\"bulk_modulus\":2.2e9,\"viscosity\":1e-3,\"convection_scheme\":\"upwind\"},\"cells\":{\"columns\":[2,3]}}]'", "", 2, "regions[0].fluid.convection_scheme: is the convective term's scheme"},
        {"region-no-medium", c + "--set formulation=velocity-pressure --set plane=strain --set pressure_bc=cell-pressure " "--set 'regions=[{\"name\":\"n\",\"cells\":{\"columns\":[3,4]}}]'", "", 2, "regions[0]: must give exactly one of \"material\""},
        {"pressure-side-on-solid", c + "--set formulation=velocity-pressure --set plane=strain --set pressure_bc=cell-pressure " "--set 'boundaries.right={\"type\":\"pressure\",\"pressure\":1e3}'", "", 2,
         "boundaries.right.type: \"pressure\" is a fluid's condition"},
        {"region-unknown-key", c + "--set 'regions=[{\"name\":\"a\",\"stuff\":1,\"material\":{\"E\":1e9,\"nu\":0.3,\"rho\":1000},\"cells\":{\"rows\":[0,0]}}]'", "", 2,
         "regions[0].stuff: unknown key"},
        {"region-name-twice", c + "--set 'regions=[{\"name\":\"a\",\"material\":{\"E\":1e9,\"nu\":0.3,\"rho\":1000},\"cells\":{\"rows\":[0,0]}},{\"name\":\"a\",\"material\":{\"E\":1e9,\"nu\":0.3,\"rho\":1000},\"cells\":{\"rows\":[1,1]}}]'", "", 2,
         "regions[1].name: \"a\" is used twice"},
        {"region-incompressible-vp", c + "--set formulation=velocity-pressure --set pressure_bc=traction-balance --set plane=strain --set 'regions=[{\"name\":\"a\",\"material\":{\"E\":1e9,\"nu\":0.5,\"rho\":1000},\"cells\":{\"rows\":[0,0]}}]'", "", 2,
         "an incompressible region"},
        {"spring-no-stiffness", c + "--set 'boundaries.right={\"type\":\"spring\"}'", "", 2, "boundaries.right.stiffness: is required"},
        {"spring-negative", c + "--set 'boundaries.right={\"type\":\"spring\",\"stiffness\":-5}'", "", 2, "boundaries.right.stiffness: must be > 0"},
        {"spring-traction-key", c + "--set 'boundaries.right={\"type\":\"spring\",\"stiffness\":5,\"traction\":[0,1]}'", "", 2,
         "boundaries.right.traction: unknown key"},
        // inconsistent keys
        {"static-with-dt", c + "--set 'time={\"scheme\":\"static\",\"dt\":1}'", "", 2, "time.dt: has no meaning for scheme \"static\""},
        {"static-unconstrained", c + "--set 'time={\"scheme\":\"static\"}' --set 'boundaries.left={\"type\":\"traction\"}'", "", 2,
         "a static solve needs a \"fixed\" boundary"},
        {"normal-momentum-incompressible", c + "--set formulation=velocity-pressure --set pressure_bc=normal-momentum --set plane=strain --set material.nu=0.5",
         "", 2, "use \"traction-balance\""},
        {"displacement-incompressible", c + "--set plane=strain --set material.nu=0.5", "", 2, "cannot represent an incompressible solid"},
        {"piso-on-displacement", c + "--set piso.outer=2", "", 2, "piso: belongs to the \"velocity-pressure\" formulation only"},
        {"factorisation-segregated", c + "--set solver.strategy=segregated --set solver.factorisation=band", "", 2,
         "solver.factorisation: needs solver.strategy"},
        {"propagate-static", c + "--set 'time={\"scheme\":\"static\"}' --set solver.propagate=true", "", 2, "solver.propagate: has no meaning"},
        {"propagate-every-1", c + "--set solver.propagate=true", "", 2, "needs output.probe_every >= 2"},
        {"frequency-transient", c + "--set output.fundamental_frequency=true", "", 2, "output.fundamental_frequency: is computed by static runs"},
        {"coupled-limit-not-auto", c + "--set solver.strategy=coupled --set solver.coupled_memory_mb=10", "", 2,
         "solver.coupled_memory_mb: needs solver.strategy = \"auto\""},
        {"tolerance-transient-vp", c + "--set formulation=velocity-pressure --set pressure_bc=traction-balance --set solver.tolerance=1e-8", "", 2,
         "solver.tolerance: a transient velocity-pressure run uses piso.outer"},
        {"strategy-unknown", c + "--set solver.strategy=monolithic", "", 2, "solver.strategy: must be one of \"auto\", \"segregated\", \"coupled\""},
        {"unknown-key", c + "--set colour=red", "", 2, "colour: unknown key"},
        {"unknown-nested-key", c + "--set material.Young=1", "", 2, "material.Young: unknown key"},
        {"missing-material", c, [] { json j = json::parse(validText()); j.erase("material"); return j.dump(); }(), 2, "material: is required"},
        {"missing-nx", c, [] { json j = json::parse(validText()); j["mesh"].erase("nx"); return j.dump(); }(), 2, "mesh.nx: is required"},
        // probes
        {"probe-outside", c + "--set 'probes=[{\"name\":\"far\",\"point\":[100,0]}]'", "", 2, "probes[0].point: (100.0, 0.0) is outside the domain"},
        {"probe-twice", c + "--set 'probes=[{\"name\":\"a\",\"point\":[1,0]},{\"name\":\"a\",\"point\":[2,0]}]'", "", 2, "\"a\" is used twice"},
        {"probe-name-tab", c, replaced("\"name\":\"tip\"", "\"name\":\"ti\\tp\""), 2, "must hold no spaces, control characters"},
        {"probe-name-cr", c, replaced("\"name\":\"tip\"", "\"name\":\"tip\\r\""), 2, "must hold no spaces, control characters"},
        {"probe-name-comma", c, replaced("\"name\":\"tip\"", "\"name\":\"a,b\""), 2, "must hold no spaces, control characters, commas"},
        {"probe-name-long", c, replaced("\"name\":\"tip\"", "\"name\":\"" + std::string(65, 'x') + "\""), 2, "must be 1 to 64 characters"},
        {"probes-too-many", c, [] {
             json j = json::parse(validText());
             j["probes"] = json::array();
             for (int i = 0; i < 10001; ++i) j["probes"].push_back({{"name", "p" + std::to_string(i)}, {"point", {1.0, 0.0}}});
             return j.dump();
         }(), 2, "at most 10000 probes"},
        // huge sizes: refused from the estimate, before any allocation
        {"memory-mesh", c + "--set mesh.nx=4000 --set mesh.ny=5000 --max-memory 1G", "", 2, "more than the limit of 1024 MB"},
        {"memory-mesh-probes", r + "--set mesh.nx=4000 --set mesh.ny=5000 --max-memory 2G", "", 2, "more than the limit of 2048 MB"},
        {"memory-records", c + "--set time.end=2e5 --set time.dt=1e-4 --max-memory 500M", "", 2, "recorded steps"},
        {"memory-propagate", c + "--set mesh.nx=200 --set mesh.ny=50 --set solver.strategy=coupled --set solver.propagate=true "
                                 "--set output.probe_every=10", "", 2, "(--max-memory"},
        // bad --set syntax
        {"set-trailing-dot", c + "--set mesh.=5", "", 2, "--set mesh.=5: empty key"},
        {"set-double-dot", c + "--set mesh..nx=5", "", 2, "empty key"},
        {"set-no-key", c + "--set =5", "", 2, "expected dotted.key=value"},
        {"set-no-equals", c + "--set mesh.nx", "", 2, "expected dotted.key=value"},
        {"set-bad-json", c + "--set 'mesh.nx={'", "", 2, "--set mesh.nx is not valid JSON"},
        {"set-overflow", c + "--set mesh.nx=1e400", "", 2, "--set mesh.nx is not valid JSON"},
        {"set-into-string", c + "--set title.x=1", "", 2, "\"title\" is not an object"},
        {"set-deep", c + "--set title=" + std::string(100, '[') + std::string(100, ']'), "", 2, "nested more than 64 levels"},
        {"set-bad-utf8", c + "--set \"$(printf 'title=\\303\\050')\"", "", 2, "not valid UTF-8"},
        {"set-missing-value", c + "--set", "", 2, "--set needs a value"},
        // bad options
        {"out-takes-option", "run {} --out --quiet", "", 2, "--out needs a value, got the option \"--quiet\""},
        {"out-empty", "run {} --out ''", "", 2, "--out needs a value, got an empty one"},
        {"unknown-option", "run {} --fast", "", 2, "unknown option \"--fast\""},
        {"out-for-check", "check {} --out x", "", 2, "unknown option \"--out\" for check"},
        {"unknown-command", "simulate {}", "", 2, "unknown command \"simulate\""},
        {"no-scene", "run --quiet", "", 2, "run: no scene file given"},
        {"two-scenes", "check {} {}", "", 2, "only one scene file"},
        {"max-memory-word", c + "--max-memory lots", "", 2, "--max-memory: expected a size"},
        {"max-memory-negative", c + "--max-memory -1G", "", 2, "--max-memory: expected a size"},
        {"max-memory-zero", c + "--max-memory 0", "", 2, "--max-memory: expected a size"},
        // probe quantities and field frames
        {"probe-quantity-word", c + "--set 'probes=[{\"name\":\"a\",\"point\":[1,0],\"quantity\":[\"stress\"]}]'", "", 2, "probes[0].quantity: each entry must be one of"},
        {"probe-quantity-empty", c + "--set 'probes=[{\"name\":\"a\",\"point\":[1,0],\"quantity\":[]}]'", "", 2, "probes[0].quantity: must be a non-empty array"},
        {"probe-quantity-twice", c + "--set 'probes=[{\"name\":\"a\",\"point\":[1,0],\"quantity\":[\"p\",\"p\"]}]'", "", 2, "is listed twice"},
        {"probe-velocity-displacement", c + "--set 'probes=[{\"name\":\"a\",\"point\":[1,0],\"quantity\":[\"U\"]}]'", "", 2, "velocity-pressure formulation only"},
        {"fields-every-negative", c + "--set output.fields_every=-1", "", 2, "output.fields_every: must be in [0, 2000000000]"},
        {"fields-every-propagate", c + "--set solver.strategy=coupled --set solver.propagate=true --set output.probe_every=10 --set output.fields_every=15", "", 2, "output.fields_every: must be a multiple of output.probe_every"},
        // load histories, body force, initial state
        {"history-static", c + "--set 'time={\"scheme\":\"static\"}' --set 'boundaries.right.history={\"type\":\"ramp\",\"duration\":1}'", "", 2, "boundaries.right.history: a static solve takes the full load"},
        {"history-wrong-key", c + "--set 'boundaries.right.history={\"type\":\"held\",\"duration\":1}'", "", 2, "boundaries.right.history.duration: does not belong to a \"held\" history"},
        {"history-ramp-no-duration", c + "--set 'boundaries.right.history={\"type\":\"ramp\"}'", "", 2, "boundaries.right.history.duration: is required"},
        {"history-negative-frequency", c + "--set 'boundaries.right.history={\"type\":\"harmonic\",\"frequency\":-3}'", "", 2, "boundaries.right.history.frequency: must be > 0"},
        {"history-on-fixed", c + "--set 'boundaries.left.history={\"type\":\"held\"}'", "", 2, "boundaries.left.history: unknown key"},
        // the command line: repeated options, partial and hexadecimal numbers, extra arguments, array elements
        {"out-twice", "run {} --quiet --out " + dir + "/a --out " + dir + "/b", "", 2, "--out given twice"},
        {"max-memory-twice", c + "--max-memory 1G --max-memory 2G", "", 2, "--max-memory given twice"},
        {"version-extra", "--version --bogus", "", 2, "--version takes no arguments, got \"--bogus\""},
        {"max-memory-hex", c + "--max-memory 0x10G", "", 2, "--max-memory: expected a size such as 4G or 500M, got \"0x10G\""},
        {"max-memory-inf", c + "--max-memory infG", "", 2, "--max-memory: expected a size"},
        {"plot-scale-hex", "plot " + dir + " --scale 0x10", "", 2, "--scale: expected a number >= 0, got \"0x10\""},
        {"plot-scale-partial", "plot " + dir + " --scale 3abc", "", 2, "--scale: expected a number >= 0, got \"3abc\""},
        {"plot-scale-twice", "plot " + dir + " --scale 2 --scale 3", "", 2, "--scale given twice"},
        {"set-element-missing", c + "--set 'probes[3].name=x'", "", 2, "--set probes[3].name=x: \"probes\" has 1 elements (from 0): no element 3"},
        {"set-element-not-array", c + "--set 'mesh[0]=1'", "", 2, "\"mesh\" is not an array"},
        {"set-element-word", c + "--set 'probes[a].name=x'", "", 2, "an array element is key[n]"},
        {"set-element-bad-key", c + "--set 'probes[0].nme=x'", "", 2, "probes[0].nme: unknown key"},
        {"E-denormal", c + "--set material.E=5e-324", "", 2, "material.E: must be at least 1e-3 Pa"},
        // check and run refuse alike: an all-fluid partitioned scene (run refused it, check passed it); a convecting static scene
        {"partitioned-all-fluid", c, R"({   "title": "all fluid partitioned",   "formulation": "velocity-pressure",   "mesh": {"type": "rectangle", "length": 1, "height": 0.1, "nx": 10, "ny": 2},   "material": {"E": 200e9, "nu": 0.3, "rho": 7850},   "regions": [{"name": "water", "fluid": {"rho": 1000, "bulk_modulus": 2.2e9}, "cells": {"box": [[0, 0], [1, 0.1]]}}],   "plane": "strain", "pressure_bc": "cell-pressure",   "boundaries": {"left": {"type": "pressure", "pressure": 1e5}, "right": {"type": "fixed"}, "bottom": {"type": "symmetry"}, "top": {"type": "symmetry"}},   "time": {"scheme": "bdf2", "dt": 1e-6, "end": 1e-5},   "solver": {"strategy": "partitioned"} } )", 2, "solver.strategy: \"partitioned\" couples a fluid and a solid: every cell is fluid"},
        {"partitioned-all-fluid-run", r, R"({   "title": "all fluid partitioned",   "formulation": "velocity-pressure",   "mesh": {"type": "rectangle", "length": 1, "height": 0.1, "nx": 10, "ny": 2},   "material": {"E": 200e9, "nu": 0.3, "rho": 7850},   "regions": [{"name": "water", "fluid": {"rho": 1000, "bulk_modulus": 2.2e9}, "cells": {"box": [[0, 0], [1, 0.1]]}}],   "plane": "strain", "pressure_bc": "cell-pressure",   "boundaries": {"left": {"type": "pressure", "pressure": 1e5}, "right": {"type": "fixed"}, "bottom": {"type": "symmetry"}, "top": {"type": "symmetry"}},   "time": {"scheme": "bdf2", "dt": 1e-6, "end": 1e-5},   "solver": {"strategy": "partitioned"} } )", 2, "every cell is fluid"},
        {"convection-static", "check ../studies/scenes/fsi_suction.json --set 'time={\"scheme\":\"static\"}' --set 'boundaries.bottom={\"type\":\"fixed\"}' --set 'boundaries.top={\"type\":\"fixed\"}'", "", 2, "regions[0].fluid.convection: the convective term rho U.grad(U) acts in transient runs"},
        // a device as a scene: the bytes read are limited, not the size reported (0)
        {"scene-urandom", "check /dev/urandom", "", 2, "scene \"/dev/urandom\": more than 64 MB read (not a regular file"},
        {"scene-zero", "run /dev/zero --quiet --out " + dir + "/out", "", 2, "scene \"/dev/zero\": more than 64 MB read"},
        // histories the steps cannot sample (time.dt 1e-4 s: Nyquist 5 kHz), or whose load would not be finite
        {"history-above-nyquist", c + "--set 'boundaries.right.history={\"type\":\"harmonic\",\"frequency\":1e7}'", "", 2, "boundaries.right.history.frequency: 10000000.0 Hz is above half the sampling rate 1/(2 dt) = 5000.0 Hz"},
        {"history-frequency-1e308", c + "--set 'boundaries.right.history={\"type\":\"harmonic\",\"frequency\":1e308}'", "", 2, "boundaries.right.history.frequency: 1e+308 Hz is above half the sampling rate"},
        {"history-phase-1e308", c + "--set 'boundaries.right.history={\"type\":\"harmonic\",\"frequency\":10,\"phase\":1e308}'", "", 2, "boundaries.right.history.phase: must be in [-360, 360] degrees"},
        {"history-pulse-under-dt", c + "--set 'boundaries.right.history={\"type\":\"pulse\",\"duration\":5e-5}'", "", 2, "boundaries.right.history.duration: a pulse of 5e-05 s spans 0.5 steps"},
        {"history-pulse-denormal", c + "--set 'boundaries.right.history={\"type\":\"pulse\",\"duration\":5e-324}'", "", 2, "boundaries.right.history.duration: a pulse of 5e-324 s"},
        {"history-pulse-few-steps", c + "--set 'boundaries.right.history={\"type\":\"pulse\",\"duration\":5e-4}'", "", 0, "warning: boundaries.right.history.duration: a pulse of 5.0 steps"},
        {"history-harmonic-few-steps", c + "--set 'boundaries.right.history={\"type\":\"harmonic\",\"frequency\":2000}'", "", 0, "warning: boundaries.right.history.frequency: a period of 5.0 steps"},
        {"initial-static-scene", c + "--set 'time={\"scheme\":\"static\"}' --set initial.displacement=static", "", 2, "initial: is the start of a transient run"},
        {"initial-word", c + "--set initial.displacement=deformed", "", 2, "initial.displacement: must be one of \"rest\", \"static\""},
        {"initial-vp", c + "--set formulation=velocity-pressure --set pressure_bc=traction-balance --set initial.velocity=[1,0]", "", 2, "initial.velocity: a start other than rest is implemented for the displacement formulation only"},
        {"body-force-huge", c + "--set 'body_force=[0,-1e12]'", "", 2, "body_force: loads the domain with more than 1000 times E"},
        // unifsi plot
        {"plot-no-run", "plot " + dir + "/no-such-run", "", 2, "holds no finished run"},
        {"plot-no-dir", "plot --field sxx", "", 2, "no run directory given"},
        {"plot-unknown-field", "plot " + dir + " --field sigma", "", 2, "--field sigma: unknown"},
        {"plot-unknown-kind", "plot " + dir + " --kind movie", "", 2, "--kind movie: must be field"},
        {"plot-bad-format", "plot " + dir + " --format jpeg", "", 2, "--format jpeg: must be png or svg"},
        {"plot-negative-scale", "plot " + dir + " --scale -2", "", 2, "--scale: expected a number >= 0, got \"-2\""},
        {"plot-scale-word", "plot " + dir + " --scale big", "", 2, "--scale: expected a number >= 0"},
        {"plot-frames-one", "plot " + dir + " --frames 1", "", 2, "--frames: expected an integer in [2, 10000]"},
        {"plot-unknown-option", "plot " + dir + " --colour red", "", 2, "unknown option \"--colour\" for plot"},
        // the output directory (exit status 3)
        {"out-is-a-file", "run {} --quiet --out " + dir + "/a-file", "", 3, "cannot write the results"},
        {"out-under-proc", "run {} --quiet --out /proc/version/x", "", 3, "cannot create directory"},
    };
    return k;
}

}  // namespace

TEST_CASE("hostile input: every case exits with its status and a message about the input", "[hostile]") {
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/a-file") << "not a directory\n";
    const auto cases = catalogue();
    CHECK(cases.size() >= 60);
    for (const Case& k : cases) {
        INFO("case " << k.name << ": unifsi " << k.args);
        const Outcome o = run(k.args, k.text.empty() ? validText() : k.text, k.name);
        INFO("stderr: " << o.err.substr(0, 600));
        CHECK(o.status == k.status);
        CHECK_THAT(o.err, Contains(k.fragment));
        CHECK(o.err.size() < 2000);  // a message, not the offending value
    }
}

TEST_CASE("a second run into a directory in use is refused with exit status 3", "[hostile][io]") {
    const std::string out = dir + "/busy";
    std::filesystem::create_directories(out);
    const int fd = ::open((out + "/.unifsi.lock").c_str(), O_RDWR | O_CREAT, 0644);
    REQUIRE(fd >= 0);
    REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);  // as a run holding it would
    const Outcome o = run("run {} --quiet --out " + out, validText(), "busy");
    ::close(fd);
    CHECK(o.status == 3);
    CHECK_THAT(o.err, Contains("is in use by another run"));
    // Released, the same run succeeds.
    CHECK(run("run {} --quiet --out " + out, validText(), "busy").status == 0);
    CHECK(std::filesystem::exists(out + "/summary.json"));
}

TEST_CASE("opening a run's directory removes the previous result set and a killed run's temporary files", "[io]") {
    const std::string out = dir + "/old-set";
    std::filesystem::create_directories(out);
    std::filesystem::create_directories(out + "/plots");
    for (const char* f : {"summary.json", "probes.csv", "fields.csv", "cache-key", "probes.csv.tmp12345", "notes.txt",
                          "plots/vonmises.png", "plots/probes.svg", "plots/animation.gif", "plots/probes.png.tmp777", "plots/notes.txt"})
        std::ofstream(out + "/" + f) << "old\n";
    {
        ResultDir d(out);
        // The previous run's pictures too (they would show another scene: issue 39).
        for (const char* f : {"summary.json", "probes.csv", "fields.csv", "cache-key", "probes.csv.tmp12345", "plots/vonmises.png",
                              "plots/probes.svg", "plots/animation.gif", "plots/probes.png.tmp777"})
            CHECK_FALSE(std::filesystem::exists(out + "/" + f));
        CHECK(std::filesystem::exists(out + "/notes.txt"));  // not a result file: left alone
        CHECK(std::filesystem::exists(out + "/plots/notes.txt"));
        CHECK_THROWS_AS(ResultDir(out), IoError);            // held: a second run is refused
        d.write("summary.json", "{}\n");
    }
    ResultDir again(out);  // released when the first closed
    CHECK_FALSE(std::filesystem::exists(out + "/summary.json"));
}

// A torn frame or a collection naming a deleted one is a read error about the
// run (exit 2, the file named), not "cannot write the results" (exit 3).
TEST_CASE("plot: a torn .vts frame or a .pvd naming a deleted one is a read error naming the file", "[io][plot]") {
    const std::string run = dir + "/torn-frames";
    REQUIRE(std::system(("./unifsi run ../studies/scenes/beam20x5.json --set time.end=0.006 --set output.fields_every=20 --quiet --out " +
                         run + " > /dev/null 2>&1").c_str()) == 0);
    const std::string frame = run + "/fields/step_0000000020.vts";
    REQUIRE(std::filesystem::exists(frame));
    std::filesystem::resize_file(frame, std::filesystem::file_size(frame) / 2);
    const std::string err = dir + "/torn-frames.err";
    auto plot = [&](const std::string& args) {
        const int rc = std::system(("./unifsi plot " + run + " " + args + " --quiet > /dev/null 2> " + err).c_str());
        std::ifstream in(err);
        std::stringstream e;
        e << in.rdbuf();
        return std::make_pair(WEXITSTATUS(rc), e.str());
    };
    auto [rc, e] = plot("--kind animation");
    INFO(e);
    CHECK(rc == 2);
    CHECK(e.find("step_0000000020.vts") != std::string::npos);
    CHECK(e.find("cannot write") == std::string::npos);
    std::filesystem::remove(frame);
    auto [rc2, e2] = plot("--kind animation");
    INFO(e2);
    CHECK(rc2 == 2);
    CHECK(e2.find("step_0000000020.vts") != std::string::npos);
}
