// A field picture shows its data: `unifsi plot` renders a field of known
// cell values to SVG, the picture is read back, and every cell's quadrangle
// must carry the colour the palette gives that cell's own value (issue 37:
// each cell used to be painted with its upper-right neighbour's value).
//
// The cells are the first nx*ny polygons of the SVG (gnuplot draws the pm3d
// surface before the colour box); on an undeformed rectangle each is an
// axis-aligned box, and its centre's place in the mesh's bounding box gives
// its (i, j). The expected colour is computed here from the palette the
// figure declares (solver/plot/plot.cpp, colours(): linear in RGB between the
// defined colours over the colour range), independently of gnuplot.
#include "beam_scene.hpp"
#include "io/fields.hpp"
#include "io/output.hpp"
#include "plot/plot.hpp"
#include "run/run.hpp"
#include "catch.hpp"
#include <array>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

using namespace unifsi;
namespace fs = std::filesystem;

namespace {

// After a test wrote a run's file itself (a known field, a torn line): its
// summary.json records the file as it now is, so that plot's own readers
// (not the checksum check, tested in test_studies.cpp) meet the content.
void reRecord(const std::string& dir) {
    const std::string path = dir + "/summary.json";
    std::ifstream in(path);
    json j = json::parse(in);
    in.close();
    for (auto& [name, rec] : j["files"].items()) {
        std::ifstream f(dir + "/" + name, std::ios::binary);
        std::stringstream t;
        t << f.rdbuf();
        rec = {{"bytes", t.str().size()}, {"fnv1a64", fileChecksum(t.str())}};
    }
    for (const char* name : {"fields/known.vts"})
        if (fs::exists(dir + "/" + name) && !j["files"].contains(name)) {
            std::ifstream f(dir + "/" + name, std::ios::binary);
            std::stringstream t;
            t << f.rdbuf();
            j["files"][name] = {{"bytes", t.str().size()}, {"fnv1a64", fileChecksum(t.str())}};
        }
    j.erase("checksum");
    j["checksum"] = fileChecksum(j.dump());
    writeFileAtomically(path, j.dump(2) + "\n");
}


using Rgb = std::array<double, 3>;

Rgb hex(const char* h) {
    const unsigned v = std::stoul(std::string(h + 1), nullptr, 16);
    return {double(v >> 16 & 255), double(v >> 8 & 255), double(v & 255)};
}

// The palette's colour at fraction f of the colour range.
Rgb paletteAt(const std::vector<std::pair<double, Rgb>>& stops, double f) {
    f = std::clamp(f, 0.0, 1.0);
    for (size_t k = 1; k < stops.size(); ++k)
        if (f <= stops[k].first) {
            const double w = (f - stops[k - 1].first) / (stops[k].first - stops[k - 1].first);
            Rgb c;
            for (int ch = 0; ch < 3; ++ch) c[ch] = (1 - w) * stops[k - 1].second[ch] + w * stops[k].second[ch];
            return c;
        }
    return stops.back().second;
}

struct Polygon {
    Rgb fill;
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
};

std::vector<Polygon> svgPolygons(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string svg = ss.str();
    static const std::regex poly(R"(<polygon fill = 'rgb\(\s*(\d+),\s*(\d+),\s*(\d+)\)' points = '([^']*)')");
    std::vector<Polygon> out;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), poly); it != std::sregex_iterator(); ++it) {
        Polygon p;
        p.fill = {std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3])};
        std::istringstream pts((*it)[4].str());
        std::string xy;
        while (pts >> xy) {
            const double x = std::stod(xy.substr(0, xy.find(','))), y = std::stod(xy.substr(xy.find(',') + 1));
            p.x0 = std::min(p.x0, x), p.x1 = std::max(p.x1, x), p.y0 = std::min(p.y0, y), p.y1 = std::max(p.y1, y);
        }
        out.push_back(p);
    }
    return out;
}

// A run of the beam scene on nx x ny cells whose final frame is replaced by
// one with the given sxx per cell (index i + nx j) and no displacement.
void fakeRun(const std::string& dir, int nx, int ny, const std::vector<double>& sxx) {
    json j = test::beamScene(nx, ny, "stress", 1e-3);
    j["time"] = {{"scheme", "static"}};
    Scene s = parseScene(j);
    {
        ResultDir out(dir);
        RunResult r = runScene(s, false, &out);
        writeResults(out, s, r);
    }
    const Mesh mesh = buildMesh(s.mesh);
    FieldFrame f;
    f.cells.push_back({"sxx", "Pa", sxx});
    f.nodeD.assign((nx + 1) * (ny + 1), Vec2(0, 0));
    writeFileAtomically(dir + "/fields/known.vts", vtsText(mesh, f));
    writeFileAtomically(dir + "/fields.pvd", pvdText(pvdEntry(0.0, "fields/known.vts")));
    reRecord(dir);
}

