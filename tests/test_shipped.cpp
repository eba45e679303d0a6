// Every shipped scene (studies/scenes/*.json), run as shipped, gives what its
// title promises (issue 40): its headline number against its analytic
// reference -- the same references `unifsi run`'s result block prints
// (solver/scene/references.cpp), or the analytic/ function of its case.  The
// transient beams in a quick form: stopped at 0.75 of the Euler-Bernoulli
// period (the suddenly applied load's first and largest swing comes at about
// half the period), their other settings as shipped.  Scenes whose check runs
// elsewhere, as shipped, are named with that test; the waves channel as
// shipped, the waves pipe (2.4e7 cell-steps) with its axial cells and step
// doubled.
#include "beam.hpp"
#include "compliant_channel.hpp"
#include "compliant_pipe.hpp"
#include "lame.hpp"
#include "layered_beam.hpp"
#include "scene/references.hpp"
#include "run/run.hpp"
#include "scene/scene.hpp"
#include "catch.hpp"
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

using namespace unifsi;
namespace an = unifsi::analytic;

namespace {
json shipped(const std::string& name) {
    std::ifstream in("../studies/scenes/" + name);
    REQUIRE(in);
    return json::parse(in);
}
// Each reference of each probe's column, compared with the run: the largest
// relative difference, and how many were compared
struct Compared {
    double worst = 0;
    int count = 0;
};
// (A reference of 0, such as Lame's shear stress, relative to the probe's largest reference.)
Compared compareReferences(const Scene& s, const RunResult& r) {
    Compared c;
    for (size_t k = 0; k < r.probes.size(); ++k) {
        const ProbeSeries& p = r.probes[k];
        std::vector<std::pair<std::string, std::vector<double>>> cols = {{"x", {}}, {"y", {}}};
        for (const auto& v : p.values) cols[0].second.push_back(v.x()), cols[1].second.push_back(v.y());
        for (size_t j = 0; j < p.columns.size(); ++j) cols.push_back({p.columns[j], p.series[j]});
        std::vector<std::pair<Reference, double>> compared;
        double scale = 0;
        for (const auto& [name, series] : cols)
            for (const Reference& ref : references(s, s.probes[k], name)) {
                if (ref.of == Reference::Of::none) continue;
                const double v = comparedValue(ref, series);
                INFO(s.title.substr(0, 60) << ": probe " << p.name << " " << name << " " << ref.label << " " << ref.value << " computed " << v);
                REQUIRE(std::isfinite(v));
                compared.push_back({ref, v});
                scale = std::max(scale, std::abs(ref.value));
            }
        for (const auto& [ref, v] : compared) {
            c.worst = std::max(c.worst, std::abs(v - ref.value) / (ref.value != 0 ? std::abs(ref.value) : scale));
            ++c.count;
        }
    }
    return c;
}
}  // namespace

