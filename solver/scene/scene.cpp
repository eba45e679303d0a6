// Scene reading: the only place that knows the scene keys (with the checks
// between sections, checks.cpp, and the key-by-key reader, reader.hpp).
// solver/scene/keys.md documents each of them.  One reader per section of
// the scene, called in order by parseScene.
#include "scene/scene.hpp"
#include "scene/checks.hpp"
#include "scene/reader.hpp"
#include "scene/stability_map.hpp"
#include "linalg/sparse_direct.hpp"
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sys/stat.h>
#include <unordered_set>

namespace unifsi {

namespace {

// --- one reader per section -------------------------------------------------

void readMesh(Reader& top, Scene& s) {
    Reader m = top.object("mesh");
    s.mesh.type = m.choice("type", {"rectangle", "annulus"}) == "annulus" ? MeshType::annulus : MeshType::rectangle;
    if (s.mesh.type == MeshType::rectangle) {
        s.mesh.origin = m.vec2("origin", Vec2(0, 0));
        s.mesh.length = m.number("length");
        length(m, "length", s.mesh.length);
        s.mesh.height = m.number("height");
        length(m, "height", s.mesh.height);
    } else {  // a quarter annulus: i along the radius, j along the angle
        s.mesh.innerRadius = m.number("inner_radius");
        length(m, "inner_radius", s.mesh.innerRadius);
        s.mesh.thickness = m.number("thickness");
        length(m, "thickness", s.mesh.thickness);
        s.mesh.grading = m.number("grading", 1.0);
        if (!(s.mesh.grading >= 0.05 && s.mesh.grading <= 20))
            m.fail("grading", "the ratio of the outermost to the innermost radial cell must be in [0.05, 20], got " +
                                  show(s.mesh.grading));
    }
    const std::string geometry = m.choice("geometry", {"planar", "axisymmetric"}, "planar");
    s.mesh.geometry = geometry == "planar" ? Geometry::planar : Geometry::axisymmetric;
    if (s.mesh.geometry == Geometry::axisymmetric) {
        if (m.has("depth"))
            m.fail("depth", "has no meaning in axisymmetric geometry (the mesh is revolved a full turn about the axis x = 0): remove it");
        if (s.mesh.type == MeshType::rectangle && s.mesh.origin.x() < 0)
            m.fail("origin", "an axisymmetric mesh lies in the (r, z) plane with x = r >= 0, but origin x = " +
                                 show(s.mesh.origin.x()) + " crosses the axis into r < 0");
    } else {
        s.mesh.depth = m.number("depth", 1.0);
        length(m, "depth", s.mesh.depth);
    }
    s.mesh.nx = static_cast<int>(m.integer("nx", 1, 100000));
    s.mesh.ny = static_cast<int>(m.integer("ny", 1, 100000));
    if (double(s.mesh.nx) * s.mesh.ny > 2e7)
        m.fail("nx", "nx*ny must be at most 2e7 cells (got " + show(double(s.mesh.nx) * s.mesh.ny) + ")");
    s.mesh.skew = m.number("skew", 0.0);
    if (s.mesh.skew < 0 || s.mesh.skew > 0.1)
        m.fail("skew", "must be in [0, 0.1] (larger values fold the cells), got " + show(s.mesh.skew));
    if (s.mesh.type == MeshType::rectangle) {
        // The cells' size must be resolvable beside the coordinates' magnitude.
        const double cell = std::min(s.mesh.length / s.mesh.nx, s.mesh.height / s.mesh.ny);
        const double far = std::max(std::abs(s.mesh.origin.x()) + s.mesh.length, std::abs(s.mesh.origin.y()) + s.mesh.height);
        if (!(cell >= 1e-9 * far))
            m.fail("origin", "is too far from 0 for cells of " + show(cell) + " m (the coordinates would lose the cells' size "
                             "in round-off): keep |origin| below 1e9 times the cell size");
    } else if (s.mesh.thickness / s.mesh.nx < 1e-9 * (s.mesh.innerRadius + s.mesh.thickness)) {
        m.fail("thickness", "is too thin for " + std::to_string(s.mesh.nx) + " cells beside inner_radius (round-off)");
    }
    m.finish();
}

// E, nu, rho of one material (the scene's, or a region's), in the scene's plane.
Elasticity readElasticity(Reader& m, Plane plane, FormulationKind formulation) {
    Elasticity e;
    e.E = m.number("E");
    positive(m, "E", e.E);
    if (e.E > 1e15) m.fail("E", "must be at most 1e15 Pa (got " + show(e.E) + ")");
    if (e.E < 1e-3) m.fail("E", "must be at least 1e-3 Pa, as a fluid's bulk modulus (got " + show(e.E) + ")");
    e.nu = m.number("nu");
    if (!(e.nu > -1.0 && e.nu <= 0.5)) m.fail("nu", "must be in (-1, 0.5] (got " + show(e.nu) + ")");
    if (e.nu < 0.5 && e.nu > 0.5 - 1e-12)
        m.fail("nu", "is within 1e-12 of 0.5: give 0.5 (incompressible) or at most 0.5 - 1e-12 (lambda would lose every digit)");
    e.rho = m.number("rho");
    positive(m, "rho", e.rho);
    if (e.rho < 1e-6 || e.rho > 1e6) m.fail("rho", "must be in [1e-6, 1e6] kg/m^3 (got " + show(e.rho) + ")");
    m.finish();
    e.plane = plane;
    if (formulation == FormulationKind::displacement && plane == Plane::strain && e.nu >= 0.5)
        m.fail("nu", "nu = 0.5 in plane strain makes lambda infinite: the displacement formulation cannot "
                     "represent an incompressible solid (use \"velocity-pressure\")");
    return e;
}

void readMaterial(Reader& top, Scene& s) {
    // Axisymmetric: a body of revolution is three-dimensional, its constants
    // those plane strain uses (lambda, the 3D bulk modulus): no plane to choose.
    if (s.mesh.geometry == Geometry::axisymmetric && top.has("plane"))
        top.fail("plane", "has no meaning with mesh.geometry \"axisymmetric\" (the body of revolution is 3D): remove it");
    const std::string plane = s.mesh.geometry == Geometry::axisymmetric ? "strain" : top.choice("plane", {"strain", "stress"});
    Reader m = top.object("material");
    s.material = readElasticity(m, plane == "strain" ? Plane::strain : Plane::stress, s.formulation);
}

// A fluid region's medium: rho, bulk_modulus (K of Eq. 14), viscosity (eta of Eq. 6).
Fluid readFluid(Reader& m, const Scene& s) {
    for (const char* k : {"E", "nu"})
        if (m.has(k)) m.fail(k, "is a solid's key: a fluid takes rho, bulk_modulus and viscosity");
    if (s.formulation != FormulationKind::velocityPressure)
        m.fail("", "a fluid region needs the \"velocity-pressure\" formulation (its unknowns are U and p)");
    if (s.material.plane != Plane::strain)
        m.fail("", "a fluid region needs \"plane\": \"strain\" (a fluid layer of plane flow; plane stress has no meaning for it)");
    Fluid f;
    f.rho = m.number("rho");
    positive(m, "rho", f.rho);
    if (f.rho < 1e-6 || f.rho > 1e6) m.fail("rho", "must be in [1e-6, 1e6] kg/m^3 (got " + show(f.rho) + ")");
    if (m.has("bulk_modulus") && m.raw("bulk_modulus").is_string()) {
        if (m.string("bulk_modulus") != "incompressible")
            m.fail("bulk_modulus", "must be a number (Pa) or \"incompressible\", got " + show(m.raw("bulk_modulus")));
        f.bulkModulus = std::numeric_limits<double>::infinity();  // psi = 0: div U = 0
    } else {
        f.bulkModulus = m.number("bulk_modulus");
        positive(m, "bulk_modulus", f.bulkModulus);
        if (f.bulkModulus < 1e-3 || f.bulkModulus > 1e15)
            m.fail("bulk_modulus", "must be in [1e-3, 1e15] Pa (got " + show(f.bulkModulus) + "), or \"incompressible\"");
    }
    f.viscosity = m.number("viscosity", 0.0);
    if (!(f.viscosity >= 0 && f.viscosity <= 1e12)) m.fail("viscosity", "must be in [0, 1e12] Pa s (got " + show(f.viscosity) + ")");
    // The convective term rho U.grad(U) (Eq. 2), only where asked: its face
    // value linear (second order, the default) or upwind (first order, bounded).
    if (m.boolean("convection", false)) {
        f.convection = m.choice("convection_scheme", {"linear", "upwind"}, "linear") == "upwind" ? Convection::upwind
                                                                                               : Convection::linear;
        // The face velocities of its inflow faces come from the viscous
        // operator's conditions, and a linear face value needs diffusion to stay
        // bounded: an inviscid flow is not modelled (solver/README.md).
        if (f.viscosity <= 0) m.fail("convection", "needs a viscous fluid (viscosity > 0): the inviscid convective flow is not modelled");
    } else if (m.has("convection_scheme")) {
        m.fail("convection_scheme", "is the convective term's scheme: it needs \"convection\": true");
    }
    m.finish();
    return f;
}

// regions[]: {"name", "material": {E, nu, rho}, "cells": one of {"box": [[x0, y0], [x1, y1]]},
// {"rows": [j0, j1]}, {"columns": [i0, i1]} (mesh indices, inclusive), {"radius": [r0, r1]}}.
void readRegions(Reader& top, Scene& s) {
    std::unordered_set<std::string> names;
    top.objects("regions", "{\"name\", \"material\" or \"fluid\", \"cells\"}", 1000, [&](Reader& r, size_t) {
        RegionSpec reg;
        reg.name = r.string("name");
        if (reg.name.empty() || reg.name.size() > 64) r.fail("name", "must be 1 to 64 characters");
        if (!names.insert(reg.name).second) r.fail("name", show(json(reg.name)) + " is used twice");
        if (r.has("material") == r.has("fluid"))
            r.fail("", "must give exactly one of \"material\" (a solid: {E, nu, rho}) and \"fluid\" ({rho, bulk_modulus, viscosity})");
        if (r.has("fluid")) {
            Reader m = r.object("fluid");
            reg.isFluid = true;
            reg.fluid = readFluid(m, s);
            reg.material = reg.fluid.elastic(Fluid::kShearRegulariser * std::min(reg.fluid.bulkModulus, s.material.mu()));
        } else {
            Reader m = r.object("material");
            reg.material = readElasticity(m, s.material.plane, s.formulation);
            if (s.formulation == FormulationKind::velocityPressure && reg.material.compressibility() == 0)
                m.fail("nu", "an incompressible region (nu = 0.5 in plane strain) is not supported yet: its pressure level "
                             "would be free between interfaces");
        }
        Reader c = r.object("cells");
        int given = 0;
        for (const char* k : {"box", "rows", "columns", "radius"}) given += c.has(k);
        if (given != 1) c.fail("", "must give exactly one of \"box\", \"rows\", \"columns\", \"radius\"");
        using C = RegionSpec::Cells;
        auto pair = [&](const char* k) {
            const json& v = c.raw(k);
            if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
                c.fail(k, "must be an array of two numbers [from, to], got " + show(v));
            c.out()[k] = v;
            return Vec2(v[0].get<double>(), v[1].get<double>());
        };
        if (c.has("box")) {
            reg.cells = C::box;
            const json& v = c.raw("box");
            if (!v.is_array() || v.size() != 2 || !v[0].is_array() || !v[1].is_array() || v[0].size() != 2 ||
                v[1].size() != 2 || !v[0][0].is_number() || !v[0][1].is_number() || !v[1][0].is_number() || !v[1][1].is_number())
                c.fail("box", "must be two corners [[x0, y0], [x1, y1]], got " + show(v));
            c.out()["box"] = v;
            reg.lo = Vec2(v[0][0].get<double>(), v[0][1].get<double>());
            reg.hi = Vec2(v[1][0].get<double>(), v[1][1].get<double>());
            if (!(reg.lo.x() < reg.hi.x() && reg.lo.y() < reg.hi.y()))
                c.fail("box", "the first corner must be below and left of the second");
        } else if (c.has("radius")) {
            reg.cells = C::radius;
            const Vec2 v = pair("radius");
            if (!(v.x() >= 0 && v.x() < v.y())) c.fail("radius", "must be [r0, r1] with 0 <= r0 < r1");
            reg.lo.x() = v.x(), reg.hi.x() = v.y();
        } else {
            const bool rows = c.has("rows");
            const char* k = rows ? "rows" : "columns";
            reg.cells = rows ? C::rows : C::columns;
            const json& v = c.raw(k);
            if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer())
                c.fail(k, "must be two mesh indices [from, to] (inclusive), got " + show(v));
            c.out()[k] = v;
            const long a = v[0].get<long>(), b = v[1].get<long>(), n = rows ? s.mesh.ny : s.mesh.nx;
            if (!(a >= 0 && a <= b && b < n))
                c.fail(k, "must satisfy 0 <= from <= to < " + std::to_string(n) + " (the mesh's " +
                              (rows ? "ny" : "nx") + "), got " + show(v));
            reg.lo.x() = double(a), reg.hi.x() = double(b);
        }
        c.finish();
        s.regions.push_back(reg);
    });
}

// boundaries.<side>.history: how a traction varies in time (displacement_bc.hpp).
void readHistory(Reader& side, LoadHistory& h) {
    Reader r = side.section("history");
    const std::string type = r.choice("type", {"held", "ramp", "removed", "harmonic", "pulse"}, "held");
    using K = LoadHistory::Kind;
    h.kind = type == "ramp"       ? K::ramp
             : type == "removed"  ? K::removed
             : type == "harmonic" ? K::harmonic
             : type == "pulse"    ? K::pulse
                                  : K::held;
    if (h.kind == K::ramp || h.kind == K::pulse) {
        h.duration = r.number("duration");
        positive(r, "duration", h.duration);
    } else if (h.kind == K::removed) {
        h.at = r.number("at");
        if (!(h.at >= 0)) r.fail("at", "must be >= 0 s (got " + show(h.at) + ")");
    } else if (h.kind == K::harmonic) {
        h.frequency = r.number("frequency");
        positive(r, "frequency", h.frequency);
        const double degrees = r.number("phase", 0.0);
        if (!(std::abs(degrees) <= 360)) r.fail("phase", "must be in [-360, 360] degrees (got " + show(degrees) + ")");
        h.phase = degrees * M_PI / 180;  // given in degrees
    }
    for (const char* k : {"duration", "at", "frequency", "phase"})
        if (r.has(k) && !(((h.kind == K::ramp || h.kind == K::pulse) && !std::strcmp(k, "duration")) || (h.kind == K::removed && !std::strcmp(k, "at")) ||
                          (h.kind == K::harmonic && (!std::strcmp(k, "frequency") || !std::strcmp(k, "phase")))))
            r.fail(k, "does not belong to a \"" + type + "\" history");
    r.finish();
}

// body_force and initial: what the loads' histories and the start need.
void readBodyAndStart(Reader& top, Scene& s) {
    s.bodyForce = top.vec2("body_force", Vec2(0, 0));
    if (s.material.rho * s.bodyForce.norm() * s.mesh.extent() > 1e3 * s.material.E)
        top.fail("body_force", "loads the domain with more than 1000 times E: far outside small-strain elasticity");
    if (s.time.steady) {
        if (top.has("initial")) top.fail("initial", "is the start of a transient run: a static scene has none");
        top.markUsed("initial");
        for (int side = 0; side < 4; ++side)
            if (boundaryType(s.boundaries[side].type).moves)
                top.fail(std::string("boundaries.") + sideName(static_cast<Side>(side)) + ".type",
                         "a moving wall (\"" + s.boundaries[side].type + "\") needs a transient time scheme: a static solve has no velocity");
        for (int side = 0; side < 4; ++side)
            if (!s.boundaries[side].history.constant())
                top.fail(std::string("boundaries.") + sideName(static_cast<Side>(side)) + ".history",
                         "a static solve takes the full load: a history needs a transient time scheme");
        return;
    }
    // A history the steps cannot sample means nothing: a frequency above half
    // the sampling rate 1/(2 dt) is another frequency (aliased), a pulse
    // shorter than two steps is seen at most once (or never: its load was
    // exactly 0 on every step).  Refused; fewer than 10 steps a period or a
    // pulse warned of (its shape is not resolved).
    for (int side = 0; side < 4; ++side) {
        const LoadHistory& h = s.boundaries[side].history;
        const std::string key = std::string("boundaries.") + sideName(static_cast<Side>(side)) + ".history.";
        const double dt = s.time.dt;
        if (h.kind == LoadHistory::Kind::harmonic) {
            const double steps = 1.0 / (h.frequency * dt);
            if (!(steps >= 2))
                top.fail(key + "frequency", show(h.frequency) + " Hz is above half the sampling rate 1/(2 dt) = " + show(0.5 / dt) +
                                                " Hz (time.dt " + show(dt) + " s): the steps would see another frequency; lower it or time.dt");
            if (steps < 10)
                s.warnings.push_back(key + "frequency: a period of " + show(steps) + " steps (time.dt " + show(dt) +
                                     " s): the load's shape is not resolved (10 steps a period or more)");
        }
        if (h.kind == LoadHistory::Kind::pulse) {
            const double steps = h.duration / dt;
            if (!(steps >= 2))
                top.fail(key + "duration", "a pulse of " + show(h.duration) + " s spans " + show(steps) + " steps of time.dt " + show(dt) +
                                               " s: sampled at most once (at fewer than 1, never); lengthen it or shorten time.dt");
            if (steps < 10)
                s.warnings.push_back(key + "duration: a pulse of " + show(steps) + " steps (time.dt " + show(dt) +
                                     " s): its shape is not resolved (10 steps or more)");
        }
    }
    Reader i = top.section("initial");
    s.initial.fromStatic = i.choice("displacement", {"rest", "static"}, "rest") == "static";
    s.initial.velocity = i.vec2("velocity", Vec2(0, 0));
    if (s.initial.velocity.norm() > 1e3 * s.mesh.extent() / s.time.dt)
        i.fail("velocity", "moves the body by more than 1000 domain sizes in one step");
    if (!s.initial.atRest() && s.formulation == FormulationKind::velocityPressure)
        i.fail(s.initial.fromStatic ? "displacement" : "velocity",
               "a start other than rest is implemented for the displacement formulation only");
    i.finish();
}

// A side's keys, for its condition's reader (boundary_types.hpp).
class SideKeys : public BoundaryKeys {
public:
    explicit SideKeys(Reader& r) : r_(r) {}
    double number(const std::string& k) override { return r_.number(k); }
    double number(const std::string& k, double fallback) override { return r_.number(k, fallback); }
    Vec2 vec2(const std::string& k, const Vec2& fallback) override { return r_.vec2(k, fallback); }
    void history(LoadHistory& h) override { readHistory(r_, h); }
    [[noreturn]] void fail(const std::string& k, const std::string& why) override { r_.fail(k, why); }

private:
    Reader& r_;
};

void readBoundaries(Reader& top, Scene& s) {
    Reader b = top.object("boundaries");
    std::vector<std::string> names;
    for (const auto& t : boundaryTypes()) names.push_back(t.name);
    for (int side = 0; side < 4; ++side) {
        const char* name = sideName(static_cast<Side>(side));
        Reader p = b.object(name);
        BoundarySpec& bs = s.boundaries[side];
        bs.type = p.choice("type", names);
        SideKeys keys(p);
        // Loads and imposed displacements beyond these are outside small-strain
        // elasticity by orders of magnitude, and their products overflow.
        keys.maxLoad = 1e3 * s.material.E;
        keys.maxDisplacement = 1e3 * s.mesh.extent();
        boundaryType(bs.type).read(keys, bs);
        // The axis condition belongs to the axis, and the axis takes no other
        // (its faces have no area: a load or a wall there means nothing).
        const bool onAxis = s.mesh.axisSide() == static_cast<Side>(side);
        const bool axisCondition = boundaryType(bs.type).axis;
        if (axisCondition && !onAxis)
            p.fail("type", s.mesh.geometry == Geometry::planar
                               ? "\"" + bs.type + "\" needs mesh.geometry \"axisymmetric\""
                               : "\"" + bs.type + "\" is the condition of the axis r = 0, and this side does not lie on it" +
                                     std::string(s.mesh.type == MeshType::rectangle ? " (the axis is the left side when origin x = 0)"
                                                                             : " (the annulus meets the axis at its top side)"));
        if (onAxis && !axisCondition)
            p.fail("type", "this side lies on the axis r = 0: its condition must be \"axis\", got " + show(json(bs.type)));
        p.finish();
    }
    b.finish();
    checkBore(b, s);
}

void readTime(Reader& top, Scene& s) {
    Reader t = top.object("time");
    std::string scheme = t.choice("scheme", {"euler", "bdf2", "static"});
    s.time.steady = scheme == "static";
    if (!s.time.steady) {
        s.time.scheme = scheme == "euler" ? Scheme::euler : Scheme::bdf2;
        s.time.dt = t.number("dt");
        positive(t, "dt", s.time.dt);
        s.time.end = t.number("end");
        positive(t, "end", s.time.end);
        const double n = s.time.end / s.time.dt;
        if (!(n <= 2e9))
            t.fail("dt", "gives more than 2e9 steps (end / dt = " + show(n) + "): a larger dt or a shorter end");
        s.time.steps = std::lround(n);
        if (s.time.steps < 1 || std::abs(n - s.time.steps) > 1e-6 * std::max(1.0, n))
            t.fail("dt", "does not fit: end / dt = " + show(n) + " must be a whole number of steps");
    } else {
        for (const char* k : {"dt", "end"})
            if (t.has(k)) t.fail(k, "has no meaning for scheme \"static\" (remove it)");
    }
    t.finish();
}

// The velocity-pressure formulation's own keys; refused for the other.
void readVelocityPressure(Reader& top, Scene& s) {
    if (s.formulation != FormulationKind::velocityPressure) {
        for (const char* k : {"piso", "pressure_bc", "interface_pressure_bc"})
            if (top.has(k)) top.fail(k, "belongs to the \"velocity-pressure\" formulation only");
        return;
    }
    // A side whose condition gives the traction (traction, pressure, spring:
    // DisplacementBC::givesTraction) needs a pressure closure; asked of the
    // condition itself, not of its name (a spring-only scene got the
    // cell-pressure default silently, issue 41).
    bool anyTraction = false;
    for (const auto& b : s.boundaries) anyTraction = anyTraction || loadsSide(b);
    const PressureBC closures[] = {PressureBC::normalMomentum, PressureBC::tractionBalance, PressureBC::cellPressure};
    std::vector<std::string> names;
    for (PressureBC b : closures) names.push_back(pressureBCName(b));
    if (anyTraction || top.has("pressure_bc")) {
        const std::string pb = top.choice("pressure_bc", names);
        for (PressureBC b : closures)
            if (pb == pressureBCName(b)) s.solver.pressureBC = b;
        // With every pressure condition of Neumann type the level of p is free
        // (pinned in one cell) and the incompressible answer is wrong.
        if (s.solver.pressureBC == PressureBC::normalMomentum && s.material.plane == Plane::strain && s.material.nu >= 0.5)
            top.fail("pressure_bc", "\"normal-momentum\" with nu = 0.5 in plane strain leaves the pressure level "
                                    "undetermined (every pressure condition is then of Neumann type) and its answer is "
                                    "wrong: use \"traction-balance\", or nu < 0.5");
    } else {
        // No traction side: the closure then acts on the material interfaces alone,
        // and the energy-stable one is the default there.
        s.solver.pressureBC = PressureBC::cellPressure;
        top.markUsed("pressure_bc");
    }
    // The interfaces' own choice, where it should differ from the sides' (optional)
    s.solver.interfacePressureBC = s.solver.pressureBC;
    if (top.has("interface_pressure_bc")) {
        const std::string ib = top.choice("interface_pressure_bc", names);
        for (PressureBC b : closures)
            if (ib == pressureBCName(b)) s.solver.interfacePressureBC = b;
    }
    Reader c = top.section("piso");
    s.solver.piso.correctors = static_cast<int>(c.integer("correctors", 1, 100, 2));
    s.solver.piso.outer = static_cast<int>(c.integer("outer", 1, 100000, 4));
    s.solver.piso.tolerance = c.number("tolerance", 0.0);
    if (s.solver.piso.tolerance < 0 || s.solver.piso.tolerance >= 1) c.fail("tolerance", "must be in [0, 1) (0: run every outer loop)");
    s.solver.piso.residualLimit = c.number("residual_limit", 0.1);
    if (!(s.solver.piso.residualLimit > 0 && s.solver.piso.residualLimit <= 1)) c.fail("residual_limit", "must be in (0, 1]");
    c.finish();
}

// Solver controls (numerical, with documented defaults).  The strategy's
// "auto" is resolved later, once the memory is estimated (chooseStrategy).
void readSolver(Reader& top, Scene& s) {
    const bool vp = s.formulation == FormulationKind::velocityPressure;
    Reader c = top.section("solver");
    // The resolved scene holds only the keys that apply, so that it reads
    // back as the same scene (summary.json's "scene" reruns as it is).
    if (vp && !s.time.steady) {
        for (const char* k : {"tolerance", "max_outer"}) {
            if (c.has(k)) c.fail(k, "a transient velocity-pressure run uses piso.outer and piso.tolerance");
            c.markUsed(k);
        }
        s.solver.tolerance = 1e-6;  // unused: the PISO loops have their own controls
        s.solver.maxOuter = 100;
    } else {
        // The static segregated loop converges slowly (bending): its residual
        // must go lower for the same accuracy in displacement.
        s.solver.tolerance = c.number("tolerance", s.time.steady ? 1e-9 : 1e-6);
        if (!(s.solver.tolerance > 0 && s.solver.tolerance < 1)) c.fail("tolerance", "must be in (0, 1), got " + show(s.solver.tolerance));
        s.solver.maxOuter = static_cast<int>(c.integer("max_outer", 1, 100000000, s.time.steady ? 20000 : 100));
    }
    std::string ls = c.choice("linear_solver", {"direct", "cg"}, "direct");
    s.solver.linear = ls == "direct" ? LinearMethod::direct : LinearMethod::cg;
    s.strategyChoice = c.choice("strategy", {"auto", "segregated", "coupled", "partitioned"}, "auto");
    s.solver.strategy = s.strategyChoice == "segregated" ? Strategy::segregated : Strategy::coupled;
    // The conventional partitioned coupling on the coupled step's equations
    // (partitioned_step.hpp): its keys only with it.
    const char* pkeys[] = {"relaxation", "aitken", "partitioned_tolerance", "partitioned_max_iterations"};
    if (s.strategyChoice == "partitioned") {
        PartitionedControls& pc = s.solver.partitioned;
        pc.on = true;
        pc.relaxation = c.number("relaxation", 0.5);
        if (!(pc.relaxation > 0 && pc.relaxation <= 1)) c.fail("relaxation", "must be in (0, 1], got " + show(pc.relaxation));
        pc.aitken = c.boolean("aitken", true);
        pc.tolerance = c.number("partitioned_tolerance", 1e-10);
        if (!(pc.tolerance > 0 && pc.tolerance < 1)) c.fail("partitioned_tolerance", "must be in (0, 1), got " + show(pc.tolerance));
        pc.maxIterations = static_cast<int>(c.integer("partitioned_max_iterations", 1, 100000, 100));
        if (s.formulation != FormulationKind::velocityPressure)
            c.fail("strategy", "\"partitioned\" couples a fluid and a solid: it needs the velocity-pressure formulation");
        if (s.time.steady) c.fail("strategy", "\"partitioned\" iterates within a time step: a static scene has none");
    } else {
        for (const char* k : pkeys) {
            if (c.has(k)) c.fail(k, "needs solver.strategy = \"partitioned\"");
            c.markUsed(k);
        }
    }
    if (s.strategyChoice == "auto") {
        const double mb = c.number("coupled_memory_mb", 2048.0);
        if (!(mb >= 1 && mb <= 1e7)) c.fail("coupled_memory_mb", "must be in [1, 1e7] MB, got " + show(mb));
        s.coupledMemoryLimitBytes = mb * 1048576.0;
    } else if (c.has("coupled_memory_mb")) {
        c.fail("coupled_memory_mb", "needs solver.strategy = \"auto\"");
    } else {
        c.markUsed("coupled_memory_mb");
    }
    if (s.strategyChoice == "segregated") {
        for (const char* k : {"factorisation", "propagate", "krylov_tolerance", "krylov_max_iterations"}) {
            if (c.has(k)) c.fail(k, "needs solver.strategy = \"coupled\" or \"auto\"");
            c.markUsed(k);
        }
    } else {
        std::string fa = c.choice("factorisation", {"auto", "band", "sparse", "mumps", "umfpack", "eigen", "krylov"}, "auto");
        CoupledSolve& cs = s.solver.coupledSolve;
        cs.how = fa == "band" ? Factorisation::band : fa == "sparse" ? Factorisation::sparse
               : fa == "mumps" ? Factorisation::mumps : fa == "umfpack" ? Factorisation::umfpack
               : fa == "eigen" ? Factorisation::eigen : fa == "krylov" ? Factorisation::krylov : Factorisation::automatic;
        if (cs.how == Factorisation::mumps && !directLibraryAvailable(DirectLibrary::mumps))
            c.fail("factorisation", "\"mumps\" needs a build with MUMPS (make MUMPS=1); this one has \"umfpack\" and \"eigen\"");
        cs.krylovTolerance = c.number("krylov_tolerance", 1e-10);
        if (!(cs.krylovTolerance >= 1e-15 && cs.krylovTolerance <= 1e-3))
            c.fail("krylov_tolerance", "must be in [1e-15, 1e-3], got " + show(cs.krylovTolerance));
        cs.krylovMaxIterations = static_cast<int>(c.integer("krylov_max_iterations", 1, 1000000, 2000));
        s.propagate = c.boolean("propagate", false);
        if (s.propagate && s.time.steady) c.fail("propagate", "has no meaning for a static solve");
        if (s.propagate && s.solver.partitioned.on) c.fail("propagate", "takes steps with the coupled step's direct solve, not the partitioned iteration");
        if (s.propagate && cs.iterative())
            c.fail("propagate", "takes steps at once with the step's stored matrices, which the Krylov solve (solver.factorisation "
                                "\"krylov\") does not keep; step directly (propagate false) or use \"sparse\"");
    }
    s.allowUnconverged = c.boolean("allow_unconverged", false);
    s.splittingCheck = c.boolean("splitting_check", true);
    c.finish();
}

// Probe names become CSV column headers: printable, no separators or quotes.
void checkProbeName(Reader& p, const std::string& name) {
    if (name.empty() || name.size() > 64) p.fail("name", "must be 1 to 64 characters long");
    for (unsigned char ch : name)
        if (ch < 0x21 || ch == 0x7F || ch == ',' || ch == '"' || ch == '\'')
            p.fail("name", show(json(name)) + " must hold no spaces, control characters, commas or quotes");
}

// The names and points; whether each point lies in the mesh is checked once
// the mesh exists (locateProbes).
// probes[].quantity: ["D"] (default), and any of "sigma", "p", "U" (the
// velocity, an unknown of the velocity-pressure formulation only).
void readProbeQuantities(Reader& p, const Scene& s, ProbeSpec& ps) {
    if (!p.has("quantity")) {
        p.markUsed("quantity");
        p.out()["quantity"] = json::array({"D"});
        return;
    }
    const json& q = p.raw("quantity");
    if (!q.is_array() || q.empty()) p.fail("quantity", "must be a non-empty array of \"D\", \"sigma\", \"p\", \"U\", got " + show(q));
    std::set<std::string> seen;
    for (const json& v : q) {
        const std::string w = v.is_string() ? v.get<std::string>() : "";
        if (w != "D" && w != "sigma" && w != "p" && w != "U")
            p.fail("quantity", "each entry must be one of \"D\", \"sigma\", \"p\", \"U\", got " + show(v));
        if (!seen.insert(w).second) p.fail("quantity", show(v) + " is listed twice");
        if (w == "U" && s.formulation != FormulationKind::velocityPressure)
            p.fail("quantity", "\"U\" (the velocity) is an unknown of the velocity-pressure formulation only");
        ps.sigma = ps.sigma || w == "sigma";
        ps.p = ps.p || w == "p";
        ps.U = ps.U || w == "U";
    }
    p.out()["quantity"] = q;
}

void readProbes(Reader& top, Scene& s) {
    std::unordered_set<std::string> names;
    top.objects("probes", "{\"name\", \"point\"}", 10000, [&](Reader& p, size_t) {
        ProbeSpec ps{p.string("name"), p.vec2("point")};
        checkProbeName(p, ps.name);
        if (!names.insert(ps.name).second) p.fail("name", show(json(ps.name)) + " is used twice");
        readProbeQuantities(p, s, ps);
        s.probes.push_back(ps);
    });
}

void readOutput(Reader& top, Scene& s) {
    Reader o = top.section("output");
    s.probeEvery = static_cast<int>(o.integer("probe_every", 1, 2000000000, 1));
    s.fieldsEvery = o.integer("fields_every", 0, 2000000000, 0);
    if (s.propagate && s.fieldsEvery % s.probeEvery != 0)
        o.fail("fields_every", "must be a multiple of output.probe_every with solver.propagate (the steps between "
                               "recorded ones are taken at once), got " + std::to_string(s.fieldsEvery));
    s.fundamentalFrequency = o.boolean("fundamental_frequency", false);
    if (s.fundamentalFrequency && !(s.time.steady && s.formulation == FormulationKind::displacement))
        o.fail("fundamental_frequency", "is computed by static runs of the displacement formulation only");
    if (s.propagate && s.probeEvery < 2)
        top.fail("solver.propagate", "takes the steps between recorded ones at once: needs output.probe_every >= 2");
    o.finish();
}

}  // namespace

