// libFuzzer harness of the scene reader (make fuzz): each input read as
// fuzz_input.hpp says; a crash, an exception other than InputError, a
// sanitizer report or a hang is a finding.
#include "fuzz_input.hpp"
#include <cstdint>
#include <fstream>
#include <sstream>

namespace {
const std::string& baseScene() {
    static const std::string text = [] {
        std::ifstream in("studies/scenes/beam20x5.json");
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }();
    return text;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        unifsi::fuzz::readInput(std::string(reinterpret_cast<const char*>(data), size), baseScene());
    } catch (const unifsi::InputError&) {
    }
    return 0;
}