// Measured differences, and the bounds (about 1.2-1.5 times each):
//   beams, 2 delta (Eq. 19, plane strain) against the first swing's largest
//   deflection: the displacement scenes (Euler, dt 1e-4) 6.8% on the 10 x 5
//   beam (L/h = 2: beyond the beam theory Eq. 19 is), under 2% on 20 x 5 and
//   40 x 5; the velocity-pressure ones with the paper's settings (PISO 2 x 4,
//   the deficit of its Table 2, reports/beam/table2.md) 10.0%, 3.6%, 4.6%
//   (20 x 5 and 40 x 5 displacement: 0.45%, 0.41%); cylinder.json: Lame at the
//   probe (r = 1.0001), 0.29%; fsi_plane_wave.json: the incident peak -3.74% (a
//   single cell's value, which carries the odd-even wave: reports/fsi case 1),
//   fsi_rubber_wave.json 0.67% (the transmitted peak at the first solid cell).
TEST_CASE("every shipped scene with a reference in the result block gives it, as shipped", "[shipped]") {
    const std::map<std::string, double> bound = {
        {"beam10x5.json", 0.085},     {"beam10x5_vp.json", 0.125}, {"beam20x5.json", 0.02}, {"beam20x5_vp.json", 0.05},
        {"beam40x5.json", 0.02},      {"beam40x5_vp.json", 0.06},  {"cylinder.json", 0.02}, {"fsi_plane_wave.json", 0.05},
        {"fsi_rubber_wave.json", 0.01}};
    for (const auto& [name, tol] : bound) {
        json j = shipped(name);
        if (name.rfind("beam", 0) == 0) {  // the quick form: to 0.75 of the period
            const double L = j["mesh"]["length"], h = j["mesh"]["height"], E = j["material"]["E"], rho = j["material"]["rho"];
            const double dt = j["time"]["dt"];
            j["time"]["end"] = dt * std::ceil(0.75 / an::eulerBernoulliFrequency(E, rho, L, h) / dt);
        }
        const Scene s = parseScene(j);
        const RunResult r = runScene(s, false);
        REQUIRE(r.divergence.empty());
        const Compared c = compareReferences(s, r);
        CAPTURE(name, c.worst, c.count);
        CHECK(c.count >= 1);
        CHECK(c.worst < tol);
    }
}

// The shipped scenes the result block has no reference for, checked against
// their analytic/ case as shipped: the layered cantilever's tip and the
// sphere's bore.  fsi_cylinder.json is checked as
// shipped by test_fsi.cpp ("thick wall"), fsi_shear.json and fsi_suction.json
// by its shear and suction tests (their coarsest runs are the shipped ones).
TEST_CASE("the layered cantilever and the sphere as shipped give their analytic answers", "[shipped]") {
    auto run = [](const json& j) {
        const Scene s = parseScene(j);
        RunResult r = runScene(s, false);
        REQUIRE(r.divergence.empty());
        REQUIRE(r.probes.size() == 1);
        return r;
    };
    {
        // The end deflection of the transformed section (analytic/layered_beam.hpp), plane stress
        const json j = shipped("layered_cantilever.json");
        const json& m = j["material"];
        const json& u = j["regions"][0]["material"];
        const double L = j["mesh"]["length"], H = j["mesh"]["height"], F = -j["boundaries"]["right"]["traction"][1].get<double>() * H;
        const double split = j["regions"][0]["cells"]["box"][0][1];
        const std::vector<an::Layer> layers = {{m["E"], m["nu"], m["rho"], split}, {u["E"], u["nu"], u["rho"], H - split}};
        const double delta = an::layeredCantileverDeflection(F, L, layers);
        const RunResult r = run(j);
        const double tip = -r.probes[0].values.back().y();
        CAPTURE(delta, tip, tip / delta - 1);
        CHECK(tip / delta - 1 == Approx(0).margin(0.01));  // measured -0.56% on 320 x 64 (the clamp's 2D stiffening, (h/L)^2)
    }
    {
        // Lame's sphere (analytic/lame.hpp) at the probe's radius
        const json j = shipped("sphere.json");
        const json& m = j["mesh"];
        const an::LameSphere e(m["inner_radius"], m["thickness"], j["boundaries"]["left"]["pressure"], j["material"]["E"], j["material"]["nu"]);
        const RunResult r = run(j);
        const Vec2 x = r.probes[0].point, D = r.probes[0].values.back();
        const double R = x.norm(), uR = D.dot(x) / R;
        CAPTURE(R, uR, e.radialDisplacement(R), uR / e.radialDisplacement(R) - 1);
        CHECK(uR / e.radialDisplacement(R) - 1 == Approx(0).margin(0.02));
    }
}

