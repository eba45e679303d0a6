// The fuzzer's corpus (tests/fuzz/corpus, grown by `make fuzz`) replayed
// through the scene reader as the harness reads it: every input is accepted
// or refused with an InputError -- the findings of the fuzzing stay fixed.
#include "fuzz/fuzz_input.hpp"
#include "catch.hpp"
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace unifsi;

TEST_CASE("the fuzz corpus: every input is read or refused with an InputError", "[hostile][fuzz]") {
    std::stringstream base;
    base << std::ifstream("../studies/scenes/beam20x5.json").rdbuf();
    int inputs = 0, accepted = 0;
    for (const auto& e : std::filesystem::directory_iterator("../tests/fuzz/corpus")) {
        std::ifstream in(e.path(), std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        INFO("input " << e.path().filename().string());
        ++inputs;
        try {
            fuzz::readInput(ss.str(), base.str());
            ++accepted;
        } catch (const InputError&) {
        } catch (const std::exception& e) {
            FAIL("not an InputError: " << e.what());
        }
    }
    CHECK(inputs >= 7);    // the seeds at least
    CHECK(accepted >= 4);  // the shipped scenes are valid
}
