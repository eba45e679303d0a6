// The block-coupled strategy (solver/strategies/coupled_step.hpp) against the segregated
// one on the same discretisation: with the segregated loops converged far
// below the splitting error of interest, both must give the same answer,
// since the coupled residual is evaluated by the same functions.  The
// tolerances follow from the segregated loops' own stopping tolerance
// (measured differences: 2e-7 relative for the displacement formulation at
// a residual of 1e-10, 1e-9 for the velocity-pressure one at 1e-10).
#include "beam_scene.hpp"
#include "formulations/displacement_solver.hpp"
#include "run/run.hpp"
#include "catch.hpp"
#include <cmath>

using namespace unifsi;
using unifsi::test::beamScene;

namespace {
// Largest difference between two runs' tip histories, relative to the largest tip deflection.
double historyDifference(const json& a, const json& b) {
    RunResult ra = runScene(parseScene(a), false), rb = runScene(parseScene(b), false);
    REQUIRE(ra.t.size() == rb.t.size());
    double diff = 0, scale = 0;
    for (size_t i = 0; i < ra.t.size(); ++i) {
        diff = std::max(diff, (ra.probes[0].values[i] - rb.probes[0].values[i]).norm());
        scale = std::max(scale, ra.probes[0].values[i].norm());
    }
    REQUIRE(scale > 0.01);  // the beam has moved
    return diff / scale;
}
}  // namespace

TEST_CASE("coupled displacement formulation = converged segregated loops", "[coupled]") {
    json seg = beamScene(40, 10, "strain", 0.05);
    seg["solver"] = {{"strategy", "segregated"}, {"tolerance", 1e-11}, {"max_outer", 2000}};
    for (const char* scheme : {"euler", "bdf2"}) {
        seg["time"]["scheme"] = scheme;
        json cpl = seg;
        cpl["solver"] = {{"strategy", "coupled"}};
        double d = historyDifference(seg, cpl);
        INFO(scheme << ": relative difference " << d);
        CHECK(d < 1e-5);
    }
}

TEST_CASE("coupled velocity-pressure formulation = converged PISO loops", "[coupled][vp]") {
    json seg = beamScene(40, 10, "strain", 0.03);
    seg["formulation"] = "velocity-pressure";
    seg["piso"] = {{"outer", 200}, {"tolerance", 1e-10}};
    seg["solver"] = {{"strategy", "segregated"}};
    for (const char* pbc : {"normal-momentum", "traction-balance"})
        for (const char* scheme : {"euler", "bdf2"}) {
            seg["pressure_bc"] = pbc;
            seg["time"]["scheme"] = scheme;
            json cpl = seg;
            cpl.erase("piso");
            cpl["solver"] = {{"strategy", "coupled"}};
            double d = historyDifference(seg, cpl);
            INFO(pbc << ", " << scheme << ": relative difference " << d);
            CHECK(d < 1e-6);
        }
}

TEST_CASE("coupled static solves equal the segregated ones", "[coupled][static]") {
    // The 20x5 beam's static end deflection, 40x10, plane strain: the
    // segregated loop needs ~5000 iterations, the coupled one one solve.
    auto tip = [](json j) {
        RunResult r = runScene(parseScene(j), false);
        return r.probes[0].values.back().y();
    };
    json seg = beamScene(40, 10, "strain", 1.0);
    seg["time"] = {{"scheme", "static"}};
    seg["solver"] = {{"strategy", "segregated"}, {"tolerance", 1e-11}};
    json cpl = seg;
    cpl["solver"] = {{"strategy", "coupled"}};
    const double ds = tip(seg), dc = tip(cpl);
    INFO("segregated " << ds << " coupled " << dc);
    CHECK(dc == Approx(ds).epsilon(1e-6));
    // The velocity-pressure static solve (Anderson-accelerated loops, ~50)
    for (const char* pbc : {"traction-balance", "normal-momentum"}) {
        json vs = seg;
        vs["formulation"] = "velocity-pressure";
        vs["pressure_bc"] = pbc;
        json vc = vs;
        vc["solver"] = {{"strategy", "coupled"}};
        const double dvs = tip(vs), dvc = tip(vc);
        INFO(pbc << ": segregated " << dvs << " coupled " << dvc);
        CHECK(dvc == Approx(dvs).epsilon(1e-6));
    }
}

