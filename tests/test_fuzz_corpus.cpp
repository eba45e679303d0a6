// The fuzzer's corpus (tests/fuzz/corpus, grown by `make fuzz`) replayed
// through the scene reader as the harness reads it: every input is accepted
// or refused with an InputError -- the findings of the fuzzing stay fixed.
#include "scene.hpp"
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace unifsi;

TEST_CASE("the fuzz corpus: every input is read or refused with an InputError", "[hostile][fuzz]") {
    std::stringstream base;
    base << std::ifstream("../studies/scenes/beam20x5.json").rdbuf();
    Limits limits;
    limits.maxMemoryBytes = 256.0 * 1048576;
    int inputs = 0, accepted = 0;
    for (const auto& e : std::filesystem::directory_iterator("../tests/fuzz/corpus")) {
        std::ifstream in(e.path(), std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        const std::string text = ss.str();
        INFO("input " << e.path().filename().string());
        ++inputs;
        try {
            if (!text.empty() && text[0] == '=') {
                json j = parseJsonText(base.str(), "base");
                applyOverride(j, text.substr(1));
                parseScene(j, limits);
            } else {
                parseScene(parseJsonText(text, "scene"), limits);
            }
            ++accepted;
        } catch (const InputError&) {
        } catch (const std::exception& e) {
            FAIL("not an InputError: " << e.what());
        }
    }
    CHECK(inputs >= 7);    // the seeds at least
    CHECK(accepted >= 4);  // the shipped scenes are valid
}
