// The scene reader's fuzz inputs replayed as the harness reads them (make fuzz
// grows its corpus from these in build-fuzz/corpus, which is not kept):
//  - tests/fuzz/seeds: named valid scenes and --set inputs over every section,
//    with the shipped scenes (studies/scenes): each must be accepted;
//  - tests/fuzz/regressions: one input per distinct outcome the fuzzer found
//    (each refusal message, each accepted key set), named by it: "accepted-*"
//    must be accepted, "refused-*" and "set-refused-*" refused with an
//    InputError.
// Anything else (another exception, a crash) is a finding.
#include "fuzz/fuzz_input.hpp"
#include "catch.hpp"
#include <filesystem>
#include <regex>
#include <set>
#include <fstream>
#include <sstream>

using namespace unifsi;

namespace {

std::string slurpInput(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// "accepted", "refused" (an InputError), or what else was thrown.
std::string outcome(const std::string& input, const std::string& base) {
    try {
        fuzz::readInput(input, base);
        return "accepted";
    } catch (const InputError&) {
        return "refused";
    } catch (const std::exception& e) {
        return std::string("not an InputError: ") + e.what();
    }
}

}  // namespace

TEST_CASE("the fuzz seeds are accepted, the shipped scenes read", "[hostile][fuzz]") {
    const std::string base = slurpInput("../studies/scenes/beam20x5.json");
    int seeds = 0;
    for (const auto& e : std::filesystem::directory_iterator("../tests/fuzz/seeds")) {
        INFO(e.path().string());
        CHECK(outcome(slurpInput(e.path()), base) == "accepted");
        ++seeds;
    }
    CHECK(seeds >= 12);
    // The shipped scenes seed the fuzzer too; under its memory limit (256 MB,
    // fuzz_input.hpp) the largest are refused, cleanly.
    for (const auto& e : std::filesystem::directory_iterator("../studies/scenes")) {
        INFO(e.path().string());
        const std::string o = outcome(slurpInput(e.path()), base);
        CHECK((o == "accepted" || o == "refused"));
    }
}

TEST_CASE("the fuzz regressions: each input's outcome is the one its name records", "[hostile][fuzz]") {
    const std::string base = slurpInput("../studies/scenes/beam20x5.json");
    int accepted = 0, refused = 0;
    for (const auto& e : std::filesystem::directory_iterator("../tests/fuzz/regressions")) {
        const std::string name = e.path().filename().string();
        const std::string expected = name.rfind("accepted-", 0) == 0 ? "accepted" : "refused";
        INFO(name);
        REQUIRE((expected == "accepted" || name.rfind("refused-", 0) == 0 || name.rfind("set-refused-", 0) == 0));
        CHECK(outcome(slurpInput(e.path()), base) == expected);
        ++(expected == "accepted" ? accepted : refused);
    }
    CHECK(accepted >= 5);
    CHECK(refused >= 100);
}

// The dictionary knows every key and choice the scene keys' page lists (a key
// it lacks is one the fuzzer finds only by chance).
TEST_CASE("the fuzz dictionary holds every scene key and choice of solver/scene/keys.md", "[fuzz]") {
    const std::string dict = slurpInput("../tests/fuzz/scene.dict");
    std::istringstream keys(slurpInput("../solver/scene/keys.md"));
    const std::regex row("^\\| `([^`]+)` \\|([^|]*)\\|"), word("[a-z_]+"), choice("`\"([a-z0-9_-]+)\"`");
    int words = 0;
    for (std::string line; std::getline(keys, line);) {
        std::smatch m;
        if (!std::regex_search(line, m, row)) continue;
        std::set<std::string> names;
        const std::string key = m[1], type = m[2];
        for (std::sregex_iterator w(key.begin(), key.end(), word), end; w != end; ++w)
            if (w->str() != "side") names.insert(w->str());  // boundaries.<side>
        for (std::sregex_iterator c(type.begin(), type.end(), choice), end; c != end; ++c) names.insert((*c)[1]);
        for (const std::string& n : names) {
            INFO(line.substr(0, 80) << ": " << n);
            CHECK(dict.find("\"\\\"" + n + "\\\"\"") != std::string::npos);
            ++words;
        }
    }
    CHECK(words > 100);
}