TEST_CASE("coupled strategy with a load that changes in time", "[coupled][body-force]") {
    // A square, fixed all round, shaken by a uniform body force f = f0 sin(w t):
    // the constant part of the coupled system is re-evaluated every step.
    Elasticity mat{1.0, 0.3, 1.0, Plane::strain};
    Mesh mesh = rectangleMesh(0, 0, 1, 1, 6, 6, 1.0, 0.1);
    auto run = [&](Strategy st) {
        DisplacementBCs bcs;
        for (auto& bc : bcs) bc = fixedBC([](const Vec2&) { return Vec2(0, 0); });
        SolverControls c;
        c.tolerance = 1e-13;
        c.maxOuter = 5000;
        c.strategy = st;
        BodyForce f = [](int, double t) { return Vec2(std::sin(3 * t), 0.5 * std::cos(2 * t)); };
        DisplacementSolver s(mesh, mat, std::move(bcs), TimeScheme{Scheme::bdf2, 0.05}, c, f);
        for (int i = 0; i < 40; ++i) s.advance();
        s.prepareOutput();
        const Vec2 p(0.4, 0.45);
        return s.displacementAt(mesh.findCell(p), p);
    };
    const Vec2 a = run(Strategy::segregated), b = run(Strategy::coupled);
    INFO("segregated " << a.transpose() << " coupled " << b.transpose());
    REQUIRE(a.norm() > 1e-3);
    CHECK((a - b).norm() < 1e-8 * a.norm() + 1e-12);
}

TEST_CASE("propagating the steps between records at once = stepping", "[coupled][propagate]") {
    // The power of the step's affine map is the same discrete solution as
    // stepping; only round-off separates them (measured 1e-12 relative).
    for (const char* form : {"displacement", "velocity-pressure"})
        for (const char* scheme : {"euler", "bdf2"}) {
            json a = beamScene(20, 5, "strain", 0.2);
            a["formulation"] = form;
            if (std::string(form) == "velocity-pressure") a["pressure_bc"] = "normal-momentum";
            a["time"]["scheme"] = scheme;
            a["solver"] = {{"strategy", "coupled"}};
            a["output"] = {{"probe_every", 50}};
            json b = a;
            b["solver"]["propagate"] = true;
            double d = historyDifference(a, b);
            INFO(form << ", " << scheme << ": relative difference " << d);
            CHECK(d < 1e-8);
        }
}

TEST_CASE("the mesh's fundamental frequency equals the one a transient run measures", "[coupled][frequency]") {
    // Inverse iteration on the semi-discrete system (no time-step error) against
    // the up-crossing frequency of a BDF2 run on the same mesh, ~10 periods at
    // omega dt = 2e-3 (BDF2's period error ~ (omega dt)^2/12... < 1e-6): the
    // signal analysis reads the frequency to ~1e-4 on a multi-mode response.
    json st = beamScene(40, 10, "strain", 1.0);
    st["time"] = {{"scheme", "static"}};
    st["solver"] = {{"strategy", "coupled"}};
    st["output"] = {{"fundamental_frequency", true}};
    Scene s = parseScene(st);
    RunResult r = runScene(s, false);
    json tr = beamScene(40, 10, "strain", 3.0);
    tr["time"]["scheme"] = "bdf2";
    tr["solver"] = {{"strategy", "coupled"}};
    tr["output"] = {{"probe_every", 5}};
    Scene ts = parseScene(tr);
    json sum = summaryOf(ts, runScene(ts, false));
    const double measured = sum["probes"]["tip"]["y"]["frequency_hz"].get<double>();
    INFO("eigen " << r.fundamentalFrequency << " Hz, transient " << measured << " Hz");
    CHECK(r.fundamentalFrequency == Approx(measured).epsilon(1e-3));
    CHECK(summaryOf(s, r)["fundamental_frequency_hz"].get<double>() == r.fundamentalFrequency);
}
