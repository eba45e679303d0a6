// libFuzzer harness of the scene reader (make fuzz).  An input is a scene's
// JSON text; one that starts with '=' is a --set assignment applied to the
// shipped 20x5 beam scene.  Reading it may accept the scene or refuse it with
// an InputError; anything else -- a crash, another exception, a sanitizer
// report, a hang -- is a finding.
#include "scene.hpp"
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
    using namespace unifsi;
    const std::string text(reinterpret_cast<const char*>(data), size);
    Limits limits;
    limits.maxMemoryBytes = 256.0 * 1048576;  // keeps the probes' mesh small
    try {
        if (!text.empty() && text[0] == '=') {
            json j = parseJsonText(baseScene(), "base");
            applyOverride(j, text.substr(1));
            parseScene(j, limits);
        } else {
            parseScene(parseJsonText(text, "scene"), limits);
        }
    } catch (const InputError&) {
    }
    return 0;
}