// Renders dir's sxx to SVG and checks every cell's colour: returns the number
// of cells whose colour is off by more than 3 (of 255) in a channel.
int wrongCells(const std::string& dir, int nx, int ny, const std::vector<double>& sxx,
               const std::vector<std::pair<double, Rgb>>& stops, double lo, double hi) {
    PlotOptions o;
    o.runs = {dir};
    o.kind = "field";
    o.field = "sxx";
    o.format = "svg";
    o.out = dir + "/sxx.svg";
    o.quiet = true;
    plotRuns(o);
    const std::vector<Polygon> all = svgPolygons(o.out);
    REQUIRE(all.size() >= size_t(nx * ny));
    const std::vector<Polygon> cells(all.begin(), all.begin() + nx * ny);
    double X0 = 1e300, X1 = -1e300, Y0 = 1e300, Y1 = -1e300;
    for (const Polygon& p : cells) X0 = std::min(X0, p.x0), X1 = std::max(X1, p.x1), Y0 = std::min(Y0, p.y0), Y1 = std::max(Y1, p.y1);
    std::vector<int> seen(nx * ny, 0);
    int wrong = 0;
    for (const Polygon& p : cells) {
        const int i = int(((p.x0 + p.x1) / 2 - X0) / (X1 - X0) * nx);
        const int jj = int((Y1 - (p.y0 + p.y1) / 2) / (Y1 - Y0) * ny);  // SVG's y points down
        REQUIRE(i >= 0);
        REQUIRE(i < nx);
        REQUIRE(jj >= 0);
        REQUIRE(jj < ny);
        ++seen[i + nx * jj];
        const Rgb want = paletteAt(stops, (sxx[i + nx * jj] - lo) / (hi - lo));
        bool ok = true;
        for (int ch = 0; ch < 3; ++ch) ok = ok && std::abs(p.fill[ch] - want[ch]) <= 3;
        if (!ok) {
            ++wrong;
            UNSCOPED_INFO("cell (" << i << ", " << jj << ") value " << sxx[i + nx * jj] << ": drawn rgb(" << p.fill[0] << ", "
                                   << p.fill[1] << ", " << p.fill[2] << "), its value's colour rgb(" << want[0] << ", " << want[1]
                                   << ", " << want[2] << ")");
        }
    }
    for (int k = 0; k < nx * ny; ++k) CHECK(seen[k] == 1);  // every cell drawn once: the polygons are the cells
    return wrong;
}

}  // namespace

TEST_CASE("unifsi plot: every cell is drawn in its own value's colour (SVG read back)", "[plot]") {
    const int nx = 5, ny = 4;
    const std::vector<std::pair<double, Rgb>> diverging = {
        {0, hex("#2140a8")}, {0.25, hex("#6fa0e0")}, {0.5, hex("#f7f7f7")}, {0.75, hex("#f08060")}, {1, hex("#a81b1b")}};
    const std::vector<std::pair<double, Rgb>> sequential = {
        {0, hex("#fcfdbf")}, {0.3, hex("#fc8961")}, {0.6, hex("#b73779")}, {1, hex("#1a0c40")}};

    SECTION("bending: rows of both signs with a ramp along x, every cell a value of its own") {
        std::vector<double> v(nx * ny);
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) v[i + nx * j] = (j - 1.5) * 1e6 + i * 1.2e5;
        double m = 0;
        for (double x : v) m = std::max(m, std::abs(x));
        fakeRun("plot-pixels-ramp", nx, ny, v);
        CHECK(wrongCells("plot-pixels-ramp", nx, ny, v, diverging, -m, m) == 0);
    }
    SECTION("a single hot cell, on its own and in its place") {
        std::vector<double> v(nx * ny, 0.0);
        v[3 + nx * 1] = 2e6;
        fakeRun("plot-pixels-hot", nx, ny, v);
        CHECK(wrongCells("plot-pixels-hot", nx, ny, v, sequential, 0, 2e6) == 0);
    }
}

TEST_CASE("unifsi plot: numbers as a person writes them (a magnification of 1000 is x1000, not x1e+03)", "[plot]") {
    std::vector<double> v(20, 1e6);
    fakeRun("plot-pixels-scale", 5, 4, v);
    PlotOptions o;
    o.runs = {"plot-pixels-scale"};
    o.kind = "field";
    o.field = "sxx";
    o.format = "svg";
    o.scale = 1000;
    o.out = "plot-pixels-scale/sxx.svg";
    o.quiet = true;
    plotRuns(o);
    std::ifstream in(o.out);
    std::stringstream ss;
    ss << in.rdbuf();
    CHECK(ss.str().find("displacement ×1000") != std::string::npos);
    CHECK(ss.str().find("e+03") == std::string::npos);
}

TEST_CASE("unifsi plot refuses what would draw nothing true: a torn probes.csv, a time outside the run, a huge --scale",
          "[plot][input]") {
    std::vector<double> v(20, 1e6);
    fakeRun("plot-pixels-bad", 5, 4, v);
    PlotOptions o;
    o.runs = {"plot-pixels-bad"};
    o.quiet = true;
    o.out = "plot-pixels-bad/x.png";
    o.kind = "field";
    o.times = {1e9};
    CHECK_THROWS_WITH(plotRuns(o), Contains("--time") && Contains("frames span"));
    o.times.clear();
    o.scale = 1e308;
    // The fake frame has no displacement: a real one is needed for the bound. Its static run's own frame is.
    writeFileAtomically("plot-pixels-bad/fields.pvd", pvdText(pvdEntry(0.0, "fields/step_0000000000.vts")));
    reRecord("plot-pixels-bad");
    CHECK_THROWS_WITH(plotRuns(o), Contains("--scale") && Contains("at most 10"));
    o.scale = -1;
    o.kind = "probes";
    {
        std::ifstream in("plot-pixels-bad/probes.csv");
        std::stringstream ss;
        ss << in.rdbuf();
        std::string text = ss.str();
        writeFileAtomically("plot-pixels-bad/probes.csv", text.substr(0, text.find('\n') + 1) + "0,1.5,abc\n");
        reRecord("plot-pixels-bad");
    }
    CHECK_THROWS_WITH(plotRuns(o), Contains("probes.csv, line 2") && Contains("torn or edited"));
    CHECK(!fs::exists("plot-pixels-bad/x.png"));
}
