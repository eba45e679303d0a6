// How the scene-reader fuzzer reads one input, shared by the harness
// (fuzz_scene.cpp, make fuzz) and the corpus replay (tests/test_fuzz_corpus.cpp):
// the input is a scene's JSON text, or, when it starts with '=', a --set
// assignment applied to `base` (the shipped 20x5 beam).  Returns normally
// when the scene is accepted, throws InputError when it is refused; anything
// else is a finding.
#pragma once
#include "scene/scene.hpp"

namespace unifsi::fuzz {

inline void readInput(const std::string& text, const std::string& base) {
    Limits limits;
    limits.maxMemoryBytes = 256.0 * 1048576;  // keeps the probes' mesh small
    if (!text.empty() && text[0] == '=') {
        json j = parseJsonText(base, "base");
        applyOverride(j, text.substr(1));
        parseScene(j, limits);
    } else {
        parseScene(parseJsonText(text, "scene"), limits);
    }
}

}  // namespace unifsi::fuzz
