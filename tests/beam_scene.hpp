// The paper's 20x5 beam as the tests' base scene: the project's own
// studies/scenes/beam20x5.json (the tests run in build/), with the mesh, plane
// and end time of each test.
#pragma once
#include "strategies/coupled_step.hpp"
#include "run/run.hpp"
#include "scene/scene.hpp"
#include <fstream>

namespace unifsi::test {

inline json beamScene(int nx, int ny, const std::string& plane, double end) {
    std::ifstream in("../studies/scenes/beam20x5.json");
    if (!in) throw std::runtime_error("tests: cannot read ../studies/scenes/beam20x5.json (run from build/)");
    json j = json::parse(in);
    j["mesh"]["nx"] = nx;
    j["mesh"]["ny"] = ny;
    j["plane"] = plane;
    j["time"]["end"] = end;
    return j;
}

// The tip (20, 0) after every step of a coupled run of the beam with the given
// solver.factorisation (after the static solve, for a static scene), the
// solve it used and its Krylov iterations per solve.
struct CoupledTips {
    std::vector<Vec2> tip;
    std::string used;
    double iterations = 0;
};
inline CoupledTips coupledTipHistory(json scene, const std::string& how) {
    scene["solver"] = {{"strategy", "coupled"}, {"factorisation", how}};
    Scene s = parseScene(scene);
    const Mesh mesh = buildMesh(s.mesh);
    auto form = makeFormulation(s, mesh);
    const int cell = mesh.findCell(Vec2(20, 0));
    CoupledTips r;
    auto record = [&] {
        form->prepareOutput();
        r.tip.push_back(form->displacementAt(cell, Vec2(20, 0)));
    };
    if (s.time.steady) {
        form->solveSteady();
        record();
    }
    for (long k = 0; k < s.time.steps; ++k) {
        form->advance();
        record();
    }
    r.used = form->coupledStep()->factorisation();
    r.iterations = form->coupledStep()->meanIterations();
    return r;
}

}  // namespace unifsi::test
