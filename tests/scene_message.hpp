// What parseScene says of a scene: "accepted", or its InputError's message
// (the tests of refused keys compare parts of it).
#pragma once
#include "scene/scene.hpp"
#include <string>

inline std::string sceneMessage(const unifsi::json& j) {
    try {
        unifsi::parseScene(j);
    } catch (const unifsi::InputError& e) {
        return e.what();
    }
    return "accepted";
}
