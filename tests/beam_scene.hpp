// The paper's 20x5 beam as the tests' base scene: the project's own
// studies/scenes/beam20x5.json (the tests run in build/), with the mesh, plane
// and end time of each test.
#pragma once
#include "scene.hpp"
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

}  // namespace unifsi::test