namespace {
// The time of a probe's largest pressure before tMax, refined by the parabola
// through the three samples around it (as study_waves reads it).
double peakTime(const RunResult& r, const std::string& probe, double tMax) {
    const ProbeSeries* ps = nullptr;
    for (const auto& p : r.probes)
        if (p.name == probe) ps = &p;
    REQUIRE(ps);
    const auto col = std::find(ps->columns.begin(), ps->columns.end(), "p");
    REQUIRE(col != ps->columns.end());
    const std::vector<double>& p = ps->series[col - ps->columns.begin()];
    size_t k = 1;
    for (size_t i = 1; i + 1 < p.size() && r.t[i] <= tMax; ++i)
        if (p[i] > p[k]) k = i;
    const double a = p[k - 1], b = p[k], c = p[k + 1];
    return r.t[k] + 0.5 * (a - c) / (a - 2 * b + c) * (r.t[k + 1] - r.t[k]);
}
// The speed between the probes "<stem>1" and "<stem>2" at z1, z2 along a pipe
// or channel of length L, read before the far end's reflection returns.
double speedBetween(const RunResult& r, const std::string& stem, double z1, double z2, double L, double c0) {
    return (z2 - z1) / (peakTime(r, stem + "2", (2 * L - z2) / c0) - peakTime(r, stem + "1", (2 * L - z1) / c0));
}
}  // namespace

// The two waves scenes' titles promise a speed: the long-wave formula's
// (channel, K_f e/(a M) = 8: a third of the water's) and the thick-wall
// pipe's (D/e = 20, K_f D/(E e) = 8: 3.07 times slower than in a rigid pipe).
// Measured: the channel as shipped -0.51%; the pipe with 10 mm axial cells
// and dt 3.375 us (its quick form) -0.63% (as shipped -0.29%, in 4 times the time).
TEST_CASE("the waves channel as shipped and the waves pipe in a quick form give their long-wave speeds", "[shipped][waves]") {
    {
        const json j = shipped("waves_channel.json");
        const json& m = j["material"];
        const double E = m["E"], nu = m["nu"], M = E * (1 - nu) / ((1 + nu) * (1 - 2 * nu));
        const json& w = j["regions"][0]["fluid"];
        const double a = j["regions"][0]["cells"]["box"][1][1], e = j["mesh"]["height"].get<double>() - a;
        const an::CompliantChannel ex{w["rho"], w["bulk_modulus"], a, e, M};
        REQUIRE(ex.compliance() == Approx(8.0));
        const RunResult r = runScene(parseScene(j), false);
        REQUIRE(r.divergence.empty());
        const double c = speedBetween(r, "x", j["probes"][0]["point"][0], j["probes"][1]["point"][0], j["mesh"]["length"], ex.speed());
        CAPTURE(c, ex.speed(), c / ex.speed() - 1);
        CHECK(c / ex.speed() - 1 == Approx(0).margin(0.01));
    }
    {
        json j = shipped("waves_pipe.json");
        j["mesh"]["ny"] = j["mesh"]["ny"].get<int>() / 2;
        j["time"]["dt"] = 2 * j["time"]["dt"].get<double>();
        const json& m = j["material"];
        const json& w = j["regions"][0]["fluid"];
        const double a = j["regions"][0]["cells"]["box"][1][0], e = j["mesh"]["length"].get<double>() - a;
        const an::CompliantPipe ex{w["rho"], w["bulk_modulus"], a, e, m["E"], m["nu"]};
        REQUIRE(2 * a / e == Approx(20.0));
        REQUIRE(ex.rigidSpeed() / ex.thickSpeed() == Approx(3.07).margin(0.005));
        const RunResult r = runScene(parseScene(j), false);
        REQUIRE(r.divergence.empty());
        const double c = speedBetween(r, "z", j["probes"][0]["point"][1], j["probes"][1]["point"][1], j["mesh"]["height"], ex.thickSpeed());
        CAPTURE(c, ex.thickSpeed(), c / ex.thickSpeed() - 1);
        CHECK(c / ex.thickSpeed() - 1 == Approx(0).margin(0.012));
    }
}