Scene parseScene(const json& j, const Limits& limits) {
    if (depthOf(j, kMaxDepth) > kMaxDepth)
        throw InputError("scene: nested more than " + std::to_string(kMaxDepth) + " levels deep");
    Scene s;
    s.input = j;
    Reader top(j, "", s.resolved);
    s.title = top.string("title", "");
    if (top.has("description")) top.string("description");
    else top.markUsed("description");
    std::string form = top.choice("formulation", {"displacement", "velocity-pressure"});
    s.formulation = form == "displacement" ? FormulationKind::displacement : FormulationKind::velocityPressure;
    readMesh(top, s);
    readMaterial(top, s);
    readRegions(top, s);
    readBoundaries(top, s);
    readTime(top, s);
    readBodyAndStart(top, s);
    readVelocityPressure(top, s);
    readSolver(top, s);
    readProbes(top, s);
    readOutput(top, s);
    checkConstrained(top, s);
    top.finish();
    chooseStrategy(top, s, limits);
    checkRegions(top, s);
    warnResolution(s);
    locateProbes(top, s);
    for (auto& w : knownGrowth(s)) s.warnings.push_back(std::move(w));
    return s;
}

Scene loadScene(const std::string& path, const std::vector<std::string>& overrides, const Limits& limits) {
    struct stat st{};
    if (::stat(path.c_str(), &st) != 0) throw InputError("cannot read scene file \"" + path + "\" (no such file)");
    if (S_ISDIR(st.st_mode)) throw InputError("scene \"" + path + "\" is a directory, not a JSON file");
    constexpr long kMaxSceneBytes = 64L * 1048576;
    if (st.st_size > kMaxSceneBytes) throw InputError("scene \"" + path + "\" is larger than 64 MB");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot read scene file \"" + path + "\"");
    // The limit on the bytes read, not on the size reported: a device, a pipe
    // or a /proc file reports 0 (/dev/urandom would be read without end).  A
    // named pipe without a writer blocks in the open above: the operating
    // system's behaviour, as for any program reading one.
    std::string text;
    char buf[65536];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        text.append(buf, static_cast<size_t>(in.gcount()));
        if (static_cast<long>(text.size()) > kMaxSceneBytes)
            throw InputError("scene \"" + path + "\": more than 64 MB read (" +
                             std::string(S_ISREG(st.st_mode) ? "a file that grew" : "not a regular file: a device or a pipe") + ")");
        if (!in) break;
    }
    if (in.bad()) throw InputError("cannot read scene file \"" + path + "\"");
    json j = parseJsonText(text, "scene \"" + path + "\"");
    for (const auto& o : overrides) applyOverride(j, o);
    return parseScene(j, limits);
}

