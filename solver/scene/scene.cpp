// Scene reading and validation: the only place that knows the scene keys.
// solver/scene/keys.md documents each of them.  One reader per
// section of the scene (below the Reader class), called in order by parseScene.
#include "scene/scene.hpp"
#include "linalg/sparse_direct.hpp"
#include <cstring>
#include "core/memory.hpp"
#include "scene/resources.hpp"
#include "scene/stability_map.hpp"
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <unordered_set>

namespace unifsi {

namespace {

// A value as a message shows it: at most 80 characters (a scene may hold a
// huge array), invalid UTF-8 replaced.
std::string show(const json& v) {
    std::string s = v.dump(-1, ' ', false, json::error_handler_t::replace);
    return s.size() <= 80 ? s : s.substr(0, 77) + "...";
}
std::string show(double x) {
    if (std::isfinite(x)) return show(json(x));
    return x > 0 ? "infinity" : x < 0 ? "-infinity" : "NaN";  // JSON would print null
}
const json& emptyObject() {
    static const json empty = json::object();
    return empty;
}

// Where a string is not valid UTF-8 (RFC 3629), or npos.
size_t invalidUtf8(const std::string& s) {
    size_t i = 0;
    while (i < s.size()) {
        const unsigned char c = s[i];
        int n = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
        if (n < 0 || (n == 1 && c < 0xC2) || (n == 3 && c > 0xF4)) return i;
        if (n > 0 && i + n >= s.size()) return i;
        unsigned cp = n == 0 ? c : c & (0x3F >> n);
        for (int k = 1; k <= n; ++k) {
            const unsigned char d = s[i + k];
            if ((d >> 6) != 0x2) return i;
            cp = (cp << 6) | (d & 0x3F);
        }
        if ((n == 2 && (cp < 0x800 || (cp >= 0xD800 && cp <= 0xDFFF))) || (n == 3 && (cp < 0x10000 || cp > 0x10FFFF)))
            return i;
        i += n + 1;
    }
    return std::string::npos;
}

// The nesting depth of a JSON value, without recursion (a value built in
// code, not read by parseJsonText, may be arbitrarily deep).
int depthOf(const json& j, int stopAt) {
    std::vector<std::pair<const json*, int>> stack{{&j, 1}};
    int deepest = 0;
    while (!stack.empty()) {
        auto [v, d] = stack.back();
        stack.pop_back();
        deepest = std::max(deepest, d);
        if (deepest > stopAt) return deepest;
        if (v->is_structured())
            for (const auto& c : *v) stack.push_back({&c, d + 1});
    }
    return deepest;
}

// A JSON object being read: every read is recorded so that finish() can
// reject the keys nobody asked for (a misspelt key is an error, never ignored).
class Reader {
public:
    Reader(const json& j, std::string path, json& resolved) : j_(j), path_(std::move(path)), out_(resolved) {
        if (!j.is_object()) fail("", "must be an object, got " + show(j));
        out_ = json::object();
    }
    std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
    [[noreturn]] void fail(const std::string& k, const std::string& why) const {
        std::string where = k.empty() ? (path_.empty() ? "(top level)" : path_) : key(k);
        throw InputError("scene: " + where + ": " + why);
    }
    bool has(const std::string& k) const { return j_.contains(k); }
    const json& raw(const std::string& k) {
        used_.insert(k);
        if (!j_.contains(k)) fail(k, "is required");
        return j_.at(k);
    }
    double number(const std::string& k) {
        const json& v = raw(k);
        if (!v.is_number()) fail(k, "must be a number, got " + show(v));
        double x = v.get<double>();
        if (!std::isfinite(x)) fail(k, "must be finite");
        out_[k] = x;
        return x;
    }
    double number(const std::string& k, double def) {
        if (!has(k)) { used_.insert(k); out_[k] = def; return def; }
        return number(k);
    }
    // An integer in [lo, hi], checked before any conversion (a JSON integer
    // may exceed every C++ type: it must be refused, not wrapped).
    long integer(const std::string& k, long lo, long hi) {
        const json& v = raw(k);
        if (!v.is_number_integer()) fail(k, "must be an integer, got " + show(v));
        const bool inRange = v.is_number_unsigned()
                                 ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(hi) &&
                                       static_cast<std::int64_t>(v.get<std::uint64_t>()) >= lo
                                 : v.get<std::int64_t>() >= lo && v.get<std::int64_t>() <= hi;
        if (!inRange) fail(k, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + show(v));
        long x = static_cast<long>(v.get<std::int64_t>());
        out_[k] = x;
        return x;
    }
    long integer(const std::string& k, long lo, long hi, long def) {
        if (!has(k)) { used_.insert(k); out_[k] = def; return def; }
        return integer(k, lo, hi);
    }
    bool boolean(const std::string& k, bool def) {
        if (!has(k)) { used_.insert(k); out_[k] = def; return def; }
        const json& v = raw(k);
        if (!v.is_boolean()) fail(k, "must be true or false, got " + show(v));
        out_[k] = v;
        return v.get<bool>();
    }
    std::string string(const std::string& k) {
        const json& v = raw(k);
        if (!v.is_string()) fail(k, "must be a string, got " + show(v));
        const std::string& s = v.get_ref<const std::string&>();
        if (invalidUtf8(s) != std::string::npos) fail(k, "is not valid UTF-8 text");
        out_[k] = v;
        return s;
    }
    std::string string(const std::string& k, const std::string& def) {
        if (!has(k)) { used_.insert(k); out_[k] = def; return def; }
        return string(k);
    }
    std::string choice(const std::string& k, const std::vector<std::string>& options) {
        std::string s = string(k);
        for (const auto& o : options)
            if (s == o) return s;
        fail(k, "must be one of " + list(options) + ", got " + show(json(s)));
    }
    std::string choice(const std::string& k, const std::vector<std::string>& options, const std::string& def) {
        if (!has(k)) { used_.insert(k); out_[k] = def; return def; }
        return choice(k, options);
    }
    Vec2 vec2(const std::string& k) {
        const json& v = raw(k);
        if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
            fail(k, "must be an array of two numbers, got " + show(v));
        Vec2 x(v[0].get<double>(), v[1].get<double>());
        if (!x.allFinite()) fail(k, "must be finite");
        out_[k] = {x.x(), x.y()};
        return x;
    }
    Vec2 vec2(const std::string& k, const Vec2& def) {
        if (!has(k)) { used_.insert(k); out_[k] = {def.x(), def.y()}; return def; }
        return vec2(k);
    }
    Reader object(const std::string& k) {
        const json& v = raw(k);
        if (!v.is_object()) fail(k, "must be an object, got " + show(v));
        return Reader(v, key(k), out_[k]);
    }
    // An optional section: an empty one when absent (its defaults are filled).
    Reader section(const std::string& k) {
        if (has(k)) return object(k);
        used_.insert(k);
        return Reader(emptyObject(), key(k), out_[k]);
    }
    void finish() const {
        for (auto it = j_.begin(); it != j_.end(); ++it)
            if (!used_.count(it.key())) fail(it.key(), "unknown key");
    }
    static std::string list(const std::vector<std::string>& o) {
        std::string s;
        for (size_t i = 0; i < o.size(); ++i) s += (i ? ", \"" : "\"") + o[i] + "\"";
        return s;
    }
    json& out() { return out_; }
    void markUsed(const std::string& k) { used_.insert(k); }
    // An optional array of at most `most` objects (empty when absent): each
    // item read by each(reader, index), then checked for unknown keys.
    template <class Each>
    void objects(const std::string& k, const std::string& what, size_t most, Each each) {
        out_[k] = json::array();
        if (!has(k)) return markUsed(k);
        const json& list = raw(k);
        if (!list.is_array()) fail(k, "must be an array of " + what + " objects");
        if (list.size() > most) fail(k, "at most " + std::to_string(most) + " " + k + " (got " + std::to_string(list.size()) + ")");
        for (size_t i = 0; i < list.size(); ++i) {
            json one;
            Reader r(list[i], key(k) + "[" + std::to_string(i) + "]", one);
            each(r, i);
            r.finish();
            out_[k].push_back(one);
        }
    }

private:
    const json& j_;
    std::string path_;
    json& out_;
    std::set<std::string> used_;
};

void positive(Reader& r, const std::string& k, double x) {
    if (!(x > 0)) r.fail(k, "must be > 0 (got " + show(x) + ")");
}
// A length in metres: the geometry is computed in double precision, and a
// value outside [1e-9, 1e9] m loses the cells' size in round-off or overflows
// their areas.
void length(Reader& r, const std::string& k, double x) {
    positive(r, k, x);
    if (x < 1e-9 || x > 1e9) r.fail(k, "must be in [1e-9, 1e9] m (got " + show(x) + ")");
}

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

// Axisymmetric: a rectangle's left side off the axis is a bore, where a load's
// hoop strain u_r/r varies as 1/r.  Cells wide against the bore's radius do not
// resolve it (measured, a thick cylinder with a bore of r = 0.01 m, 1 m of wall,
// pressure inside: u_r of the wrong sign on 16 cells across, 37% off on 64, 6.9% on
// 160, 1.8% on 320): refused below half a cell, warned below four.
void checkBore(Reader& b, Scene& s) {
    if (s.mesh.geometry != Geometry::axisymmetric || s.mesh.type != MeshType::rectangle || s.mesh.origin.x() <= 0) return;
    const std::string& type = s.boundaries[static_cast<int>(Side::left)].type;
    if (!loadsSide(s.boundaries[static_cast<int>(Side::left)])) return;
    const double r = s.mesh.origin.x(), cell = s.mesh.length / s.mesh.nx;
    const std::string what = "the bore at r = " + show(r) + " m is loaded (boundaries.left \"" + type + "\") and the cells beside it are " +
                             show(cell) + " m wide: its hoop strain u_r/r (varying as 1/r) is not resolved";
    if (r < 0.5 * cell) b.fail("left", what + " (a bore of r = 0.01 m on 16 cells of 0.0625 m gave u_r of the wrong sign): "
                                       "give mesh.nx at least " + std::to_string(static_cast<long>(std::ceil(8 * s.mesh.length / r))) +
                                       " (cells of r/8)");
    if (r < 4 * cell)
        s.warnings.push_back("boundaries.left: " + what + " well (measured: 37% off with cells 1.6 r wide, 1.8% with r/3): "
                             "refine mesh.nx to cells of r/8 or smaller");
}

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

// Without inertia, rigid-body motion must be prevented.
void checkConstrained(Reader& top, const Scene& s) {
    if (!s.time.steady) return;
    // A fixed side does it; so do symmetry planes that are not parallel:
    // one vertical and one horizontal side of a rectangle, the two straight
    // edges (bottom, top) of an annulus quarter.
    bool anyFixed = false;
    auto sym = [&](Side side) { return boundaryType(s.boundaries[static_cast<int>(side)].type).constraint == Constraint::symmetry; };
    for (const auto& b : s.boundaries) anyFixed = anyFixed || boundaryType(b.type).holdsBody;
    bool planes = s.mesh.type == MeshType::annulus ? sym(Side::bottom) && sym(Side::top)
                                            : (sym(Side::left) || sym(Side::right)) && (sym(Side::bottom) || sym(Side::top));
    // Axisymmetric: the hoop strain holds the radial motion; only the axial
    // translation is free, held by a symmetry plane z = const (the
    // rectangle's bottom or top, the annulus's bottom).
    if (s.mesh.geometry == Geometry::axisymmetric)
        planes = s.mesh.type == MeshType::annulus ? sym(Side::bottom) : sym(Side::bottom) || sym(Side::top);
    if (!anyFixed && !planes)
        top.fail("boundaries", "a static solve needs a \"fixed\" boundary, or symmetry on two sides that are not parallel, or a \"spring\" support "
                               "(rigid-body motion is otherwise free)");
}

std::string megabytes(double bytes) {
    std::ostringstream o;
    const double mb = bytes / 1048576.0;
    o.setf(std::ios::fixed);
    o.precision(mb < 10 ? 1 : 0);
    o << mb << " MB";
    return o.str();
}

// solver.strategy "auto": the block-coupled solve (the converged equations of
// each step) wherever its memory estimate fits under solver.coupled_memory_mb
// and the run's limit, the segregated loops above.  Then the run's own
// estimate against the limit, before anything is allocated.
void chooseStrategy(Reader& top, Scene& s, const Limits& limits) {
    s.maxMemoryBytes = limits.maxMemoryBytes > 0 ? limits.maxMemoryBytes : defaultMemoryLimitBytes();
    if (s.strategyChoice == "auto") {
        // The solver's own memory against solver.coupled_memory_mb; the whole
        // run's (with its recorded series) against --max-memory.
        // A factor first; with solver.factorisation "auto", the Krylov solve
        // (no factor) where the factor would not fit; the loops last.
        double solver = estimateMemoryBytes(s, Strategy::coupled, false);
        double total = estimateMemoryBytes(s, Strategy::coupled, true);
        bool fits = solver <= s.coupledMemoryLimitBytes, runFits = total <= s.maxMemoryBytes;
        const double factorNeed = solver;
        std::string krylovNote;
        if (!(fits && runFits) && s.solver.coupledSolve.how == Factorisation::automatic && !s.propagate) {
            const double ks = estimateMemoryBytes(s, Strategy::coupled, false, true), kt = estimateMemoryBytes(s, Strategy::coupled, true, true);
            if (ks <= s.coupledMemoryLimitBytes && kt <= s.maxMemoryBytes) {
                krylovNote = " with a factor; " + megabytes(ks) + " with the Krylov solve (solver.factorisation \"krylov\"), which it takes";
                s.solver.coupledSolve.how = Factorisation::krylov;
                solver = ks;
                total = kt;
                fits = runFits = true;
            }
        }
        s.solver.strategy = fits && runFits ? Strategy::coupled : Strategy::segregated;
        s.strategyReason = std::string(s.solver.strategy == Strategy::coupled ? "coupled" : "segregated") +
                           ": the coupled solve needs about " +
                           megabytes(factorNeed) + krylovNote + (fits ? ", within " : ", over ") + megabytes(s.coupledMemoryLimitBytes) +
                           " (solver.coupled_memory_mb)" +
                           (runFits ? "" : ", and the run with it " + megabytes(total) + ", over " +
                                               megabytes(s.maxMemoryBytes) + " (--max-memory)");
        if (s.solver.strategy == Strategy::segregated && s.propagate)
            top.fail("solver.propagate", "needs the coupled strategy, and \"auto\" chose the segregated loops (" + s.strategyReason + ")");
        // Controls of the loops that the coupled solve does not have: say so
        // rather than ignore them silently.
        std::vector<std::string> loops;
        if (s.solver.strategy == Strategy::coupled) {
            if (s.input.contains("piso")) loops.push_back("piso");
            if (s.input.contains("solver"))
                for (const char* k : {"tolerance", "max_outer", "linear_solver"})
                    if (s.input["solver"].contains(k)) loops.push_back(std::string("solver.") + k);
        }
        if (!loops.empty()) {
            std::string keys;
            for (const auto& k : loops) keys += (keys.empty() ? "" : ", ") + k;
            s.warnings.push_back(keys + " set, but solver.strategy \"auto\" chose the coupled solve, which has no outer "
                                 "loops: they have no effect (set solver.strategy \"segregated\" for the loops)");
        }
    }
    s.memoryEstimateBytes = estimateMemoryBytes(s, s.solver.strategy);
    if (s.memoryEstimateBytes > s.maxMemoryBytes)
        top.fail("mesh", "this run needs about " + megabytes(s.memoryEstimateBytes) + " (" +
                             (s.solver.strategy == Strategy::coupled ? "coupled" : "segregated") + " strategy, " +
                             std::to_string(long(s.mesh.nx) * s.mesh.ny) + " cells" +
                             (s.time.steady ? "" : ", " + std::to_string(s.time.steps / s.probeEvery + 1) + " recorded steps") +
                             "), more than the limit of " + megabytes(s.maxMemoryBytes) +
                             " (--max-memory; default half of this machine's memory): fewer cells, fewer recorded steps"
                             " (output.probe_every), or a larger --max-memory");
}

[[noreturn]] void refusePressureOnSolid(Reader& top, int side) {
    top.fail(std::string("boundaries.") + sideName(static_cast<Side>(side)) + ".type",
             "\"pressure\" is a fluid's condition, and this side touches no fluid: give the solid's \"traction\" with its "
             "\"pressure\" key (or put the side's cells in a fluid region)");
}

// Convective fluids: one face scheme for the grid (fvm::div takes one), and a
// warning where the regularising shear modulus mu (fluid.hpp) would matter: it
// acts on the displacement, which a mean flow makes grow as the integral of U,
// so that by the end of the run its stress is about mu t_end / eta of the
// viscous stress.
void checkConvection(Scene& s, const Materials& media) {
    Convection first = Convection::none;
    for (size_t r = 0; r < s.regions.size(); ++r) {
        const RegionSpec& reg = s.regions[r];
        if (!reg.isFluid || reg.fluid.convection == Convection::none) continue;
        if (first != Convection::none && reg.fluid.convection != first)
            throw InputError("regions[" + std::to_string(r) + "].fluid.convection_scheme: all convective fluids of a "
                             "scene take one scheme (another region asks for the other)");
        first = reg.fluid.convection;
        // As a load history is: the static solve has no velocity to convect.
        if (s.time.steady)
            throw InputError("regions[" + std::to_string(r) + "].fluid.convection: the convective term rho U.grad(U) acts in "
                             "transient runs: a static solve has no velocity (drop it, or give a transient time scheme)");
        const double mu = media.list[media.ofRegion[r]].mu(), ratio = mu * s.time.end / reg.fluid.viscosity;
        const std::string what = "a mean flow makes the fluid's displacement grow, and its regularising shear modulus " +
                                 show(mu) + " Pa (solver/README.md, \"Convection\") then adds a stress of about " +
                                 show(ratio) + " times the viscous one by t = " + show(s.time.end) + " s";
        // Above 1% the flow it gives is wrong (measured: 23 times, the suction profile 68% off)
        if (ratio > 1e-2)
            throw InputError("regions[" + std::to_string(r) + "].fluid.convection: " + what +
                             ": the answer would be wrong; give the scene's solids a smaller modulus or shorten the run");
        if (ratio > 1e-3) s.warnings.push_back("regions[" + std::to_string(r) + "].fluid: " + what);
    }
}

// Fluid regions: no cell claimed by a fluid and another region (which medium
// it holds would hang on the order of the list), and each side's condition one
// that the media it touches take: a fluid boundary is a wall ("fixed", no
// slip), a slip wall ("symmetry") or a given pressure ("pressure"); "pressure"
// is a fluid's condition only (a solid's is "traction" with its "pressure" key).
void checkFluids(Reader& top, Scene& s, const Mesh& mesh) {
    bool anyFluid = false;
    for (const auto& r : s.regions) anyFluid = anyFluid || r.isFluid;
    if (!anyFluid) return;
    for (int i = 0; i < mesh.nCells(); ++i) {
        int first = -1;
        for (size_t r = 0; r < s.regions.size(); ++r) {
            if (!s.regions[r].contains(mesh, i)) continue;
            if (first >= 0 && (s.regions[first].isFluid || s.regions[r].isFluid))
                top.fail("regions[" + std::to_string(r) + "].cells",
                         "overlaps regions[" + std::to_string(first) + "] (\"" + s.regions[first].name +
                             "\") at the cell centred at (" + show(mesh.C[i].x()) + ", " + show(mesh.C[i].y()) +
                             "): regions with a fluid must not overlap");
            first = static_cast<int>(r);
        }
    }
    const Materials media = buildMaterials(s, mesh);
    std::array<bool, 4> touchesFluid{};
    for (int f = mesh.nInternalFaces(); f < mesh.nFaces(); ++f) {
        const int side = static_cast<int>(mesh.sideOfFace(f));
        const std::string& type = s.boundaries[side].type;
        const bool fluid = media.isFluid(mesh.owner[f]);
        touchesFluid[side] = touchesFluid[side] || fluid;
        const std::string key = std::string("boundaries.") + sideName(static_cast<Side>(side)) + ".type";
        if (fluid && boundaryType(type).medium == SideMedium::solid)
            top.fail(key, "\"" + type + "\" is a solid's condition, and this side touches a fluid region: a fluid "
                          "boundary is \"fixed\" (a no-slip wall), \"symmetry\" (a slip wall) or \"pressure\"");
    }
    // A "pressure" side is a fluid's (an inlet, an outlet); where it also
    // crosses a solid (a conduit's end), the solid's faces take the same
    // traction -p n (the reservoir's pressure on the wall's end too).
    for (int side = 0; side < 4; ++side)
        if (boundaryType(s.boundaries[side].type).medium == SideMedium::fluid && !touchesFluid[side])
            refusePressureOnSolid(top, side);
    checkConvection(s, media);
    if (s.formulation != FormulationKind::velocityPressure || s.solver.interfacePressureBC == PressureBC::cellPressure) return;
    for (int f = 0; f < mesh.nInternalFaces(); ++f) {
        const int P = mesh.owner[f], N = mesh.neighbour[f];
        if (media.ofCell[P] == media.ofCell[N]) continue;
        // Traction balance gives each side of an interface its face pressure from
        // that side's compressibility: with none on either side both are free.
        if (s.solver.interfacePressureBC == PressureBC::tractionBalance && media.cell(P).compressibility() == 0 &&
            media.cell(N).compressibility() == 0)
            top.fail(top.has("interface_pressure_bc") ? "interface_pressure_bc" : "pressure_bc",
                     "\"traction-balance\" at an interface between two incompressible media leaves "
                                    "its face pressures undetermined (use \"cell-pressure\")");
        // Two fluids meeting with traction balance: the channel of reports/waves
        // with its inlet as a second water region grew without bound where that
        // interface met the wall's (to 2e12 Pa by t = 1.4 ms); cell-pressure
        // and normal-momentum held.
        if (s.solver.interfacePressureBC == PressureBC::tractionBalance && media.isFluid(P) && media.isFluid(N) &&
            !s.time.steady) {
            s.warnings.push_back("interface pressure condition \"traction-balance\" between two fluid regions: measured "
                                 "growing without bound where such an interface meets a solid (solver/README.md); use "
                                 "interface_pressure_bc \"cell-pressure\" or one region for one fluid");
            return;
        }
        // The static loop lags the interface's pressure correction; a fluid cell,
        // held there by its regularising shear modulus alone, can answer it with
        // a gain of about K/mu (solver/README.md): measured on the Lame cylinder
        // with its gas (reports/fsi/README.md), while the water column converges.
        if (s.time.steady && s.solver.strategy == Strategy::segregated && (media.isFluid(P) || media.isFluid(N))) {
            s.warnings.push_back("interface pressure condition \"" + std::string(pressureBCName(s.solver.interfacePressureBC)) +
                                 "\" at a fluid-solid interface under the segregated static loop: on the Lame cylinder "
                                 "with its gas (reports/fsi/README.md) the loop diverged or did not converge for every "
                                 "wall thickness; use solver.strategy \"coupled\" or pressure_bc \"cell-pressure\"");
            return;
        }
    }
}

// Each region must select a cell (a box or a radius range that misses the mesh is a mistake).
void checkRegions(Reader& top, Scene& s) {
    bool anyFluid = false;
    for (const auto& r : s.regions) anyFluid = anyFluid || r.isFluid;
    if (!anyFluid && s.solver.partitioned.on)
        top.fail("solver.strategy", "\"partitioned\" couples a fluid and a solid: the scene has no fluid region");
    if (s.regions.empty()) {  // all solid: "pressure" is a fluid's condition
        for (int side = 0; side < 4; ++side)
            if (boundaryType(s.boundaries[side].type).medium == SideMedium::fluid) refusePressureOnSolid(top, side);
        return;
    }
    const Mesh mesh = buildMesh(s.mesh);
    for (size_t r = 0; r < s.regions.size(); ++r) {
        bool any = false;
        for (int i = 0; i < mesh.nCells() && !any; ++i) any = s.regions[r].contains(mesh, i);
        if (!any) top.fail("regions[" + std::to_string(r) + "].cells", "selects no cell of the mesh (a cell belongs to a "
                                                                        "region when its centre does)");
    }
    if (s.solver.partitioned.on) {  // the same refusal as the partitioned step's, before the run (check's too)
        bool anySolid = false;
        for (int i = 0; i < mesh.nCells() && !anySolid; ++i) {
            bool fluid = false;  // a later region overrides an earlier one
            for (const auto& r : s.regions)
                if (r.contains(mesh, i)) fluid = r.isFluid;
            anySolid = !fluid;
        }
        if (!anySolid)
            top.fail("solver.strategy", "\"partitioned\" couples a fluid and a solid: every cell is fluid (no solid cell)");
    }
    checkFluids(top, s, mesh);
}

// The resolution of a load's wave (issue 40): a pulse of duration tau (or a
// harmonic of period tau) travels in each medium as a wave c tau long, which
// the cells of h resolve by N = c tau / h, and the steps by S = tau / dt.
// Measured on plane pulses through two media (reports/fsi/pairs_space.md and
// pairs_time.md, studies/fsi_pairs.hpp): the peak's propagation error over 2
// pulse lengths of path falls to 1% at N = 25.7 cells (the slower medium a
// solid; 17 for a fluid; either time scheme, with the steps resolved) and at
// S = 28 steps with BDF2 (26.6 and 27.2), 1000 with Euler (929 and 998; with
// the cells resolved).  Warned
// below, per region at its own dilatational (or sound) speed and its largest
// cell along the loaded side's normal (the plane wave the load launches);
// velocity-pressure scenes, where it was measured.  A mode slower than every
// medium (the compliant channel's, reports/waves) is not seen.
constexpr double kCellsPerPulse = 26, kStepsPerPulseBdf2 = 28, kStepsPerPulseEuler = 1000;
}  // namespace

ResolutionThresholds resolutionThresholds() { return {kCellsPerPulse, kStepsPerPulseBdf2, kStepsPerPulseEuler}; }

namespace {

void warnResolution(Scene& s) {
    if (s.formulation != FormulationKind::velocityPressure || s.time.steady) return;
    std::string load;
    double tau = std::numeric_limits<double>::infinity();
    bool alongI = true;  // the loaded side's normal: along the i lines (left, right) or the j lines
    for (int side = 0; side < 4; ++side) {
        const LoadHistory& h = s.boundaries[side].history;
        const std::string key = std::string("boundaries.") + sideName(static_cast<Side>(side)) + ".history.";
        const double t = h.kind == LoadHistory::Kind::pulse ? h.duration : h.kind == LoadHistory::Kind::harmonic ? 1.0 / h.frequency : tau;
        if (t < tau) {
            tau = t, load = h.kind == LoadHistory::Kind::pulse ? key + "duration" : key + "frequency";
            alongI = static_cast<Side>(side) == Side::left || static_cast<Side>(side) == Side::right;
        }
    }
    if (!std::isfinite(tau)) return;
    const bool bdf2 = s.time.scheme == Scheme::bdf2;
    const double stepsNeeded = bdf2 ? kStepsPerPulseBdf2 : kStepsPerPulseEuler;
    const double steps = tau / s.time.dt;
    const std::string what = load.find("duration") != std::string::npos ? "pulse" : "period";
    if (steps >= 10 && steps < stepsNeeded)  // (fewer than 10: warned above, the shape itself)
        s.warnings.push_back(load + ": a " + what + " of " + messageNumber(steps, 3) + " steps (time.dt " + messageNumber(s.time.dt, 3) + " s): a 1% peak error over 2 " +
                             what + " lengths of path needs " + messageNumber(stepsNeeded, 3) + " steps or more with time.scheme \"" + (bdf2 ? "bdf2" : "euler") +
                             "\" (measured: reports/fsi/pairs_time.md): time.dt " + messageNumber(tau / stepsNeeded, 3) + " s or shorter");
    // Per medium (buildMaterials: the cells of each, regions of one medium together)
    const Mesh mesh = buildMesh(s.mesh);
    const Materials media = buildMaterials(s, mesh);
    std::vector<double> largest(media.list.size(), 0.0);
    for (int j = 0; j < mesh.ny(); ++j)
        for (int i = 0; i < mesh.nx(); ++i) {
            const double h = alongI ? (mesh.node(i + 1, j) - mesh.node(i, j)).norm() : (mesh.node(i, j + 1) - mesh.node(i, j)).norm();
            double& l = largest[media.ofCell[mesh.cell(i, j)]];
            l = std::max(l, h);
        }
    const std::vector<std::string> names = mediumNames(s, media);
    for (size_t k = 0; k < largest.size(); ++k) {
        if (!(largest[k] > 0)) continue;
        const RegionSpec* r = nullptr;  // the medium's first region (none: the scene's material)
        for (size_t q = 0; q < s.regions.size() && k > 0 && !r; ++q)
            if (media.ofRegion[q] == static_cast<int>(k)) r = &s.regions[q];
        const double c = r && r->isFluid ? r->fluid.soundSpeed() : (r ? r->material : s.material).dilatationalSpeed();
        if (!std::isfinite(c)) continue;  // incompressible: no wave
        const double n = c * tau / largest[k];
        if (n >= kCellsPerPulse) continue;
        s.warnings.push_back(names[k] + ": the load's " + what + " (" + load + ") is " + messageNumber(n, 3) + " cells long at its wave speed " + messageNumber(c, 3) +
                             " m/s (its largest cell " + messageNumber(largest[k], 3) + " m along the loaded side's normal): a 1% peak error over 2 " + what +
                             " lengths of path needs " + messageNumber(kCellsPerPulse, 3) + " cells or more (measured: reports/fsi/pairs_space.md): cells of " +
                             messageNumber(c * tau / kCellsPerPulse, 3) + " m or smaller");
    }
}

void locateProbes(Reader& top, const Scene& s) {
    if (s.probes.empty()) return;
    const Mesh mesh = buildMesh(s.mesh);
    std::vector<Vec2> points;
    for (const auto& p : s.probes) points.push_back(p.point);
    const std::vector<int> cells = mesh.findCells(points);
    for (size_t i = 0; i < s.probes.size(); ++i)
        if (cells[i] < 0)
            top.fail("probes[" + std::to_string(i) + "].point",
                     "(" + show(s.probes[i].point.x()) + ", " + show(s.probes[i].point.y()) + ") is outside the domain");
}

// The JSON text reader's checks, applied as the parser builds the tree.
struct ParseGuard {
    std::string what;
    std::vector<std::unordered_set<std::string>> keys;  // per open object
    bool operator()(int depth, json::parse_event_t event, json& parsed) {
        using E = json::parse_event_t;
        if ((event == E::object_start || event == E::array_start) && depth >= kMaxDepth)
            throw InputError(what + ": nested more than " + std::to_string(kMaxDepth) + " levels deep");
        if (event == E::object_start) keys.emplace_back();
        if (event == E::object_end && !keys.empty()) keys.pop_back();
        if (event == E::key && !keys.empty() && !keys.back().insert(parsed.get<std::string>()).second)
            throw InputError(what + ": the key " + show(parsed) + " appears twice in one object");
        return true;
    }
};

}  // namespace

json parseJsonText(const std::string& text, const std::string& what) {
    try {
        ParseGuard guard{what, {}};
        return json::parse(text, std::ref(guard));
    } catch (const json::exception& e) {
        std::string m = e.what();
        if (m.size() > 300) m = m.substr(0, 300) + "...";
        // nlohmann's messages are ASCII but quote the offending bytes: keep them printable.
        for (char& ch : m)
            if (static_cast<unsigned char>(ch) >= 0x80 || static_cast<unsigned char>(ch) < 0x20) ch = '?';
        throw InputError(what + " is not valid JSON: " + m);
    }
}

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

void applyOverride(json& j, const std::string& a) {
    const std::string shown = a.size() > 80 ? a.substr(0, 77) + "..." : a;
    size_t eq = a.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--set " + shown + ": expected dotted.key=value");
    std::string path = a.substr(0, eq), text = a.substr(eq + 1);
    if (invalidUtf8(a) != std::string::npos) throw InputError("--set: the assignment is not valid UTF-8 text");
    json value;
    // JSON if it parses as JSON, else a bare word taken as a string.
    const bool looksJson = !text.empty() && (std::string("{[\"-0123456789").find(text[0]) != std::string::npos ||
                                             text == "true" || text == "false" || text == "null");
    if (looksJson) value = parseJsonText(text, "--set " + path);
    else value = text;
    std::vector<std::string> parts;
    size_t start = 0;
    while (true) {  // every part, the empty ones too ("mesh." and "a..b" are errors)
        size_t dot = path.find('.', start);
        parts.push_back(path.substr(start, dot - start));
        if (dot == std::string::npos) break;
        start = dot + 1;
    }
    if (parts.size() > static_cast<size_t>(kMaxDepth)) throw InputError("--set " + shown + ": the key is nested too deep");
    json* node = &j;
    for (size_t i = 0; i < parts.size(); ++i) {
        if (parts[i].empty()) throw InputError("--set " + shown + ": empty key in \"" + path + "\"");
        if (node->is_null()) *node = json::object();  // a new section
        if (!node->is_object()) throw InputError("--set " + shown + ": \"" + parts[i - 1] + "\" is not an object");
        // key[n]...: an element of an existing array (probes[0].name).
        std::string key = parts[i];
        std::vector<long> index;
        while (!key.empty() && key.back() == ']') {
            const size_t open = key.rfind('[');
            const std::string n = open == std::string::npos ? "" : key.substr(open + 1, key.size() - open - 2);
            if (n.empty() || n.size() > 9 || n.find_first_not_of("0123456789") != std::string::npos)
                throw InputError("--set " + shown + ": \"" + parts[i] + "\": an array element is key[n], n a whole number");
            index.insert(index.begin(), std::stol(n));
            key = key.substr(0, open);
        }
        if (key.empty()) throw InputError("--set " + shown + ": empty key in \"" + path + "\"");
        if (index.empty()) {
            if (i + 1 == parts.size()) (*node)[key] = value;
            else node = &(*node)[key];
            continue;
        }
        node = &(*node)[key];
        std::string at = key;
        for (long n : index) {
            if (!node->is_array()) throw InputError("--set " + shown + ": \"" + at + "\" is not an array");
            if (n >= static_cast<long>(node->size()))
                throw InputError("--set " + shown + ": \"" + at + "\" has " + std::to_string(node->size()) +
                                 " elements (from 0): no element " + std::to_string(n));
            node = &(*node)[static_cast<size_t>(n)];
            at += "[" + std::to_string(n) + "]";
        }
        if (i + 1 == parts.size()) *node = value;
    }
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
