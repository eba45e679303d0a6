#include "plot/plot.hpp"
#include "scene/references.hpp"
#include "io/fields.hpp"
#include "io/output.hpp"
#include "scene/scene.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <tuple>
#include <sys/wait.h>
#include <unistd.h>

namespace unifsi {

namespace {

namespace fs = std::filesystem;

struct Run {
    std::string dir;
    Scene scene;
    std::vector<std::pair<double, std::string>> frames;  // from fields.pvd
};

Run loadRun(const std::string& dir) {
    Run r;
    r.dir = dir;
    const std::string summary = dir + "/summary.json";
    std::ifstream in(summary);
    if (!in) throw InputError("plot: \"" + dir + "\" holds no finished run (no summary.json)");
    std::stringstream ss;
    ss << in.rdbuf();
    const json j = parseJsonText(ss.str(), summary);
    if (!j.contains("scene")) throw InputError("plot: " + summary + " has no scene");
    try {
        r.scene = parseScene(j.at("scene"));
    } catch (const InputError& e) {
        throw InputError("plot: the scene in " + summary + " is not one this program runs: " + e.what());
    }
    // The files the summary records, each of its size and checksum (a torn or
    // edited probes.csv or frame is refused, named).
    if (!j.contains("checksum"))
        std::cerr << "unifsi: plot: " << summary << " records no checksums (an older unifsi made it): its files are not checked\n";
    else if (const std::string why = checkRunFiles(dir, j); !why.empty())
        throw InputError("plot: " + why + ": rerun the scene");
    if (fs::exists(dir + "/fields.pvd")) r.frames = readPvd(dir + "/fields.pvd");
    return r;
}

// A field's label (gnuplot enhanced text), its plain name, and its unit.
struct FieldInfo {
    std::string label, plain, unit;
};

FieldInfo fieldInfo(const std::string& f) {
    static const std::vector<std::pair<std::string, FieldInfo>> known = {
        {"Dx", {"D_x", "Dx", "m"}},      {"Dy", {"D_y", "Dy", "m"}},
        {"Dr", {"D_r", "Dr", "m"}},      {"Dt", {"D_θ", "Dθ", "m"}},
        {"Dmag", {"|D|", "|D|", "m"}},  {"Ux", {"U_x", "Ux", "m/s"}},
        {"Uy", {"U_y", "Uy", "m/s"}},    {"sxx", {"σ_{xx}", "σxx", "Pa"}},
        {"syy", {"σ_{yy}", "σyy", "Pa"}}, {"sxy", {"σ_{xy}", "σxy", "Pa"}},
        {"szz", {"σ_{zz}", "σzz", "Pa"}}, {"p", {"p", "p", "Pa"}},
        {"vonmises", {"von Mises stress", "von Mises stress", "Pa"}},
        {"srr", {"σ_{rr}", "σrr", "Pa"}}, {"stt", {"σ_{θθ}", "σθθ", "Pa"}},
        {"srt", {"σ_{rθ}", "σrθ", "Pa"}}};
    for (const auto& [name, info] : known)
        if (name == f) return info;
    std::string all;
    for (const auto& k : known) all += (all.empty() ? "" : "|") + k.first;
    throw InputError("plot: --field " + f + ": unknown (one of " + all + ")");
}

// A readable unit for values up to `maxAbs`: (factor to multiply by, unit).
std::pair<double, std::string> scaledUnit(const std::string& unit, double maxAbs) {
    if (unit == "Pa") {
        if (maxAbs >= 1e9) return {1e-9, "GPa"};
        if (maxAbs >= 1e6) return {1e-6, "MPa"};
        if (maxAbs >= 1e3) return {1e-3, "kPa"};
        return {1, "Pa"};
    }
    if (unit == "m") {
        if (maxAbs >= 1 || maxAbs == 0) return {1, "m"};
        if (maxAbs >= 1e-3) return {1e3, "mm"};
        return {1e6, "µm"};
    }
    if (maxAbs < 1e-3 && maxAbs > 0) return {1e3, "mm/s"};
    return {1, unit};
}

std::string gq(const std::string& s) {  // a gnuplot double-quoted string
    std::string o = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') o += '\\';
        if (c == '\n') { o += "\\n"; continue; }
        o += c;
    }
    return o + "\"";
}

std::string number(double x, int digits = 4) {
    std::ostringstream o;
    o.precision(digits);
    o << x;
    return o.str();
}

// x as a person writes it on a slide: 1000, 0.002, 1.2 (at most `digits`
// significant digits, no exponent between 1e-4 and 1e6), else 2.5×10⁻⁷.
std::string readable(double x, int digits = 3) {
    if (x == 0 || !std::isfinite(x)) return number(x, digits);
    const double a = std::abs(x);
    if (a >= 1e-4 && a < 1e6) {
        const int decimals = std::max(0, digits - 1 - int(std::floor(std::log10(a))));
        std::ostringstream o;
        o.setf(std::ios::fixed);
        o.precision(decimals);
        o << x;
        std::string t = o.str();
        if (t.find('.') != std::string::npos) {
            while (t.back() == '0') t.pop_back();
            if (t.back() == '.') t.pop_back();
        }
        return t;
    }
    static const char* sup[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    const int e = int(std::floor(std::log10(a)));
    std::string m = readable(x / std::pow(10.0, e), digits), ex = e < 0 ? "⁻" : "";
    for (char c : std::to_string(std::abs(e))) ex += sup[c - '0'];
    return (m == "1" ? std::string() : m == "-1" ? std::string("-") : m + "×") + "10" + ex;
}

// Values of a field per cell of a frame (Dmag derived).
std::vector<double> fieldValues(const VtsGrid& g, const std::string& field, const std::string& where) {
    if (field == "Dmag") {
        const FieldColumn *x = g.frame.find("Dx"), *y = g.frame.find("Dy");
        std::vector<double> v(x->values.size());
        for (size_t i = 0; i < v.size(); ++i) v[i] = std::hypot(x->values[i], y->values[i]);
        return v;
    }
    const FieldColumn* c = g.frame.find(field);
    if (!c) {
        std::string have;
        for (const auto& k : g.frame.cells) have += (have.empty() ? "" : ", ") + k.name;
        throw InputError("plot: --field " + field + ": " + where + " has no such field (it has " + have + ")");
    }
    return c->values;
}

class TempDir {
public:
    TempDir() {
        char tmpl[] = "/tmp/unifsi-plot-XXXXXX";
        if (!::mkdtemp(tmpl)) throw IoError("plot: cannot create a temporary directory in /tmp");
        path_ = tmpl;
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

std::string shellQuoted(const std::string& s) {
    std::string o = "'";
    for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return o + "'";
}

// Runs gnuplot on `script`, which writes `target`.tmp; renamed to target
// only if gnuplot succeeded (a figure is whole or absent).
void runGnuplot(const TempDir& tmp, const std::string& script, const std::string& tmpOut, const std::string& target) {
    const std::string file = tmp.path() + "/plot.gp", err = tmp.path() + "/gnuplot.err";
    writeFileAtomically(file, script);
    const int rc = std::system(("gnuplot " + shellQuoted(file) + " 2> " + shellQuoted(err)).c_str());
    std::ifstream e(err);
    std::stringstream es;
    es << e.rdbuf();
    std::string msg = es.str();
    const bool failed = rc != 0 || msg.find("error") != std::string::npos || msg.find("rror:") != std::string::npos;
    if (failed || !fs::exists(tmpOut)) {
        std::error_code ec;
        fs::remove(tmpOut, ec);
        if (msg.size() > 600) msg = msg.substr(0, 600) + "...";
        throw IoError("plot: gnuplot failed on " + target + (rc == 127 * 256 ? " (is gnuplot installed?)" : "") +
                      (msg.empty() ? "" : ": " + msg));
    }
    if (std::rename(tmpOut.c_str(), target.c_str()) != 0) throw IoError("plot: cannot write " + target);
}

std::string terminal(const std::string& format, int w, int h) {
    const std::string size = " size " + std::to_string(w) + "," + std::to_string(h);
    if (format == "svg") return "set terminal svg" + size + " enhanced font 'DejaVu Sans,12' background rgb 'white'\n";
    if (format == "gif") return "set terminal gif animate delay 8 loop 0 optimize" + size + " font 'DejaVu Sans,11'\n";
    return "set terminal pngcairo" + size + " enhanced font 'DejaVu Sans,11'\n";
}

// One panel's data: each cell a pm3d quadrangle of its own (a data block of
// two scans of two nodes, all four carrying the cell's value), so that a cell
// is drawn in one colour, its own, whichever corner gnuplot takes the colour
// from; the mesh lines along the node rows and across them; the undeformed
// outline.
struct Panel {
    std::string cells, rows, cross, outline;
};

Panel writePanel(const TempDir& tmp, const std::string& tag, const VtsGrid& g, const std::vector<double>& v,
                 double scale, double factor) {
    const int nx = g.nx, ny = g.ny;
    auto X = [&](int i, int j) { return g.nodes[i + (nx + 1) * j] + scale * g.frame.nodeD[i + (nx + 1) * j]; };
    std::ostringstream cells, rows, cross, outline;
    cells.precision(9), rows.precision(9), cross.precision(9), outline.precision(9);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const double c = factor * v[i + nx * j];
            for (int b = 0; b < 2; ++b) {
                for (int a = 0; a < 2; ++a) cells << X(i + a, j + b).x() << ' ' << X(i + a, j + b).y() << ' ' << c << '\n';
                cells << '\n';
            }
            cells << '\n';
        }
    for (int j = 0; j <= ny; ++j) {
        for (int i = 0; i <= nx; ++i) rows << X(i, j).x() << ' ' << X(i, j).y() << '\n';
        rows << "\n\n";
    }
    for (int i = 0; i <= nx; ++i) {
        for (int j = 0; j <= ny; ++j) cross << X(i, j).x() << ' ' << X(i, j).y() << '\n';
        cross << "\n\n";
    }
    auto node = [&](int i, int j) { const Vec2& x = g.nodes[i + (nx + 1) * j]; outline << x.x() << ' ' << x.y() << '\n'; };
    for (int i = 0; i <= nx; ++i) node(i, 0);
    for (int j = 1; j <= ny; ++j) node(nx, j);
    for (int i = nx - 1; i >= 0; --i) node(i, ny);
    for (int j = ny - 1; j >= 0; --j) node(0, j);
    const std::string base = tmp.path() + "/" + tag;
    Panel p{base + "-cells.dat", base + "-rows.dat", base + "-cross.dat", base + "-outline.dat"};
    writeFileAtomically(p.cells, cells.str());
    writeFileAtomically(p.rows, rows.str());
    writeFileAtomically(p.cross, cross.str());
    writeFileAtomically(p.outline, outline.str());
    return p;
}

std::string panelPlot(const Panel& p, double scale, bool meshLines) {
    // The legend's entries are lines (a pm3d entry has no sample to show).
    std::string s = "splot " + gq(p.cells) + " using 1:2:(0):3 with pm3d notitle, \\\n  1/0 with lines lc rgb '#303030' title " +
                    gq("deformed mesh, displacement ×" + readable(scale)) + ", \\\n  " + gq(p.outline) +
                    " using 1:2:(0) with lines lc rgb 'black' dt 2 lw 1.5 title 'undeformed outline'";
    if (meshLines)
        s += ", \\\n  " + gq(p.rows) + " using 1:2:(0) with lines lc rgb '#303030' lw 0.4 notitle, \\\n  " +
             gq(p.cross) + " using 1:2:(0) with lines lc rgb '#303030' lw 0.4 notitle";
    return s + "\n";
}

// The palette and colour range of values in [lo, hi] (times factor): a
// diverging palette centred on zero for values of both signs, a sequential
// one otherwise (the strongest colour at the largest magnitude).
std::string colours(double lo, double hi, double factor) {
    const std::string range = "set cbrange [", format = "set format cb '%g'\n";
    if (lo < 0 && hi > 0) {
        const double m = std::max(-lo, hi) * factor;
        return format + "set palette defined (0 '#2140a8', 0.25 '#6fa0e0', 0.5 '#f7f7f7', 0.75 '#f08060', 1 '#a81b1b')\n" + range +
               number(-m, 8) + ":" + number(m, 8) + "]\n";
    }
    const bool negative = hi <= 0 && lo < 0;
    std::string s = format + (negative ? "set palette defined (0 '#1a0c40', 0.4 '#b73779', 0.7 '#fc8961', 1 '#fcfdbf')\n"
                             : "set palette defined (0 '#fcfdbf', 0.3 '#fc8961', 0.6 '#b73779', 1 '#1a0c40')\n");
    if (hi > lo) s += range + number(lo * factor, 8) + ":" + number(hi * factor, 8) + "]\n";
    return s;
}

// A transient run's frame of largest displacement (max over the nodes of
// |D|): the default picture, which shows the motion at its fullest (the last
// frame may catch the structure passing its rest position).
size_t largestFrame(const Run& r) {
    size_t best = r.frames.size() - 1;
    double most = -1;
    for (size_t k = 0; k < r.frames.size(); ++k) {
        const VtsGrid g = readVts(r.dir + "/" + r.frames[k].second);
        double m = 0;
        for (const Vec2& d : g.frame.nodeD) m = std::max(m, d.norm());
        if (m > most) most = m, best = k;
    }
    return best;
}

size_t nearestFrame(const Run& r, double t) {
    if (r.frames.empty())
        throw InputError("plot: " + r.dir + " has no field frames (fields.pvd): rerun it with this version");
    if (t < 0) return r.frames.size() - 1;
    // A time outside the frames' span is a mistake (a unit, a typo), not a request for the last frame.
    const double first = r.frames.front().first, last = r.frames.back().first, tol = 1e-9 * std::max(1.0, std::abs(last));
    if (t < first - tol || t > last + tol)
        throw InputError("plot: --time " + readable(t, 6) + " s: " + r.dir + "'s frames span " + readable(first, 6) + " to " +
                         readable(last, 6) + " s");
    size_t best = 0;
    for (size_t k = 1; k < r.frames.size(); ++k)
        if (std::abs(r.frames[k].first - t) < std::abs(r.frames[best].first - t)) best = k;
    return best;
}

std::string formulationLabel(const Scene& s) {
    if (s.formulation == FormulationKind::displacement) return "displacement formulation";
    std::string closure = pressureBCName(s.solver.pressureBC);  // "traction-balance" -> "traction balance"
    std::replace(closure.begin(), closure.end(), '-', ' ');
    return "velocity-pressure, " + closure;
}

// Bounding box of a set of deformed panels, with a margin.
struct Box {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    void add(const VtsGrid& g, double scale) {
        for (size_t i = 0; i < g.nodes.size(); ++i) {
            const Vec2 x = g.nodes[i] + scale * g.frame.nodeD[i];
            const Vec2 u = g.nodes[i];
            x0 = std::min({x0, x.x(), u.x()}), x1 = std::max({x1, x.x(), u.x()});
            y0 = std::min({y0, x.y(), u.y()}), y1 = std::max({y1, x.y(), u.y()});
        }
    }
    std::string ranges() const {
        const double m = 0.04 * std::max(x1 - x0, y1 - y0);
        return "set xrange [" + number(x0 - m, 8) + ":" + number(x1 + m, 8) + "]\nset yrange [" + number(y0 - m, 8) + ":" +
               number(y1 + m, 8) + "]\n";
    }
};

// The frames' largest displacement and the undeformed domain's largest side.
struct Extent {
    double maxD = 0, size = 0;
};
Extent extentOf(const std::vector<const VtsGrid*>& grids) {
    Extent e;
    for (const VtsGrid* g : grids) {
        Box b;
        b.add(*g, 0.0);
        e.size = std::max({e.size, b.x1 - b.x0, b.y1 - b.y0});
        for (const Vec2& d : g->frame.nodeD) e.maxD = std::max(e.maxD, d.norm());
    }
    return e;
}

double automaticScale(const std::vector<const VtsGrid*>& grids) {
    const auto [maxD, size] = extentOf(grids);
    if (!(maxD > 0) || !std::isfinite(maxD)) return 1.0;
    // The largest displacement drawn as a tenth of the domain, rounded down to 1, 2 or 5 x 10^k.
    const double s = 0.1 * size / maxD, e = std::pow(10.0, std::floor(std::log10(s))), m = s / e;
    return (m >= 5 ? 5 : m >= 2 ? 2 : 1) * e;
}

std::string header(const std::string& format, const std::string& out, int w, int h) {
    return terminal(format, w, h) + "set output " + gq(out) + "\nset encoding utf8\n";
}

// The figure's size: panels stacked (wide domains) or side by side.
struct Layout {
    int rows, cols, w, h;
};
Layout layoutFor(const VtsGrid& g, size_t panels) {
    Box b;
    b.add(g, 0.0);
    const double aspect = (b.y1 - b.y0) / std::max(1e-300, b.x1 - b.x0);
    Layout l{1, 1, 1000, 0};
    if (aspect < 0.67) l.rows = static_cast<int>(panels);
    else l.cols = static_cast<int>(panels);
    l.w = l.cols == 1 ? 1000 : std::min(1800, 620 * l.cols);
    const double panelW = double(l.w) / l.cols;
    l.h = static_cast<int>(std::clamp(l.rows * (panelW * std::max(aspect, 0.18) * 0.8 + 170.0) + 50.0, 380.0, 1600.0));
    return l;
}

// The frames a figure draws, on one displacement scale (--scale or the
// automatic one) and one colour range in a readable unit.
struct Scaled {
    double scale = 1, lo = 1e300, hi = -1e300, factor = 1;
    std::string unit;
    std::vector<std::vector<double>> values;  // per frame, per cell
    Box box;                                   // of every frame, deformed and not
};
Scaled scaleFrames(const std::vector<VtsGrid>& grids, const std::vector<std::string>& dirs, const PlotOptions& o,
                   const FieldInfo& info) {
    Scaled sc;
    std::vector<const VtsGrid*> gp;
    for (const auto& g : grids) gp.push_back(&g);
    sc.scale = o.scale >= 0 ? o.scale : automaticScale(gp);
    if (o.scale >= 0) {
        // A magnification that draws the largest displacement over 10 domain sizes shows no mesh at all.
        const auto [maxD, size] = extentOf(gp);
        if (o.scale * maxD > 10 * size)
            throw InputError("plot: --scale " + readable(o.scale) + " draws the largest displacement (" + readable(maxD) +
                             " m) " + readable(o.scale * maxD / size) + " times the domain's size; at most 10 (here --scale " +
                             readable(10 * size / maxD) + " or less)");
    }
    for (size_t k = 0; k < grids.size(); ++k) {
        sc.values.push_back(fieldValues(grids[k], o.field, dirs[k]));
        for (double v : sc.values.back()) sc.lo = std::min(sc.lo, v), sc.hi = std::max(sc.hi, v);
        sc.box.add(grids[k], sc.scale);
    }
    std::tie(sc.factor, sc.unit) = scaledUnit(info.unit, std::max(std::abs(sc.lo), std::abs(sc.hi)));
    return sc;
}

// A strip (one side over 20 times the other: a 1.5 m x 0.01 m wall) is
// unreadable as a coloured map; it is drawn as the field along its length
// instead, a line per row of cells (at most 5 rows: the first, the middle and
// the last when there are more).
bool isStrip(const VtsGrid& g) {
    Box b;
    b.add(g, 0.0);
    const double w = b.x1 - b.x0, h = b.y1 - b.y0;
    return std::min(w, h) > 0 && std::max(w, h) > 20 * std::min(w, h);
}

std::string stripFigure(const std::vector<Run>& runs, const std::vector<VtsGrid>& grids, const std::vector<double>& times,
                        const std::vector<bool>& picked, const Scaled& sc, const FieldInfo& info, const std::string& target,
                        const TempDir& tmp, const std::string& format) {
    Box b;
    b.add(grids[0], 0.0);
    const bool alongX = b.x1 - b.x0 >= b.y1 - b.y0;
    const std::string tmpOut = target + ".tmp" + std::to_string(::getpid());
    std::string s = header(format, tmpOut, 1000, 600);
    s += "set grid\nset key outside below center horizontal noenhanced\nset xlabel " + gq(alongX ? "x [m]" : "y [m]") +
         "\nset ylabel " + gq(info.plain + " [" + sc.unit + "]") + " noenhanced\n";
    std::string title = runs[0].scene.title + "\n" + info.plain + " along the strip (cell values, a line per row of cells), ";
    title += runs[0].scene.time.steady ? std::string("static")
                                       : "t = " + readable(times[0], 5) + " s" + (picked[0] ? " (largest displacement)" : "");
    s += "set title " + gq(title) + " noenhanced\n";
    static const char* colours[] = {"#1f5fa8", "#c0392b", "#27864a", "#8e44ad", "#d98a00", "#2c3e50"};
    std::vector<std::string> parts;
    for (size_t k = 0; k < grids.size(); ++k) {
        const VtsGrid& g = grids[k];
        // Rows across the strip's short side: j across x-long strips, i across y-long ones.
        const int n = alongX ? g.ny : g.nx, along = alongX ? g.nx : g.ny;
        std::vector<int> rows;
        if (n <= 5) for (int r = 0; r < n; ++r) rows.push_back(r);
        else rows = {0, n / 2, n - 1};
        for (size_t q = 0; q < rows.size(); ++q) {
            std::ostringstream d;
            d.precision(12);
            for (int a = 0; a < along; ++a) {
                const int i = alongX ? a : rows[q], j = alongX ? rows[q] : a;
                const Vec2 c = 0.25 * (g.nodes[i + (g.nx + 1) * j] + g.nodes[i + 1 + (g.nx + 1) * j] +
                                       g.nodes[i + (g.nx + 1) * (j + 1)] + g.nodes[i + 1 + (g.nx + 1) * (j + 1)]);
                d << (alongX ? c.x() : c.y()) << ' ' << sc.factor * sc.values[k][i + g.nx * j] << '\n';
            }
            const std::string f = tmp.path() + "/strip-" + std::to_string(k) + "-" + std::to_string(q) + ".dat";
            writeFileAtomically(f, d.str());
            const Vec2 c0 = g.nodes[(alongX ? 0 : rows[q]) + (g.nx + 1) * (alongX ? rows[q] : 0)];
            std::string label = (runs.size() > 1 ? formulationLabel(runs[k].scene) + ", " : std::string()) +
                                (alongX ? "row " : "column ") + std::to_string(rows[q] + 1) + " of " + std::to_string(n) +
                                (alongX ? " (y from " + readable(c0.y(), 4) + " m)" : " (x from " + readable(c0.x(), 4) + " m)");
            parts.push_back(gq(f) + " using 1:2 with lines lw 1.5 dt " + std::to_string(int(q) + 1) + " lc rgb '" +
                            colours[k % 6] + "' title " + gq(label));
        }
    }
    s += "plot ";
    for (size_t i = 0; i < parts.size(); ++i) s += (i ? ", \\\n  " : "") + parts[i];
    s += "\n";
    runGnuplot(tmp, s, tmpOut, target);
    return target;
}

std::string fieldFigure(const std::vector<Run>& runs, const PlotOptions& o, const std::string& target, const TempDir& tmp,
                        const std::string& format) {
    const FieldInfo info = fieldInfo(o.field);
    std::vector<VtsGrid> grids;
    std::vector<double> times;
    std::vector<bool> picked;  // the frame of largest displacement (no --time)
    for (size_t i = 0; i < runs.size(); ++i) {
        const Run& r = runs[i];
        const double t = o.times.empty() ? -1.0 : o.times.size() == 1 ? o.times[0] : o.times[i];
        const bool largest = o.times.empty() && !r.scene.time.steady && r.frames.size() > 1;
        const size_t k = largest ? largestFrame(r) : nearestFrame(r, t);
        grids.push_back(readVts(r.dir + "/" + r.frames[k].second));
        times.push_back(r.frames[k].first);
        picked.push_back(largest);
    }
    std::vector<std::string> dirs;
    for (const Run& r : runs) dirs.push_back(r.dir);
    const Scaled sc = scaleFrames(grids, dirs, o, info);
    const double scale = sc.scale, lo = sc.lo, hi = sc.hi, factor = sc.factor;
    const std::string& unit = sc.unit;
    const std::vector<std::vector<double>>& values = sc.values;
    const Box& box = sc.box;
    if (isStrip(grids[0])) return stripFigure(runs, grids, times, picked, sc, info, target, tmp, format);
    // --difference: a last panel with the second run's field minus the first's.
    const bool difference = o.difference;
    if (difference && (runs.size() != 2 || grids[0].nx != grids[1].nx || grids[0].ny != grids[1].ny))
        throw InputError("plot: --difference takes two runs on the same mesh");
    const Layout l = layoutFor(grids[0], grids.size() + (difference ? 1 : 0));
    const std::string tmpOut = target + ".tmp" + std::to_string(::getpid());
    std::string s = header(format, tmpOut, l.w, l.h);
    s += "set view map\nset size ratio -1\nset pm3d map corners2color c1\nset style fill solid\n" + colours(lo, hi, factor);
    s += "set cblabel " + gq(info.label + " [" + unit + "], one colour per cell") + "\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n";
    s += box.ranges() + "set key at screen 0.5, screen 0.05 center center horizontal maxrows 1 noenhanced\n";
    const bool meshLines = grids[0].nx * grids[0].ny <= 4000;
    if (runs.size() > 1) {
        // The panels inside margins that leave the bottom to the legend.
        s += "set multiplot layout " + std::to_string(l.rows) + "," + std::to_string(l.cols) +
             " margins 0.08,0.86,0.14,0.9 spacing 0.1,0.12 title " + gq(info.plain + " of " + runs[0].scene.title) +
             " noenhanced\n";
    }
    auto when = [&](size_t k) {
        return runs[k].scene.time.steady ? std::string("static")
                                         : "t = " + readable(times[k], 5) + " s" + (picked[k] ? " (largest displacement)" : "");
    };
    std::vector<std::string> labels;
    for (size_t k = 0; k < grids.size(); ++k) labels.push_back(k < o.labels.size() ? o.labels[k] : formulationLabel(runs[k].scene));
    for (size_t k = 0; k < grids.size(); ++k) {
        if (k > 0) s += "unset key\n";  // one legend: the first panel's
        // Side by side, one colour bar (the last panel's) for the shared scale.
        if (l.cols > 1 && k + 1 < grids.size()) s += "unset colorbox\n";
        else s += "set colorbox\n";
        const Panel p = writePanel(tmp, "p" + std::to_string(k), grids[k], values[k], scale, factor);
        std::string title = runs.size() > 1 ? labels[k] + ", " + when(k)
                                            : runs[k].scene.title + "\n" + info.plain + ", " + labels[k] + ", " + when(k);
        s += "set title " + gq(title) + " noenhanced\n" + panelPlot(p, scale, meshLines);
    }
    if (difference) {
        std::vector<double> d(values[1].size());
        double dlo = 1e300, dhi = -1e300;
        for (size_t i = 0; i < d.size(); ++i) d[i] = values[1][i] - values[0][i], dlo = std::min(dlo, d[i]), dhi = std::max(dhi, d[i]);
        const auto [dfactor, dunit] = scaledUnit(info.unit, std::max(std::abs(dlo), std::abs(dhi)));
        const Panel p = writePanel(tmp, "diff", grids[1], d, scale, dfactor);
        s += "set colorbox\n" + colours(dlo, dhi, dfactor) + "set cblabel " + gq("difference [" + dunit + "], one colour per cell") + "\nset title " +
             gq(labels[1] + " minus " + labels[0]) + " noenhanced\n" + panelPlot(p, scale, meshLines);
    }
    if (runs.size() > 1) s += "unset multiplot\n";
    runGnuplot(tmp, s, tmpOut, target);
    return target;
}

std::string animation(const Run& r, const PlotOptions& o, const std::string& target, const TempDir& tmp) {
    const FieldInfo info = fieldInfo(o.field);
    if (r.frames.size() < 2)
        throw InputError("plot: an animation needs several field frames; " + r.dir + " has " + std::to_string(r.frames.size()) +
                         " (set output.fields_every)");
    std::vector<size_t> pick;
    const size_t n = r.frames.size(), m = std::min<size_t>(n, std::max(2, o.maxFrames));
    for (size_t k = 0; k < m; ++k) pick.push_back(k * (n - 1) / (m - 1));
    std::vector<VtsGrid> grids;
    for (size_t k : pick) grids.push_back(readVts(r.dir + "/" + r.frames[k].second));
    const Scaled sc = scaleFrames(grids, std::vector<std::string>(grids.size(), r.dir), o, info);
    const double scale = sc.scale, lo = sc.lo, hi = sc.hi, factor = sc.factor;
    const std::string& unit = sc.unit;
    const std::vector<std::vector<double>>& values = sc.values;
    const Box& box = sc.box;
    const Layout l = layoutFor(grids[0], 1);
    const std::string tmpOut = target + ".tmp" + std::to_string(::getpid());
    std::string s = header("gif", tmpOut, std::min(l.w, 900), std::min(l.h, 700));
    s += "set view map\nset size ratio -1\nset pm3d map corners2color c1\n" + colours(lo, hi, factor);
    s += "set cblabel " + gq(info.plain + " [" + unit + "], one colour per cell") + " noenhanced\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n" +
         box.ranges() + "set key at screen 0.5, screen 0.05 center center horizontal maxrows 1 noenhanced\n";
    const bool meshLines = grids[0].nx * grids[0].ny <= 4000;
    for (size_t k = 0; k < grids.size(); ++k) {
        const Panel p = writePanel(tmp, "f" + std::to_string(k), grids[k], values[k], scale, factor);
        s += "set title " + gq(r.scene.title + "\n" + info.plain + ", " + formulationLabel(r.scene) + ", t = " +
                                   number(r.frames[pick[k]].first, 5) + " s") +
             " noenhanced\n" + panelPlot(p, scale, meshLines);
    }
    runGnuplot(tmp, s, tmpOut, target);
    return target;
}

}  // namespace

ProbeTable readProbesCsv(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw InputError("cannot read " + path);
    ProbeTable t;
    std::string line, v;
    std::getline(in, line);
    std::stringstream h(line);
    std::getline(h, v, ',');
    while (std::getline(h, v, ',')) t.names.push_back(v);
    // Strict: every row holds a number for every column, and time does not run back; a torn or
    // edited file is an error naming its line, not a plot of part of it.
    for (long n = 2; std::getline(in, line); ++n) {
        std::stringstream ls(line);
        std::vector<double> row;
        while (std::getline(ls, v, ',')) {
            char* end = nullptr;
            const double x = std::strtod(v.c_str(), &end);
            if (v.empty() || end != v.c_str() + v.size())
                throw InputError(path + ", line " + std::to_string(n) + ": \"" + v +
                                 "\" is not a number (a torn or edited file: rerun the scene)");
            row.push_back(x);
        }
        if (row.size() != t.names.size() + 1)
            throw InputError(path + ", line " + std::to_string(n) + ": " + std::to_string(row.size()) + " values for " +
                             std::to_string(t.names.size() + 1) + " columns (a torn or edited file: rerun the scene)");
        if (!t.rows.empty() && row[0] < t.rows.back()[0])
            throw InputError(path + ", line " + std::to_string(n) + ": t = " + v + " runs back in time");
        t.rows.push_back(row);
    }
    return t;
}

namespace {

std::string probesFigure(const Run& r, const std::string& target, const TempDir& tmp, const std::string& format) {
    if (r.scene.probes.empty()) throw InputError("plot: " + r.dir + "'s scene has no probes");
    const ProbeTable t = readProbesCsv(r.dir + "/probes.csv");
    if (t.rows.empty()) throw InputError("plot: " + r.dir + "/probes.csv has no rows");
    const bool steady = r.scene.time.steady || t.rows.size() == 1;
    // Panels: per probe, its displacements, then (if recorded) its stresses, velocities.
    struct Group { std::string probe, unit; std::vector<std::string> columns; };
    std::vector<Group> groups;
    for (const auto& p : r.scene.probes) {
        for (const char* unit : {"m", "m/s", "Pa"}) {
            Group g{p.name, unit, {}};
            for (const auto& n : t.names)
                if (n.rfind(p.name + "_", 0) == 0 && n.size() > p.name.size() + 1) {
                    const std::string c = n.substr(p.name.size() + 1);
                    if (probeColumnUnit(c) == unit) g.columns.push_back(c);
                }
            if (!g.columns.empty()) groups.push_back(g);
        }
    }
    const std::string data = tmp.path() + "/probes.dat";
    {
        std::ostringstream d;
        d.precision(12);
        for (const auto& row : t.rows) {
            for (size_t i = 0; i < row.size(); ++i) d << (i ? " " : "") << row[i];
            d << '\n';
        }
        writeFileAtomically(data, d.str());
    }
    auto columnIndex = [&](const std::string& name) {
        for (size_t i = 0; i < t.names.size(); ++i)
            if (t.names[i] == name) return static_cast<int>(i) + 2;  // gnuplot columns from 1, t first
        return -1;
    };
    const int rows = static_cast<int>(groups.size());
    const std::string tmpOut = target + ".tmp" + std::to_string(::getpid());
    std::string s = header(format, tmpOut, 1000, std::min(2400, 140 + 330 * rows));
    s += "set multiplot layout " + std::to_string(rows) + ",1 title " + gq(r.scene.title) + " noenhanced\n";
    // A static run's values beside their references, labelled with both and
    // the difference, over the whole width; a time series' legend to the right.
    s += steady ? "set key inside center top horizontal noenhanced\nset grid\nset lmargin at screen 0.09\nset rmargin at screen 0.95\n"
                : "set key outside right top vertical noenhanced\nset grid\nset lmargin at screen 0.09\nset rmargin at screen 0.6\n";
    static const char* colours[] = {"#1f5fa8", "#c0392b", "#27864a", "#8e44ad", "#d98a00", "#2c3e50", "#16a085", "#7f8c8d"};
    for (const Group& g : groups) {
        double maxAbs = 0;
        for (const auto& c : g.columns) {
            const int k = columnIndex(g.probe + "_" + c) - 1;
            for (const auto& row : t.rows) maxAbs = std::max(maxAbs, std::abs(row[k]));
            for (const auto& ref : references(r.scene, *std::find_if(r.scene.probes.begin(), r.scene.probes.end(),
                                                                     [&](const ProbeSpec& p) { return p.name == g.probe; }),
                                              c))
                maxAbs = std::max(maxAbs, std::abs(ref.value));
        }
        const auto [factor, unit] = scaledUnit(g.unit, maxAbs);
        const ProbeSpec& probe = *std::find_if(r.scene.probes.begin(), r.scene.probes.end(),
                                               [&](const ProbeSpec& p) { return p.name == g.probe; });
        s += "set title " + gq("probe \"" + g.probe + "\" at (" + number(probe.point.x(), 6) + ", " +
                                   number(probe.point.y(), 6) + ") m") + " noenhanced\n";
        s += "set ylabel " + gq((g.unit == "Pa" ? "stress [" : g.unit == "m" ? "displacement [" : "velocity [") + unit + "]") + "\n";
        std::vector<std::string> parts;
        int colour = 0;
        if (steady) {
            // One value per column: points at the columns' positions, the references beside.
            std::string tics;
            for (size_t i = 0; i < g.columns.size(); ++i) tics += (i ? ", " : "") + gq(g.columns[i]) + " " + std::to_string(i);
            s += "set xtics (" + tics + ")\nset xrange [-0.5:" + number(g.columns.size() - 0.5) + "]\nset xlabel 'component'\n";
            std::ostringstream pts, refs, labels;
            pts.precision(12), refs.precision(12), labels.precision(12);
            double top = 0, bottom = 0;
            for (size_t i = 0; i < g.columns.size(); ++i) {
                const double v = factor * t.rows.back()[columnIndex(g.probe + "_" + g.columns[i]) - 1];
                pts << i << ' ' << v << '\n';
                std::string text = readable(v, 5) + " " + unit;
                for (const auto& ref : references(r.scene, probe, g.columns[i])) {
                    refs << i << ' ' << factor * ref.value << '\n';
                    text += "\\n" + ref.label + ":\\n" + readable(factor * ref.value, 5) + " " + unit +
                            (ref.value != 0 ? "\\n(computed " + readable(100 * (v / (factor * ref.value) - 1), 3) + "%)" : std::string());
                    top = std::max(top, factor * ref.value), bottom = std::min(bottom, factor * ref.value);
                }
                top = std::max(top, v), bottom = std::min(bottom, v);
                labels << i << " \"" << text << "\"\n";
            }
            // Room above and below the values for their labels.
            const double span = std::max(top - bottom, 1e-300);
            // The labels in a row above every marker.
            s += "set yrange [" + number(bottom - 0.15 * span, 8) + ":" + number(top + 0.9 * span, 8) + "]\n";
            const std::string lf = tmp.path() + "/labels-" + g.probe + g.unit + ".dat";
            writeFileAtomically(lf, labels.str());
            const std::string pf = tmp.path() + "/pts-" + g.probe + g.unit + ".dat", rf = tmp.path() + "/refs-" + g.probe + g.unit + ".dat";
            writeFileAtomically(pf, pts.str());
            writeFileAtomically(rf, refs.str() + "\n");
            parts.push_back(gq(pf) + " using 1:2 with points pt 7 ps 1.6 lc rgb '#1f5fa8' title 'computed'");
            if (!refs.str().empty()) parts.push_back(gq(rf) + " using 1:2 with points pt 2 ps 2.2 lw 2 lc rgb '#c0392b' title 'analytic'");
            parts.push_back(gq(lf) + " using 1:(" + number(top + 0.5 * span, 12) + "):2 with labels center font ',9' notitle");
        } else {
            s += "unset xtics\nset xtics\nset autoscale x\nset autoscale y\nset xlabel 't [s]'\n";
            for (const auto& c : g.columns) {
                const char* col = colours[colour++ % 8];
                parts.push_back(gq(data) + " using 1:($" + std::to_string(columnIndex(g.probe + "_" + c)) + "*" +
                                number(factor, 17) + ") with lines lw 1.5 lc rgb '" + col + "' title " + gq(c));
                // References dashed (data solid), each its own dash: δ dashed, 2δ dotted.
                int dash = 2;
                for (const auto& ref : references(r.scene, probe, c))
                    parts.push_back(number(factor * ref.value, 12) + " with lines dt " + std::to_string(dash++) + " lw 1.5 lc rgb '" +
                                    col + "' title " + gq(c + ": " + ref.label));
            }
        }
        s += "plot ";
        for (size_t i = 0; i < parts.size(); ++i) s += (i ? ", \\\n  " : "") + parts[i];
        s += "\n";
    }
    s += "unset multiplot\n";
    runGnuplot(tmp, s, tmpOut, target);
    return target;
}

}  // namespace

std::vector<std::string> plotRuns(const PlotOptions& o) {
    if (o.runs.empty()) throw InputError("plot: no run directory given (see unifsi --help)");
    if (o.kind != "field" && o.kind != "probes" && o.kind != "animation" && o.kind != "all")
        throw InputError("plot: --kind " + o.kind + ": must be field, probes, animation or all");
    if (o.format != "png" && o.format != "svg") throw InputError("plot: --format " + o.format + ": must be png or svg");
    fieldInfo(o.field);  // an unknown field is refused before anything is read
    if (o.labels.size() > o.runs.size()) throw InputError("plot: more --label than run directories");
    if (o.times.size() > 1 && o.times.size() != o.runs.size())
        throw InputError("plot: --time: give one time, or one per run directory (" + std::to_string(o.runs.size()) + ")");
    std::vector<Run> runs;
    for (const auto& d : o.runs) runs.push_back(loadRun(d));
    const bool several = runs.size() > 1;
    if (several && (o.kind == "probes" || o.kind == "animation"))
        throw InputError("plot: --kind " + o.kind + " takes one run directory (several are drawn side by side with --kind field)");
    const TempDir tmp;
    std::vector<std::string> written;
    // Where: --out is the file for one kind, the directory for all; else RUN/plots/.
    const bool toDir = o.kind == "all" || o.out.empty();
    const std::string dir = o.out.empty() ? runs[0].dir + "/plots" : o.kind == "all" ? o.out : "";
    if (toDir) makeDirectories(dir);
    auto target = [&](const std::string& name, const std::string& ext) {
        return toDir ? dir + "/" + name + "." + ext : o.out;
    };
    std::string format = o.format;
    if (!toDir && o.out.size() > 4 && o.out.substr(o.out.size() - 4) == ".svg") format = "svg";
    const std::string base = several ? "compare-" + o.field : o.field;
    auto done = [&](const std::string& f) {
        written.push_back(f);
        if (!o.quiet) std::fprintf(stderr, "unifsi: wrote %s\n", f.c_str());
    };
    if (o.kind == "field" || o.kind == "all") done(fieldFigure(runs, o, target(base, format), tmp, format));
    if (o.kind == "probes" || (o.kind == "all" && !several && !runs[0].scene.probes.empty()))
        done(probesFigure(runs[0], target("probes", format), tmp, format));
    if (o.kind == "animation" || (o.kind == "all" && !several && runs[0].frames.size() > 1))
        done(animation(runs[0], o, target(o.field, "gif"), tmp));
    return written;
}

}  // namespace unifsi