bool RegionSpec::contains(const Mesh& m, int cell) const {
    const Vec2& c = m.C[cell];
    switch (cells) {
        case Cells::box: return c.x() >= lo.x() && c.x() <= hi.x() && c.y() >= lo.y() && c.y() <= hi.y();
        case Cells::radius: return c.norm() >= lo.x() && c.norm() <= hi.x();
        case Cells::rows: return cell / m.nx() >= lo.x() && cell / m.nx() <= hi.x();
        case Cells::columns: return cell % m.nx() >= lo.x() && cell % m.nx() <= hi.x();
    }
    return false;
}

Materials buildMaterials(const Scene& s, const Mesh& mesh) {
    Materials m(s.material, mesh.nCells());
    double minSolidMu = s.material.mu();
    for (const auto& r : s.regions)
        if (!r.isFluid) minSolidMu = std::min(minSolidMu, r.material.mu());
    // Regions of one medium share its material: no interface between them
    // (two regions of the same water met at a face closed as an interface,
    // and the channel of reports/waves grew without bound at the corner where
    // that face met the wall's).
    auto same = [](const Elasticity& a, const Elasticity& b) {
        return a.E == b.E && a.nu == b.nu && a.rho == b.rho && a.plane == b.plane;
    };
    for (const auto& r : s.regions) {
        Materials one(s.material, 0);
        if (r.isFluid) one.add(r.fluid, minSolidMu);
        else one.add(r.material);
        int k = -1;
        for (size_t j = 0; j < m.list.size() && k < 0; ++j)
            if (same(m.list[j], one.list[1]) && m.fluid[j] == one.fluid[1] && m.viscosity[j] == one.viscosity[1] &&
                m.convection[j] == one.convection[1])
                k = static_cast<int>(j);
        if (k < 0) {
            if (r.isFluid) m.add(r.fluid, minSolidMu);
            else m.add(r.material);
            k = static_cast<int>(m.list.size()) - 1;
        }
        m.ofRegion.push_back(k);
        for (int i = 0; i < mesh.nCells(); ++i)
            if (r.contains(mesh, i)) m.ofCell[i] = k;
    }
    return m;
}

std::vector<std::string> mediumNames(const Scene& s, const Materials& media) {
    std::vector<std::string> names(media.list.size());
    names[0] = "material (the cells of no region)";
    for (size_t r = s.regions.size(); r-- > 0;)  // the first region of each medium names it
        if (media.ofRegion[r] > 0) names[media.ofRegion[r]] = "regions[" + std::to_string(r) + "] (\"" + s.regions[r].name + "\")";
    return names;
}

std::optional<Side> MeshSpec::axisSide() const {
    if (geometry != Geometry::axisymmetric) return std::nullopt;
    if (type == MeshType::annulus) return Side::top;
    if (origin.x() == 0) return Side::left;
    return std::nullopt;
}

Mesh buildMesh(const MeshSpec& m) {
    if (m.type == MeshType::annulus)
        return annulusMesh(m.innerRadius, m.thickness, m.nx, m.ny, m.depth, m.grading, m.skew, m.geometry);
    return rectangleMesh(m.origin.x(), m.origin.y(), m.length, m.height, m.nx, m.ny, m.depth, m.skew, m.geometry);
}

}  // namespace unifsi
