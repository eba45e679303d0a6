// The field output and the pictures: the VTK frames read back by VTK itself
// (python3-vtk9, tests/read_vts.py) against fields.csv and the mesh, the node
// displacement against an exact linear field, the polar probe components
// against Lame, probes on symmetry and fixed sides, and `unifsi plot`.
#include "beam_scene.hpp"
#include "io/fields.hpp"
#include "lame.hpp"
#include "io/output.hpp"
#include "run/run.hpp"
#include "catch.hpp"
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace unifsi;
namespace fs = std::filesystem;

namespace {

// Runs a scene as the program does (frames written as it goes) into dir.
RunResult runInto(const json& scene, const std::string& dir) {
    Scene s = parseScene(scene);
    ResultDir out(dir);
    RunResult r = runScene(s, false, &out);
    writeResults(out, s, r);
    return r;
}

// What VTK's reader sees: tests/read_vts.py's output, by line kind.
struct VtkView {
    int frames = 0;
    std::vector<double> times;                           // per frame, from the .pvd
    std::vector<double> timeValues;                      // per frame, the file's TimeValue
    std::vector<std::map<std::string, std::vector<std::vector<double>>>> cells;  // frame -> array -> cell -> comps
    std::vector<std::vector<std::vector<double>>> points, pointD;               // frame -> point -> xyz
    std::vector<std::string> dims;
};

std::vector<double> numbers(const std::string& text) {
    std::istringstream s(text);
    std::vector<double> v;
    for (std::string w; s >> w;) v.push_back(std::stod(w));
    return v;
}

VtkView readWithVtk(const std::string& pvd) {
    const std::string cmd = "/usr/bin/python3 ../tests/read_vts.py " + pvd + " 2>&1";
    FILE* p = ::popen(cmd.c_str(), "r");
    REQUIRE(p);
    std::string out;
    char buf[65536];
    for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    const int rc = ::pclose(p);
    INFO(out.substr(0, 400));
    REQUIRE(rc == 0);
    VtkView v;
    std::istringstream in(out);
    for (std::string line; std::getline(in, line);) {
        const size_t colon = line.find(": ");
        if (line.rfind("frames ", 0) == 0) v.frames = std::stoi(line.substr(7));
        else if (line.rfind("frame ", 0) == 0) {
            v.times.push_back(std::stod(line.substr(line.find("t=") + 2)));
            v.dims.push_back(line.substr(line.find("dims=") + 5));
            v.cells.emplace_back();
            v.points.emplace_back();
            v.pointD.emplace_back();
        } else if (line.rfind("time ", 0) == 0) v.timeValues.push_back(std::stod(line.substr(5)));
        else if (line.rfind("point D ", 0) == 0) v.pointD.back().push_back(numbers(line.substr(colon + 2)));
        else if (line.rfind("node ", 0) == 0) v.points.back().push_back(numbers(line.substr(colon + 2)));
        else if (line.rfind("cell ", 0) == 0) {
            const std::string name = line.substr(5, line.find(' ', 5) - 5);
            v.cells.back()[name].push_back(numbers(line.substr(colon + 2)));
        }
    }
    return v;
}

// fields.csv by column (comment and blank lines skipped).
std::map<std::string, std::vector<double>> readCsv(const std::string& path, std::string* comment = nullptr) {
    std::ifstream in(path);
    REQUIRE(in);
    std::vector<std::string> names;
    std::map<std::string, std::vector<double>> cols;
    for (std::string line; std::getline(in, line);) {
        if (line.empty()) continue;
        if (line[0] == '#') {
            if (comment) *comment = line;
            continue;
        }
        std::stringstream s(line);
        std::string w;
        if (names.empty()) {
            while (std::getline(s, w, ',')) names.push_back(w);
            continue;
        }
        for (size_t k = 0; std::getline(s, w, ','); ++k) cols[names.at(k)].push_back(std::stod(w));
    }
    return cols;
}

// Every cell array of VTK's last frame equals fields.csv's column, bit for
// bit (17 digits round-trip a double); the points are the mesh's nodes.
void compareWithCsv(const VtkView& v, const std::string& csv, const Mesh& mesh) {
    const auto cols = readCsv(csv);
    const auto& last = v.cells.back();
    int compared = 0;
    for (const auto& [name, values] : last) {
        REQUIRE(static_cast<int>(values.size()) == mesh.nCells());
        for (int i = 0; i < mesh.nCells(); ++i) {
            if (name == "D" || name == "U") {
                CHECK(values[i][0] == cols.at(name + "x")[i]);
                CHECK(values[i][1] == cols.at(name + "y")[i]);
                CHECK(values[i][2] == 0.0);
            } else {
                CHECK(values[i][0] == cols.at(name)[i]);
            }
        }
        compared += name == "D" || name == "U" ? 2 : 1;
    }
    // Every column of fields.csv but the centroid is in the VTK file.
    CHECK(compared == static_cast<int>(cols.size()) - 2);
    const auto& pts = v.points.back();
    REQUIRE(static_cast<int>(pts.size()) == (mesh.nx() + 1) * (mesh.ny() + 1));
    for (int j = 0; j <= mesh.ny(); ++j)
        for (int i = 0; i <= mesh.nx(); ++i) {
            const auto& p = pts[i + (mesh.nx() + 1) * j];
            CHECK(p[0] == mesh.node(i, j).x());
            CHECK(p[1] == mesh.node(i, j).y());
        }
    CHECK(v.dims.back() == std::to_string(mesh.nx() + 1) + "x" + std::to_string(mesh.ny() + 1) + "x1");
}

int shell(const std::string& cmd) {
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

std::string head(const std::string& path, size_t n) {
    std::ifstream in(path, std::ios::binary);
    std::string s(n, '\0');
    in.read(&s[0], n);
    return s.substr(0, in.gcount());
}

json cylinder(int nr) {
    std::ifstream in("../studies/scenes/cylinder.json");
    json j = json::parse(in);
    j["mesh"]["nx"] = nr;
    j["mesh"]["ny"] = 2 * nr;
    return j;
}

}  // namespace

TEST_CASE("VTK frames: VTK reads every frame of a velocity-pressure beam, the times are the output times, the last "
          "frame equals fields.csv", "[fields][vtk]") {
    json j = test::beamScene(16, 4, "strain", 0.05);  // 500 steps of 1e-4 s
    j["formulation"] = "velocity-pressure";
    j["pressure_bc"] = "traction-balance";
    j["output"] = {{"fields_every", 120}};
    j["probes"] = json::array();
    const RunResult r = runInto(j, "fields-vp");
    REQUIRE(r.steps == 500);
    const VtkView v = readWithVtk("fields-vp/fields.pvd");
    // Steps 0, 120, 240, 360, 480 and the final 500.
    REQUIRE(v.frames == 6);
    REQUIRE(r.frames == 6);
    const std::vector<long> steps = {0, 120, 240, 360, 480, 500};
    for (int k = 0; k < 6; ++k) {
        CHECK(v.times[k] == Approx(steps[k] * 1e-4).margin(1e-12));
        CHECK(v.timeValues[k] == v.times[k]);
        CHECK(v.cells[k].count("U") == 1);  // the velocity-pressure unknowns
        CHECK(v.cells[k].count("p") == 1);
        CHECK(v.cells[k].count("vonmises") == 1);
    }
    const Mesh mesh = buildMesh(parseScene(j).mesh);
    compareWithCsv(v, "fields-vp/fields.csv", mesh);
    // The fixed side's nodes carry its displacement exactly (zero).
    for (int jj = 0; jj <= mesh.ny(); ++jj) {
        const auto& d = v.pointD.back()[(mesh.nx() + 1) * jj];
        CHECK(d[0] == 0.0);
        CHECK(d[1] == 0.0);
    }
    // fields.csv: units in its first line, a blank line after each of the ny grid rows.
    std::string comment;
    readCsv("fields-vp/fields.csv", &comment);
    CHECK(comment.find("sxx [Pa]") != std::string::npos);
    CHECK(comment.find("Ux [m/s]") != std::string::npos);
    std::ifstream in("fields-vp/fields.csv");
    int blank = 0, rows = 0;
    for (std::string line; std::getline(in, line);) (line.empty() ? blank : rows) += 1;
    CHECK(blank == mesh.ny());
    CHECK(rows == mesh.nCells() + 2);
}

TEST_CASE("VTK frames: the annulus's polar components, read by VTK, equal fields.csv; a rerun replaces the frames",
          "[fields][vtk]") {
    json j = cylinder(8);
    j["output"] = {{"fields_every", 1}};  // static: the final frame only
    runInto(j, "fields-annulus");
    const VtkView v = readWithVtk("fields-annulus/fields.pvd");
    REQUIRE(v.frames == 1);
    for (const char* name : {"Dr", "Dt", "srr", "stt", "srt"}) CHECK(v.cells[0].count(name) == 1);
    compareWithCsv(v, "fields-annulus/fields.csv", buildMesh(parseScene(j).mesh));
    // The previous run's frames do not survive a new run into the same directory.
    std::ofstream("fields-annulus/fields/step_0000000777.vts") << "stale";
    runInto(j, "fields-annulus");
    CHECK(!fs::exists("fields-annulus/fields/step_0000000777.vts"));
    CHECK(readPvd("fields-annulus/fields.pvd").size() == 1);
}

TEST_CASE("node displacements: exact for a linear field (a bar in uniaxial tension), on skewed cells too", "[fields]") {
    // Exact: u = s0 x / E', v = -nu' s0 y / E'; symmetry on the left and bottom,
    // the end traction s0 on the right, free on top.
    for (double skew : {0.0, 0.05}) {
        json j = {{"formulation", "displacement"},
                  {"mesh", {{"type", "rectangle"}, {"length", 2.0}, {"height", 0.5}, {"nx", 10}, {"ny", 4}, {"skew", skew}}},
                  {"material", {{"E", 2e11}, {"nu", 0.3}, {"rho", 7800}}},
                  {"plane", "stress"},
                  {"boundaries",
                   {{"left", {{"type", "symmetry"}}},
                    {"right", {{"type", "traction"}, {"traction", {1e8, 0}}}},
                    {"bottom", {{"type", "symmetry"}}},
                    {"top", {{"type", "traction"}, {"traction", {0, 0}}}}}},
                  {"time", {{"scheme", "static"}}},
                  {"solver", {{"strategy", "coupled"}}}};
        runInto(j, "fields-bar");
        const VtsGrid g = readVts("fields-bar/" + readPvd("fields-bar/fields.pvd").back().second);
        const double umax = 1e8 * 2.0 / 2e11;
        double worst = 0;
        for (size_t k = 0; k < g.nodes.size(); ++k) {
            const Vec2 x = g.nodes[k], exact(1e8 * x.x() / 2e11, -0.3 * 1e8 * x.y() / 2e11);
            worst = std::max(worst, (g.frame.nodeD[k] - exact).norm());
        }
        // On orthogonal cells the solution itself is exact to round-off, and so
        // must the nodes be; on skewed ones the cells carry a discretisation
        // error, and the nodes may not add to it.
        const auto cols = readCsv("fields-bar/fields.csv");
        double cellWorst = 0;
        for (size_t i = 0; i < cols.at("x").size(); ++i)
            cellWorst = std::max(cellWorst, std::hypot(cols.at("Dx")[i] - 1e8 * cols.at("x")[i] / 2e11,
                                                       cols.at("Dy")[i] + 0.3 * 1e8 * cols.at("y")[i] / 2e11));
        INFO("skew " << skew << ": worst node error " << worst << " m, worst cell error " << cellWorst << " m, on " << umax << " m");
        if (skew == 0) CHECK(worst < 1e-9 * umax);
        else CHECK(worst < 1.5 * cellWorst);
    }
}

TEST_CASE("probes: polar components on the annulus against Lame, converging with the mesh", "[fields][probes]") {
    // Points inside the wall, off the cell centres: r = 1.3 and 1.7 at 30 degrees.
    const double th = M_PI / 6;
    json probes = json::array();
    for (double r : {1.3, 1.7})
        probes.push_back({{"name", "r" + std::to_string(int(r * 10))}, {"point", {r * std::cos(th), r * std::sin(th)}},
                          {"quantity", {"D", "sigma", "p"}}});
    const analytic::LameCylinder lame(1.0, 1.0, 1e6, 4e9, 0.3);
    double previous = 0;
    for (int nr : {16, 32}) {
        json j = cylinder(nr);
        j["probes"] = probes;
        const RunResult r = runScene(parseScene(j), false);
        double worst = 0;
        for (const auto& p : r.probes) {
            const double rad = p.point.norm();
            auto col = [&](const char* c) {
                const size_t k = std::find(p.columns.begin(), p.columns.end(), c) - p.columns.begin();
                REQUIRE(k < p.columns.size());
                return p.series[k].back();
            };
            const double P = 1e6, U = lame.radialDisplacement(1.0);
            const double e[] = {std::abs(col("Dr") - lame.radialDisplacement(rad)) / U, std::abs(col("Dt")) / U,
                                std::abs(col("srr") - lame.sigmaRR(rad)) / P, std::abs(col("stt") - lame.sigmaTT(rad)) / P,
                                std::abs(col("srt")) / P, std::abs(col("szz") - lame.sigmaZZ(rad)) / P,
                                std::abs(col("p") - lame.solidPressure(rad)) / P};
            for (double x : e) worst = std::max(worst, x);
            // The Cartesian components are the polar ones turned back.
            const double c = std::cos(th), s = std::sin(th);
            CHECK(col("sxx") == Approx(col("srr") * c * c + col("stt") * s * s - 2 * col("srt") * s * c).epsilon(1e-9));
        }
        INFO(nr << "x" << 2 * nr << ": worst error " << worst << " of the internal pressure (or of u_r(a))");
        // The cylinder study measures cell errors of a few 1e-3 of p on 16x32 (reports/cylinder/).
        CHECK(worst < (nr == 16 ? 1e-2 : 4e-3));
        if (nr == 32) CHECK(worst < previous / 2.5);  // second order: 4x, at least 2.5x
        previous = worst;
    }
}

TEST_CASE("probes on a symmetry plane report zero normal displacement, on a fixed side the prescribed one",
          "[fields][probes]") {
    json j = cylinder(8);
    j["probes"] = {{{"name", "xaxis"}, {"point", {1.37, 0.0}}}, {{"name", "yaxis"}, {"point", {0.0, 1.61}}}};
    const RunResult r = runScene(parseScene(j), false);
    CHECK(r.probes[0].values.back().y() == 0.0);  // on y = 0: no y displacement
    // On x = 0 (the arc's end at 90 degrees, whose nodes are at x = r cos(pi/2) ~ 1e-16 r):
    // round-off of the face normal only.
    CHECK(std::abs(r.probes[1].values.back().x()) < 1e-14 * r.probes[1].values.back().norm());
    CHECK(r.probes[0].values.back().x() > 0);     // the wall expands
    json b = test::beamScene(8, 2, "stress", 0.01);
    b["probes"] = {{{"name", "root"}, {"point", {0.0, 1.3}}}};
    const RunResult rb = runScene(parseScene(b), false);
    CHECK(rb.probes[0].values.back().norm() == 0.0);
}

TEST_CASE("unifsi plot: field maps, probe series and an animation for a beam; side by side; bad options refused",
          "[fields][plot]") {
    json j = test::beamScene(16, 4, "strain", 0.05);
    j["output"] = {{"fields_every", 100}};
    j["probes"] = {{{"name", "tip"}, {"point", {20, 0}}, {"quantity", {"D", "sigma"}}}};
    j["solver"] = {{"strategy", "coupled"}};
    runInto(j, "plot-beam");
    json v = j;
    v["formulation"] = "velocity-pressure";
    v["pressure_bc"] = "traction-balance";
    runInto(v, "plot-beam-vp");
    fs::remove_all("plot-beam/plots");
    REQUIRE(shell("./unifsi plot plot-beam --field sxx --quiet") == 0);
    CHECK(head("plot-beam/plots/sxx.png", 8) == "\x89PNG\r\n\x1a\n");
    CHECK(head("plot-beam/plots/probes.png", 8) == "\x89PNG\r\n\x1a\n");
    CHECK(head("plot-beam/plots/sxx.gif", 6) == "GIF89a");
    REQUIRE(shell("./unifsi plot plot-beam plot-beam-vp --kind field --field vonmises --format svg --out plot-beam/cmp.svg --quiet") == 0);
    CHECK(head("plot-beam/cmp.svg", 200).find("<svg") != std::string::npos);
    REQUIRE(shell("./unifsi plot plot-beam-vp --kind field --field p --time 0.02 --scale 100 --out plot-beam/p.png --quiet") == 0);
    CHECK(fs::file_size("plot-beam/p.png") > 10000);
    // The cylinder's probes (a static run) and its hoop stress.
    json c = cylinder(8);
    c["probes"] = {{{"name", "mid"}, {"point", {1.2, 0.7}}, {"quantity", {"sigma"}}}};
    runInto(c, "plot-cylinder");
    REQUIRE(shell("./unifsi plot plot-cylinder --field stt --quiet") == 0);
    CHECK(fs::exists("plot-cylinder/plots/stt.png"));
    CHECK(fs::exists("plot-cylinder/plots/probes.png"));
    CHECK(!fs::exists("plot-cylinder/plots/stt.gif"));  // one frame: no animation
    // Refused, with exit status 2 and nothing written: an unknown field, a
    // field the run does not have, a directory without a run, an animation of one frame.
    CHECK(shell("./unifsi plot plot-beam --field sigma --out plot-beam/x.png 2> /dev/null") == 2);
    CHECK(shell("./unifsi plot plot-beam --kind field --field srr --out plot-beam/x.png 2> /dev/null") == 2);
    CHECK(shell("./unifsi plot plot-nothing-here 2> /dev/null") == 2);
    CHECK(shell("./unifsi plot plot-cylinder --kind animation --out plot-beam/x.gif 2> /dev/null") == 2);
    CHECK(shell("./unifsi plot plot-beam --scale -1 2> /dev/null") == 2);
    CHECK(!fs::exists("plot-beam/x.png"));
    CHECK(!fs::exists("plot-beam/x.gif"));
}
