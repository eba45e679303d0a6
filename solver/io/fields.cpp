#include "io/fields.hpp"
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

namespace unifsi {

const FieldColumn* FieldFrame::find(const std::string& name) const {
    for (const auto& c : cells)
        if (c.name == name) return &c;
    return nullptr;
}

double outOfPlaneStress(Plane plane, const Tensor2& s, double p) { return plane == Plane::strain ? -3.0 * p - s.trace() : 0.0; }

double vonMises(const Tensor2& s, double szz) {
    const double a = s(0, 0) - s(1, 1), b = s(1, 1) - szz, c = szz - s(0, 0);
    return std::sqrt(0.5 * (a * a + b * b + c * c) + 3.0 * s(0, 1) * s(0, 1));
}

Polar polarStress(const Tensor2& s, double theta) {
    const double c = std::cos(theta), n = std::sin(theta);
    return {s(0, 0) * c * c + s(1, 1) * n * n + 2 * s(0, 1) * n * c, s(0, 0) * n * n + s(1, 1) * c * c - 2 * s(0, 1) * n * c,
            (s(1, 1) - s(0, 0)) * n * c + s(0, 1) * (c * c - n * n)};
}

FieldFrame fieldFrame(const Mesh& mesh, const Elasticity& mat, const Formulation& form, const Constraints& sides,
                      bool polar, long step, const Materials* media) {
    const int n = mesh.nCells();
    const std::vector<Tensor2> sig = form.stress();
    const std::vector<double> p = form.pressure();
    const VectorField& D = form.displacement();
    FieldFrame fr;
    fr.step = step;
    fr.t = form.time();
    auto column = [&](const char* name, const char* unit, auto&& value) {
        FieldColumn c{name, unit, std::vector<double>(n)};
        for (int i = 0; i < n; ++i) c.values[i] = value(i);
        fr.cells.push_back(std::move(c));
    };
    auto szz = [&](int i) { return outOfPlaneStress(mat.plane, sig[i], p[i]); };
    column("Dx", "m", [&](int i) { return D.cells[i].x(); });
    column("Dy", "m", [&](int i) { return D.cells[i].y(); });
    if (const VectorField* U = form.velocity()) {
        column("Ux", "m/s", [&](int i) { return U->cells[i].x(); });
        column("Uy", "m/s", [&](int i) { return U->cells[i].y(); });
    }
    column("sxx", "Pa", [&](int i) { return sig[i](0, 0); });
    column("syy", "Pa", [&](int i) { return sig[i](1, 1); });
    column("sxy", "Pa", [&](int i) { return sig[i](0, 1); });
    column("szz", "Pa", szz);
    column("p", "Pa", [&](int i) { return p[i]; });
    column("vonmises", "Pa", [&](int i) { return vonMises(sig[i], szz(i)); });
    if (polar) {
        auto theta = [&](int i) { return std::atan2(mesh.C[i].y(), mesh.C[i].x()); };
        column("Dr", "m", [&](int i) { return D.cells[i].x() * std::cos(theta(i)) + D.cells[i].y() * std::sin(theta(i)); });
        column("Dt", "m", [&](int i) { return -D.cells[i].x() * std::sin(theta(i)) + D.cells[i].y() * std::cos(theta(i)); });
        column("srr", "Pa", [&](int i) { return polarStress(sig[i], theta(i)).rr; });
        column("stt", "Pa", [&](int i) { return polarStress(sig[i], theta(i)).tt; });
        column("srt", "Pa", [&](int i) { return polarStress(sig[i], theta(i)).rt; });
    }
    if (media && media->list.size() > 1) {
        column("region", "1", [&](int i) { return double(media->ofCell[i]); });
        column("fluid", "1", [&](int i) { return media->isFluid(i) ? 1.0 : 0.0; });
    }
    fr.nodeD = nodeDisplacements(mesh, form, sides);
    return fr;
}

namespace {
std::string unitsLine(const FieldFrame& fr) {
    std::string s = "x [m], y [m]";
    for (const auto& c : fr.cells) s += ", " + c.name + " [" + c.unit + "]";
    return s;
}
}  // namespace

std::string fieldsCsv(const Mesh& mesh, const FieldFrame& fr) {
    std::ostringstream o;
    o.precision(17);  // round-trips a double: the VTK files hold the same values
    o << "# unifsi cell fields at t = " << fr.t << " s (step " << fr.step
      << "); a blank line ends each grid row (gnuplot pm3d); units: " << unitsLine(fr) << "\n";
    o << "x,y";
    for (const auto& c : fr.cells) o << ',' << c.name;
    o << '\n';
    for (int j = 0; j < mesh.ny(); ++j) {
        for (int i = 0; i < mesh.nx(); ++i) {
            const int k = mesh.cell(i, j);
            o << mesh.C[k].x() << ',' << mesh.C[k].y();
            for (const auto& c : fr.cells) o << ',' << c.values[k];
            o << '\n';
        }
        o << '\n';
    }
    return o.str();
}

namespace {

bool littleEndian() {
    const uint16_t one = 1;
    unsigned char b;
    std::memcpy(&b, &one, 1);
    return b == 1;
}

// The appended block of a DataArray: a UInt64 byte count, then the values.
struct Appended {
    std::string bytes;
    size_t add(const std::vector<double>& v) {
        const size_t offset = bytes.size();
        const uint64_t n = v.size() * sizeof(double);
        bytes.append(reinterpret_cast<const char*>(&n), sizeof n);
        bytes.append(reinterpret_cast<const char*>(v.data()), n);
        return offset;
    }
};

std::vector<double> vec3(const std::vector<double>& x, const std::vector<double>& y) {
    std::vector<double> v(3 * x.size());
    for (size_t i = 0; i < x.size(); ++i) v[3 * i] = x[i], v[3 * i + 1] = y[i], v[3 * i + 2] = 0.0;
    return v;
}

std::string arrayTag(const std::string& name, int components, size_t offset) {
    return "<DataArray type=\"Float64\" Name=\"" + name + "\" NumberOfComponents=\"" + std::to_string(components) +
           "\" format=\"appended\" offset=\"" + std::to_string(offset) + "\"/>\n";
}

}  // namespace

std::string vtsText(const Mesh& mesh, const FieldFrame& fr) {
    const std::string extent = "0 " + std::to_string(mesh.nx()) + " 0 " + std::to_string(mesh.ny()) + " 0 0";
    Appended data;
    std::ostringstream x;
    x.precision(17);
    x << "<?xml version=\"1.0\"?>\n<!-- unifsi fields at t = " << fr.t << " s (step " << fr.step
      << "); cell data; units: " << unitsLine(fr) << "; the points are the undeformed nodes, D at the points moves them "
      << "(Warp By Vector) -->\n";
    x << "<VTKFile type=\"StructuredGrid\" version=\"1.0\" byte_order=\"" << (littleEndian() ? "LittleEndian" : "BigEndian")
      << "\" header_type=\"UInt64\">\n<StructuredGrid WholeExtent=\"" << extent << "\">\n";
    x << "<FieldData>\n<DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">" << fr.t
      << "</DataArray>\n</FieldData>\n";
    x << "<Piece Extent=\"" << extent << "\">\n<PointData Vectors=\"D\">\n";
    std::vector<double> nx, ny;
    for (const Vec2& v : fr.nodeD) nx.push_back(v.x()), ny.push_back(v.y());
    x << arrayTag("D", 3, data.add(vec3(nx, ny))) << "</PointData>\n<CellData Vectors=\"D\" Scalars=\"vonmises\">\n";
    for (size_t k = 0; k < fr.cells.size(); ++k) {
        const FieldColumn& c = fr.cells[k];
        // Dx, Dy and Ux, Uy as vectors (a z component 0), the rest as scalars.
        if ((c.name == "Dx" || c.name == "Ux") && k + 1 < fr.cells.size()) {
            x << arrayTag(c.name.substr(0, 1), 3, data.add(vec3(c.values, fr.cells[k + 1].values)));
            ++k;
        } else {
            x << arrayTag(c.name, 1, data.add(c.values));
        }
    }
    std::vector<double> px, py;
    for (int j = 0; j <= mesh.ny(); ++j)
        for (int i = 0; i <= mesh.nx(); ++i) px.push_back(mesh.node(i, j).x()), py.push_back(mesh.node(i, j).y());
    x << "</CellData>\n<Points>\n" << arrayTag("Points", 3, data.add(vec3(px, py)));
    x << "</Points>\n</Piece>\n</StructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
    return x.str() + data.bytes + "\n</AppendedData>\n</VTKFile>\n";
}

std::string pvdEntry(double t, const std::string& file) {
    std::ostringstream x;
    x.precision(17);
    x << "<DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
    return x.str();
}

std::string pvdText(const std::string& entries) {
    return std::string("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"") +
           (littleEndian() ? "LittleEndian" : "BigEndian") + "\">\n<Collection>\n" + entries + "</Collection>\n</VTKFile>\n";
}

namespace {

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot read \"" + path + "\"");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The value of attribute `name` in the tag that starts at `at`.
std::string attribute(const std::string& text, size_t at, const std::string& name, const std::string& path) {
    const size_t end = text.find('>', at);
    const std::string key = " " + name + "=\"";
    const size_t k = text.find(key, at);
    if (k == std::string::npos || k > end) throw InputError("\"" + path + "\": a tag without " + name);
    const size_t v = k + key.size();
    return text.substr(v, text.find('"', v) - v);
}

}  // namespace

VtsGrid readVts(const std::string& path) {
    const std::string text = slurp(path);
    const size_t app = text.find("<AppendedData encoding=\"raw\">");
    const size_t grid = text.find("<StructuredGrid ");
    if (app == std::string::npos || grid == std::string::npos || text.find("header_type=\"UInt64\"") == std::string::npos)
        throw InputError("\"" + path + "\" is not a structured grid written by unifsi");
    const size_t base = text.find('_', app) + 1;
    VtsGrid g;
    std::istringstream ext(attribute(text, grid, "WholeExtent", path));
    int a, b, c, d;
    ext >> a >> g.nx >> b >> g.ny >> c >> d;
    const size_t nNodes = size_t(g.nx + 1) * (g.ny + 1), nCells = size_t(g.nx) * g.ny;
    auto block = [&](size_t tag, size_t count) {
        const size_t off = base + std::stoull(attribute(text, tag, "offset", path));
        uint64_t n = 0;
        if (off + sizeof n > text.size()) throw InputError("\"" + path + "\" is truncated (a torn or edited file: rerun the scene)");
        std::memcpy(&n, text.data() + off, sizeof n);
        if (n != count * sizeof(double) || off + sizeof n + n > text.size()) throw InputError("\"" + path + "\": a block of the wrong size (a torn or edited file: rerun the scene)");
        std::vector<double> v(count);
        std::memcpy(v.data(), text.data() + off + sizeof n, n);
        return v;
    };
    const size_t tv = text.find("Name=\"TimeValue\"");
    if (tv != std::string::npos) g.frame.t = std::stod(text.substr(text.find('>', tv) + 1));
    const size_t cellData = text.find("<CellData"), points = text.find("<Points>");
    for (size_t at = text.find("<DataArray", grid); at < app; at = text.find("<DataArray", at + 1)) {
        if (attribute(text, at, "format", path) != "appended") continue;
        const std::string name = attribute(text, at, "Name", path);
        const int comps = std::stoi(attribute(text, at, "NumberOfComponents", path));
        const bool isCell = at > cellData && at < points, isPoint = at < cellData, isNodes = at > points;
        const std::vector<double> v = block(at, (isCell ? nCells : nNodes) * comps);
        if (isNodes || isPoint) {
            std::vector<Vec2>& dst = isNodes ? g.nodes : g.frame.nodeD;
            for (size_t i = 0; i < nNodes; ++i) dst.emplace_back(v[3 * i], v[3 * i + 1]);
        } else if (comps == 3) {
            const std::string unit = name == "U" ? "m/s" : "m";
            FieldColumn cx{name + "x", unit, {}}, cy{name + "y", unit, {}};
            for (size_t i = 0; i < nCells; ++i) cx.values.push_back(v[3 * i]), cy.values.push_back(v[3 * i + 1]);
            g.frame.cells.push_back(std::move(cx));
            g.frame.cells.push_back(std::move(cy));
        } else {
            g.frame.cells.push_back({name, name[0] == 'D' ? "m" : "Pa", v});
        }
    }
    if (g.nodes.size() != nNodes || g.frame.nodeD.size() != nNodes) throw InputError("\"" + path + "\": no points or no point displacement");
    return g;
}

std::vector<std::pair<double, std::string>> readPvd(const std::string& path) {
    const std::string text = slurp(path);
    if (text.find("type=\"Collection\"") == std::string::npos) throw InputError("\"" + path + "\" is not a .pvd collection");
    std::vector<std::pair<double, std::string>> out;
    for (size_t at = text.find("<DataSet"); at != std::string::npos; at = text.find("<DataSet", at + 1))
        out.emplace_back(std::stod(attribute(text, at, "timestep", path)), attribute(text, at, "file", path));
    return out;
}

std::string probeColumnUnit(const std::string& c) {
    if (c == "x" || c == "y" || c == "Dr" || c == "Dt") return "m";
    if (c == "Ux" || c == "Uy") return "m/s";
    return "Pa";
}

}  // namespace unifsi
