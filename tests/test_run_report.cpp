// What `unifsi run` tells its user at the end (issue 37): each probe's
// final value with its unit, a transient run's largest, and the analytic
// answer where the scene is a case of one, with the difference in percent;
// and a system singular to working precision refused, not answered
// (a cantilever one cell across: before, tip 3e7 m, exit status 0).
#include "beam.hpp"
#include "lame.hpp"
#include "plane_wave.hpp"
#include "scene/references.hpp"
#include "run/run.hpp"
#include "catch.hpp"
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/wait.h>

using namespace unifsi;

namespace {
json loadJson(const std::string& path) {
    std::ifstream in(path);
    REQUIRE(in.good());
    return json::parse(in);
}
std::string slurpFile(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
// The number after `label` in `text` (its first occurrence).
double numberAfter(const std::string& text, const std::string& label) {
    const size_t at = text.find(label);
    REQUIRE(at != std::string::npos);
    return std::stod(text.substr(at + label.size()));
}
}  // namespace

TEST_CASE("unifsi run prints each probe's value beside the cantilever's deflection; --quiet prints nothing", "[run][result]") {
    json j = loadJson("../studies/exercises/first-run/ruler.json");
    std::ofstream("result-ruler.json") << j.dump();
    REQUIRE(std::system("./unifsi run result-ruler.json --out result-ruler > result-ruler.out 2> result-ruler.err") == 0);
    const std::string out = slurpFile("result-ruler.out");
    INFO(out);
    CHECK_THAT(out, Contains("probe tip at (1, 0) m"));
    // The reference, from the analytic module (plane stress, E 200 GPa, nu 0.3,
    // 1 m x 0.05 m, end shear 1e5 Pa), and the computed tip from probes.csv.
    const double delta = analytic::cantileverEndDeflection(1e5, 1.0, 0.05, 200e9, 0.3);
    CHECK(numberAfter(out, "static deflection δ (Eq. 19): ") == Approx(delta).epsilon(1e-4));
    const std::string csv = slurpFile("result-ruler/probes.csv");
    const double tip = std::stod(csv.substr(csv.rfind(',') + 1));
    CHECK(numberAfter(out, "    Dy        ") == Approx(tip).epsilon(1e-4));
    CHECK(numberAfter(out, "(difference ") == Approx(100 * (tip / delta - 1)).margin(0.01));
    REQUIRE(std::system("./unifsi run result-ruler.json --out result-ruler --quiet > result-ruler.out 2> result-ruler.err") == 0);
    CHECK(slurpFile("result-ruler.out").empty());
    CHECK(slurpFile("result-ruler.err").empty());
}

TEST_CASE("the result block: Lame's cylinder statically, a plane pulse's peaks, a suddenly loaded beam's 2 delta", "[run][result]") {
    SECTION("Lame") {
        json j = loadJson("../studies/scenes/cylinder.json");
        j["probes"] = json::parse(R"([{"name": "bore", "point": [0.7071067811865476, 0.7071067811865476], "quantity": ["sigma"]}])");
        const Scene s = parseScene(j);
        const RunResult r = runScene(s, false);
        const std::string b = resultBlock(s, r);
        INFO(b);
        const analytic::LameCylinder l(1.0, 1.0, 1e6, 4e9, 0.3);
        // The hoop stress's line, then its reference's.
        const size_t at = b.find("    stt");
        REQUIRE(at != std::string::npos);
        const std::string stt = b.substr(at);
        CHECK(numberAfter(stt, "Lamé (Eq. 17): ") == Approx(l.sigmaTT(1.0)).epsilon(1e-4));
        const double got = numberAfter(stt, "stt");
        CHECK(numberAfter(stt, "(difference ") == Approx(100 * (got / l.sigmaTT(1.0) - 1)).margin(0.01));
        CHECK(std::abs(got / l.sigmaTT(1.0) - 1) < 0.01);  // 16x32: 0.5 %
    }
    SECTION("a plane pulse on steel") {
        json j = loadJson("../studies/scenes/fsi_plane_wave.json");
        const Scene s = parseScene(j);
        const RunResult r = runScene(s, false);
        const std::string b = resultBlock(s, r);
        INFO(b);
        const analytic::PlaneWaveInterface w{1000, 2.2e9, 200e9, 0.3, 7850};
        CHECK(numberAfter(b, "incident pulse p_i: ") == Approx(1e5));
        CHECK(numberAfter(b, "transmitted -T p_i: ") == Approx(-w.transmission() * 1e5).epsilon(1e-4));
        // The peaks compared are the series' extremes.
        const ProbeSeries& fluid = r.probes[0];
        const auto& p = fluid.series[std::find(fluid.columns.begin(), fluid.columns.end(), "p") - fluid.columns.begin()];
        CHECK(numberAfter(b, "incident pulse p_i: 1e+05 Pa, computed peak ") == Approx(*std::max_element(p.begin(), p.end())).epsilon(1e-4));
        // The incident peak (a single cell's value, with the odd-even wave: 5 mm cells) measured 3.7% low,
        // the transmitted one 0.34%: bounds 5% and 0.5%.
        CHECK(std::abs(numberAfter(b, "p_i: 1e+05 Pa, computed peak ") / 1e5 - 1) < 0.05);
        const std::string t = b.substr(b.find("transmitted -T p_i: "));
        CHECK(std::abs(numberAfter(t, "computed peak ") / (-w.transmission() * 1e5) - 1) < 0.005);
    }
    SECTION("a beam under a load applied at once: 2 delta against its largest deflection; a ramp: none") {
        json j = loadJson("../studies/scenes/beam20x5.json");
        const Scene s = parseScene(j);
        const ProbeSpec& tip = s.probes.at(0);
        const std::vector<Reference> refs = references(s, tip, "y");
        REQUIRE(refs.size() == 2);
        CHECK(refs[0].of == Reference::Of::none);
        CHECK(refs[1].of == Reference::Of::peak);
        CHECK(refs[1].value == Approx(2 * refs[0].value));
        CHECK(comparedValue(refs[1], {0.0, 1.0, 3.0, 2.0}) == 3.0);
        j["boundaries"]["right"]["history"] = {{"type", "ramp"}, {"duration", 0.01}};
        const Scene ramp = parseScene(j);
        const std::vector<Reference> rr = references(ramp, ramp.probes.at(0), "y");
        REQUIRE(rr.size() == 1);
        CHECK(rr[0].of == Reference::Of::none);
    }
}

TEST_CASE("a cantilever one cell across is refused as singular, not answered", "[run][singular]") {
    json j = loadJson("../studies/exercises/first-run/ruler.json");
    j["mesh"]["nx"] = 20;
    j["mesh"]["ny"] = 1;
    std::ofstream("result-ny1.json") << j.dump();
    const int rc = std::system("./unifsi run result-ny1.json --out result-ny1 > result-ny1.out 2> result-ny1.err");
    CHECK(WEXITSTATUS(rc) == 1);
    const std::string err = slurpFile("result-ny1.err");
    INFO(err);
    CHECK_THAT(err, Contains("singular to working precision"));
    CHECK(slurpFile("result-ny1.out").empty());
    // Two cells across bend: answered (the tip 0.26 mm on 20x2, the beam's 0.80 mm
    // within a factor of 4: a coarse mesh's stiffness, not a singular one's 3e7 m).
    j["mesh"]["ny"] = 2;
    const Scene s = parseScene(j);
    const RunResult r = runScene(s, false);
    const double tip = r.probes.at(0).values.back().y();
    CHECK(tip > 0.25 * analytic::cantileverEndDeflection(1e5, 1.0, 0.05, 200e9, 0.3));
    CHECK(tip < 1.5 * analytic::cantileverEndDeflection(1e5, 1.0, 0.05, 200e9, 0.3));
}
