// Scene reading and validation: the only place that knows the scene keys.
// README.md, section "Scene keys", documents each of them.
#include "scene.hpp"
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace unifsi {

namespace {

std::string show(const json& v) { return v.dump(); }
const json& emptyObject() {
    static const json empty = json::object();
    return empty;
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
    long integer(const std::string& k) {
        const json& v = raw(k);
        if (!v.is_number_integer()) fail(k, "must be an integer, got " + show(v));
        long x = v.get<long>();
        out_[k] = x;
        return x;
    }
    long integer(const std::string& k, long def) {
        if (!has(k)) { used_.insert(k); out_[k] = def; return def; }
        return integer(k);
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
        out_[k] = v;
        return v.get<std::string>();
    }
    std::string string(const std::string& k, const std::string& def) {
        if (!has(k)) { used_.insert(k); out_[k] = def; return def; }
        return string(k);
    }
    std::string choice(const std::string& k, const std::vector<std::string>& options) {
        std::string s = string(k);
        for (const auto& o : options)
            if (s == o) return s;
        fail(k, "must be one of " + list(options) + ", got \"" + s + "\"");
    }
    std::string choice(const std::string& k, const std::vector<std::string>& options, const std::string& def) {
        if (!has(k)) { used_.insert(k); out_[k] = def; return def; }
        return choice(k, options);
    }
    Vec2 vec2(const std::string& k) {
        const json& v = raw(k);
        if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
            fail(k, "must be an array of two numbers, got " + show(v));
        out_[k] = v;
        return Vec2(v[0].get<double>(), v[1].get<double>());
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

private:
    const json& j_;
    std::string path_;
    json& out_;
    std::set<std::string> used_;
};

void positive(Reader& r, const std::string& k, double x) {
    if (!(x > 0)) r.fail(k, "must be > 0 (got " + show(x) + ")");
}

}  // namespace

Scene parseScene(const json& j) {
    Scene s;
    s.input = j;
    Reader top(j, "", s.resolved);
    s.title = top.string("title", "");
    if (top.has("description")) top.string("description");
    else top.markUsed("description");

    std::string form = top.choice("formulation", {"displacement", "velocity-pressure"});
    s.formulation = form == "displacement" ? FormulationKind::displacement : FormulationKind::velocityPressure;
    const bool vp = s.formulation == FormulationKind::velocityPressure;

    {  // mesh
        Reader m = top.object("mesh");
        s.mesh.type = m.choice("type", {"rectangle", "annulus"});
        if (s.mesh.type == "rectangle") {
            s.mesh.origin = m.vec2("origin", Vec2(0, 0));
            s.mesh.length = m.number("length");
            positive(m, "length", s.mesh.length);
            s.mesh.height = m.number("height");
            positive(m, "height", s.mesh.height);
        } else {  // a quarter annulus: i along the radius, j along the angle
            s.mesh.innerRadius = m.number("inner_radius");
            positive(m, "inner_radius", s.mesh.innerRadius);
            s.mesh.thickness = m.number("thickness");
            positive(m, "thickness", s.mesh.thickness);
            s.mesh.grading = m.number("grading", 1.0);
            if (!(s.mesh.grading >= 0.05 && s.mesh.grading <= 20))
                m.fail("grading", "the ratio of the outermost to the innermost radial cell must be in [0.05, 20], got " +
                                      show(s.mesh.grading));
        }
        s.mesh.depth = m.number("depth", 1.0);
        positive(m, "depth", s.mesh.depth);
        for (const char* k : {"nx", "ny"}) {
            long n = m.integer(k);
            if (n < 1) m.fail(k, "must be at least 1 cell (got " + std::to_string(n) + ")");
            if (n > 100000) m.fail(k, "must be at most 100000 (got " + std::to_string(n) + ")");
            (std::string(k) == "nx" ? s.mesh.nx : s.mesh.ny) = static_cast<int>(n);
        }
        if (double(s.mesh.nx) * s.mesh.ny > 2e7) m.fail("nx", "nx*ny must be at most 2e7 cells");
        s.mesh.skew = m.number("skew", 0.0);
        if (s.mesh.skew < 0 || s.mesh.skew > 0.1)
            m.fail("skew", "must be in [0, 0.1] (larger values fold the cells), got " + show(s.mesh.skew));
        m.finish();
    }

    {  // material and plane
        Reader m = top.object("material");
        s.material.E = m.number("E");
        positive(m, "E", s.material.E);
        s.material.nu = m.number("nu");
        if (!(s.material.nu > -1.0 && s.material.nu <= 0.5))
            m.fail("nu", "must be in (-1, 0.5] (got " + show(s.material.nu) + ")");
        s.material.rho = m.number("rho");
        positive(m, "rho", s.material.rho);
        m.finish();
        std::string plane = top.choice("plane", {"strain", "stress"});
        s.material.plane = plane == "strain" ? Plane::strain : Plane::stress;
        if (s.formulation == FormulationKind::displacement && s.material.plane == Plane::strain &&
            s.material.nu >= 0.5)
            m.fail("nu", "nu = 0.5 in plane strain makes lambda infinite: the displacement formulation cannot "
                         "represent an incompressible solid (use \"velocity-pressure\")");
    }

    {  // boundaries
        Reader b = top.object("boundaries");
        for (int side = 0; side < 4; ++side) {
            const char* name = sideName(static_cast<Side>(side));
            Reader p = b.object(name);
            BoundarySpec& bs = s.boundaries[side];
            bs.type = p.choice("type", {"fixed", "traction", "symmetry"});
            if (bs.type == "fixed") bs.displacement = p.vec2("displacement", Vec2(0, 0));
            if (bs.type == "traction") {
                bs.traction = p.vec2("traction", Vec2(0, 0));
                bs.pressure = p.number("pressure", 0.0);
            }
            p.finish();
        }
        b.finish();
    }

    {  // time
        Reader t = top.object("time");
        std::string scheme = t.choice("scheme", {"euler", "bdf2", "static"});
        s.time.steady = scheme == "static";
        if (!s.time.steady) {
            s.time.scheme = scheme == "euler" ? Scheme::euler : Scheme::bdf2;
            s.time.dt = t.number("dt");
            positive(t, "dt", s.time.dt);
            s.time.end = t.number("end");
            positive(t, "end", s.time.end);
            double n = s.time.end / s.time.dt;
            s.time.steps = std::lround(n);
            if (s.time.steps < 1 || std::abs(n - s.time.steps) > 1e-6 * std::max(1.0, n))
                t.fail("dt", "does not fit: end / dt = " + show(n) + " must be a whole number of steps");
            if (s.time.steps > 2000000000L) t.fail("dt", "gives more than 2e9 steps");
        } else {
            for (const char* k : {"dt", "end"})
                if (t.has(k)) t.fail(k, "has no meaning for scheme \"static\" (remove it)");
        }
        t.finish();
    }

    {  // the velocity-pressure formulation's own keys; refused for the other
        if (vp) {
            bool anyTraction = false;
            for (const auto& b : s.boundaries) anyTraction = anyTraction || b.type == "traction";
            if (anyTraction || top.has("pressure_bc")) {
                std::string pb = top.choice("pressure_bc", {"normal-momentum", "traction-balance"});
                s.pressureBC = pb == "normal-momentum" ? PressureBC::normalMomentum : PressureBC::tractionBalance;
            } else {
                top.markUsed("pressure_bc");
            }
            Reader c = top.has("piso") ? top.object("piso") : Reader(emptyObject(), "piso", top.out()["piso"]);
            if (!top.has("piso")) top.markUsed("piso");
            s.piso.correctors = static_cast<int>(c.integer("correctors", 2));
            if (s.piso.correctors < 1 || s.piso.correctors > 100) c.fail("correctors", "must be in [1, 100]");
            s.piso.outer = static_cast<int>(c.integer("outer", 4));
            if (s.piso.outer < 1 || s.piso.outer > 100000) c.fail("outer", "must be in [1, 100000]");
            s.piso.tolerance = c.number("tolerance", 0.0);
            if (s.piso.tolerance < 0 || s.piso.tolerance >= 1) c.fail("tolerance", "must be in [0, 1) (0: run every outer loop)");
            c.finish();
        } else {
            for (const char* k : {"piso", "pressure_bc"})
                if (top.has(k)) top.fail(k, "belongs to the \"velocity-pressure\" formulation only");
        }
    }

    {  // solver controls (numerical, with documented defaults)
        Reader c = top.has("solver") ? top.object("solver") : Reader(emptyObject(), "solver", top.out()["solver"]);
        if (!top.has("solver")) top.markUsed("solver");
        // The static segregated loop converges slowly (bending): its residual
        // must go lower for the same accuracy in displacement.
        if (vp && !s.time.steady)
            for (const char* k : {"tolerance", "max_outer"})
                if (c.has(k)) c.fail(k, "a transient velocity-pressure run uses piso.outer and piso.tolerance");
        s.tolerance = c.number("tolerance", s.time.steady ? 1e-9 : 1e-6);
        if (!(s.tolerance > 0 && s.tolerance < 1)) c.fail("tolerance", "must be in (0, 1), got " + show(s.tolerance));
        s.maxOuter = static_cast<int>(c.integer("max_outer", s.time.steady ? 20000 : 100));
        if (s.maxOuter < 1) c.fail("max_outer", "must be at least 1");
        std::string ls = c.choice("linear_solver", {"direct", "cg"}, "direct");
        s.linearSolver = ls == "direct" ? LinearMethod::direct : LinearMethod::cg;
        // segregated: the paper's loops; coupled: one sparse system per step (no outer loops)
        std::string st = c.choice("strategy", {"segregated", "coupled"}, "segregated");
        s.strategy = st == "coupled" ? Strategy::coupled : Strategy::segregated;
        if (c.has("factorisation") && s.strategy != Strategy::coupled)
            c.fail("factorisation", "needs solver.strategy = \"coupled\"");
        std::string fa = c.choice("factorisation", {"auto", "band", "sparse"}, "auto");
        s.factorisation = fa == "band" ? Factorisation::band : fa == "sparse" ? Factorisation::sparse : Factorisation::automatic;
        s.propagate = c.boolean("propagate", false);
        if (s.propagate && s.strategy != Strategy::coupled) c.fail("propagate", "needs solver.strategy = \"coupled\"");
        if (s.propagate && s.time.steady) c.fail("propagate", "has no meaning for a static solve");
        c.finish();
    }

    {  // probes
        const Mesh mesh = buildMesh(s.mesh);
        if (top.has("probes")) {
            const json& list = top.raw("probes");
            if (!list.is_array()) top.fail("probes", "must be an array of {\"name\", \"point\"} objects");
            json& out = top.out()["probes"] = json::array();
            for (size_t i = 0; i < list.size(); ++i) {
                json one;
                Reader p(list[i], "probes[" + std::to_string(i) + "]", one);
                ProbeSpec ps{p.string("name"), p.vec2("point")};
                if (ps.name.empty() || ps.name.find_first_of(",\" \n") != std::string::npos)
                    p.fail("name", "must be non-empty, without spaces, commas or quotes");
                for (const auto& q : s.probes)
                    if (q.name == ps.name) p.fail("name", "\"" + ps.name + "\" is used twice");
                if (mesh.findCell(ps.point) < 0)
                    p.fail("point", "(" + show(ps.point.x()) + ", " + show(ps.point.y()) + ") is outside the domain");
                p.finish();
                s.probes.push_back(ps);
                out.push_back(one);
            }
        } else {
            top.markUsed("probes");
            top.out()["probes"] = json::array();
        }
    }

    {  // output
        Reader o = top.has("output") ? top.object("output") : Reader(emptyObject(), "output", top.out()["output"]);
        if (!top.has("output")) top.markUsed("output");
        s.probeEvery = static_cast<int>(o.integer("probe_every", 1));
        if (s.probeEvery < 1) o.fail("probe_every", "must be at least 1");
        s.fundamentalFrequency = o.boolean("fundamental_frequency", false);
        if (s.fundamentalFrequency && !(s.time.steady && s.formulation == FormulationKind::displacement))
            o.fail("fundamental_frequency", "is computed by static runs of the displacement formulation only");
        if (s.propagate && s.probeEvery < 2)
            top.fail("solver.propagate", "takes the steps between recorded ones at once: needs output.probe_every >= 2");
        o.finish();
    }

    // Consistency: without inertia, rigid-body motion must be prevented.
    if (s.time.steady) {
        // A fixed side does it; so do symmetry planes that are not parallel:
        // one vertical and one horizontal side of a rectangle, the two straight
        // edges (bottom, top) of an annulus quarter.
        bool anyFixed = false;
        auto sym = [&](Side side) { return s.boundaries[static_cast<int>(side)].type == "symmetry"; };
        for (const auto& b : s.boundaries) anyFixed = anyFixed || b.type == "fixed";
        const bool planes = s.mesh.type == "annulus" ? sym(Side::bottom) && sym(Side::top)
                                                      : (sym(Side::left) || sym(Side::right)) && (sym(Side::bottom) || sym(Side::top));
        if (!anyFixed && !planes)
            top.fail("boundaries", "a static solve needs a \"fixed\" boundary, or symmetry on two sides that are not parallel "
                                   "(rigid-body motion is otherwise free)");
    }
    top.finish();
    return s;
}

void applyOverride(json& j, const std::string& a) {
    size_t eq = a.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--set " + a + ": expected dotted.key=value");
    std::string path = a.substr(0, eq), text = a.substr(eq + 1);
    json value;
    try {
        value = json::parse(text);
    } catch (const json::parse_error&) {
        value = text;  // a bare word is a string
    }
    json* node = &j;
    std::stringstream ss(path);
    std::string part;
    std::vector<std::string> parts;
    while (std::getline(ss, part, '.')) parts.push_back(part);
    for (size_t i = 0; i < parts.size(); ++i) {
        if (parts[i].empty()) throw InputError("--set " + a + ": empty key in \"" + path + "\"");
        if (node->is_null()) *node = json::object();  // a new section
        if (!node->is_object()) throw InputError("--set " + a + ": \"" + parts[i - 1] + "\" is not an object");
        if (i + 1 == parts.size()) (*node)[parts[i]] = value;
        else node = &(*node)[parts[i]];
    }
}

Scene loadScene(const std::string& path, const std::vector<std::string>& overrides) {
    std::ifstream in(path);
    if (!in) throw InputError("cannot read scene file \"" + path + "\"");
    json j;
    try {
        j = json::parse(in);
    } catch (const json::parse_error& e) {
        throw InputError("scene \"" + path + "\" is not valid JSON: " + e.what());
    }
    for (const auto& o : overrides) applyOverride(j, o);
    return parseScene(j);
}

Mesh buildMesh(const MeshSpec& m) {
    if (m.type == "annulus") return annulusMesh(m.innerRadius, m.thickness, m.nx, m.ny, m.depth, m.grading, m.skew);
    return rectangleMesh(m.origin.x(), m.origin.y(), m.length, m.height, m.nx, m.ny, m.depth, m.skew);
}

}  // namespace unifsi
