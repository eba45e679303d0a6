#include "core/mesh.hpp"
#include <algorithm>
#include <array>
#include <cmath>

namespace unifsi {

const char* sideName(Side s) {
    static const char* names[] = {"left", "right", "bottom", "top"};
    return names[static_cast<int>(s)];
}

namespace {
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

const char* geometryName(Geometry g) { return g == Geometry::planar ? "planar" : "axisymmetric"; }

Mesh::Mesh(int nx, int ny, std::vector<Vec2> nodes, double depth) : Mesh(nx, ny, std::move(nodes), Geometry::planar, depth) {}

Mesh::Mesh(int nx, int ny, std::vector<Vec2> nodes, Geometry geometry, double depth)
    : nx_(nx), ny_(ny), nInternal_(0), depth_(geometry == Geometry::planar ? depth : 1.0), geometry_(geometry),
      nodes_(std::move(nodes)) {
    if (nx < 1 || ny < 1) throw InputError("mesh: nx and ny must be at least 1");
    if (static_cast<int>(nodes_.size()) != (nx + 1) * (ny + 1))
        throw InputError("mesh: expected (nx+1)*(ny+1) nodes");
    if (!(depth_ > 0)) throw InputError("mesh: depth must be > 0");
    if (axisymmetric()) {
        double extent = 0;
        for (const Vec2& x : nodes_) extent = std::max(extent, x.cwiseAbs().maxCoeff());
        // (a node on the axis computed through cos(pi/2) sits at ~1e-17 r: round-off, on the axis)
        axisTolerance_ = 1e-12 * extent;
        for (const Vec2& x : nodes_)
            if (x.x() < -axisTolerance_)
                throw InputError("mesh: an axisymmetric mesh must lie at r = x >= 0 (the axis is x = 0), but a node is at x = " +
                                 std::to_string(x.x()));
    }

    // Cells: centroid and area of the quad as two triangles.
    C.resize(nCells());
    V.resize(nCells());
    A.resize(nCells());
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const Vec2 &a = node(i, j), &b = node(i + 1, j), &c = node(i + 1, j + 1),
                       &e = node(i, j + 1);
            double A1 = 0.5 * cross(b - a, c - a), A2 = 0.5 * cross(c - a, e - a);
            if (!(A1 > 0 && A2 > 0))
                throw InputError("mesh: cell (" + std::to_string(i) + "," + std::to_string(j) +
                                 ") is inverted or degenerate");
            const int k = cell(i, j);
            C[k] = (A1 * (a + b + c) + A2 * (a + c + e)) / (3.0 * (A1 + A2));
            A[k] = A1 + A2;
            // the integral of 2 pi r over the cell is 2 pi r_centroid A (Pappus)
            V[k] = A[k] * (axisymmetric() ? 2 * M_PI * radius(C[k]) : depth_);
        }

    // Internal faces: i-faces (between (i-1,j) and (i,j)), then j-faces.
    for (int j = 0; j < ny; ++j)
        for (int i = 1; i < nx; ++i) addFace(node(i, j), node(i, j + 1), cell(i - 1, j), cell(i, j));
    for (int j = 1; j < ny; ++j)
        for (int i = 0; i < nx; ++i) addFace(node(i + 1, j), node(i, j), cell(i, j - 1), cell(i, j));
    nInternal_ = nFaces();

    // Boundary patches, each with outward area vectors.
    auto begin = [&](Side s) { patches_[static_cast<int>(s)] = {s, nFaces(), 0}; };
    auto end = [&](Side s) { auto& p = patches_[static_cast<int>(s)]; p.size = nFaces() - p.start; };
    begin(Side::left);
    for (int j = 0; j < ny; ++j) addFace(node(0, j + 1), node(0, j), cell(0, j), -1);
    end(Side::left);
    begin(Side::right);
    for (int j = 0; j < ny; ++j) addFace(node(nx, j), node(nx, j + 1), cell(nx - 1, j), -1);
    end(Side::right);
    begin(Side::bottom);
    for (int i = 0; i < nx; ++i) addFace(node(i, 0), node(i + 1, 0), cell(i, 0), -1);
    end(Side::bottom);
    begin(Side::top);
    for (int i = 0; i < nx; ++i) addFace(node(i + 1, ny), node(i, ny), cell(i, ny - 1), -1);
    end(Side::top);
    for (int f = 0; f < nInternal_; ++f) {
        skewed_ = skewed_ || skew[f].squaredNorm() > 1e-20 * magSf[f] * magSf[f];
        nonOrthogonal_ = nonOrthogonal_ || hasNonOrthogonalPart(f);
    }
}

// A face from node a to node b; its area vector is the edge turned clockwise
// (so it points to the right of a->b), times the depth or 2 pi r_f.  A face
// on the axis (r_f = 0) keeps a vanishing area, 2 pi r_f with r_f at the axis
// tolerance: its normal stays defined and its fluxes are round-off.
void Mesh::addFace(const Vec2& a, const Vec2& b, int P, int N) {
    Vec2 e = b - a;
    Vec2 cf = 0.5 * (a + b);
    const double weight = axisymmetric() ? 2 * M_PI * std::max(radius(cf), axisTolerance_) : depth_;
    Vec2 S(e.y() * weight, -e.x() * weight);
    Cf.push_back(cf);
    Sf.push_back(S);
    magSf.push_back(S.norm());
    owner.push_back(P);
    neighbour.push_back(N);
    if (N >= 0) {
        // Weight from the distances along the face normal (exact for linear
        // fields on orthogonal grids, second order on smooth skewed ones).
        Vec2 n = S / S.norm();
        double dP = std::abs(n.dot(cf - C[P])), dN = std::abs(n.dot(C[N] - cf));
        w.push_back(dN / (dP + dN));
        d.push_back(C[N] - C[P]);
        skew.push_back(cf - (C[P] + (1.0 - w.back()) * d.back()));
        const double c = S.squaredNorm() / S.dot(d.back());
        compact.push_back(c);
        k.push_back(S - d.back() * c);
    } else {
        w.push_back(1.0);
        d.push_back(cf - C[P]);
        skew.push_back(Vec2::Zero());
        compact.push_back(0.0);
        k.push_back(Vec2::Zero());
    }
}

bool Mesh::onAxis(Side s) const {
    if (!axisymmetric()) return false;
    const Patch& p = patch(s);
    for (int f = p.start; f < p.start + p.size; ++f)
        if (radius(Cf[f]) > axisTolerance_) return false;
    return true;
}

bool Mesh::partlyOnAxis(Side s) const {
    if (!axisymmetric() || onAxis(s)) return false;
    const Patch& p = patch(s);
    for (int f = p.start; f < p.start + p.size; ++f)
        if (radius(Cf[f]) <= axisTolerance_) return true;
    return false;
}

Side Mesh::sideOfFace(int f) const {
    for (const auto& p : patches_)
        if (f >= p.start && f < p.start + p.size) return p.side;
    throw std::logic_error("sideOfFace: not a boundary face");
}

namespace {
// Whether x lies in the quadrilateral q (counter-clockwise), within tol.
bool inside(const Vec2* const q[4], const Vec2& x, double tol) {
    for (int k = 0; k < 4; ++k) {
        Vec2 e = *q[(k + 1) % 4] - *q[k];
        if (cross(e, x - *q[k]) < -tol * e.norm()) return false;
    }
    return true;
}
}  // namespace

// The first cell (in index order) that holds x.
int Mesh::findCell(const Vec2& x) const {
    const double tol = 1e-9 * std::sqrt(A[0]);
    for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i) {
            const Vec2* q[4] = {&node(i, j), &node(i + 1, j), &node(i + 1, j + 1), &node(i, j + 1)};
            if (inside(q, x, tol)) return cell(i, j);
        }
    return -1;
}

std::vector<int> Mesh::findCells(const std::vector<Vec2>& points) const {
    std::vector<int> found(points.size(), -1);
    if (points.size() < 4) {
        for (size_t p = 0; p < points.size(); ++p) found[p] = findCell(points[p]);
        return found;
    }
    const double tol = 1e-9 * std::sqrt(A[0]);
    Vec2 lo = nodes_[0], hi = nodes_[0];
    for (const Vec2& n : nodes_) lo = lo.cwiseMin(n), hi = hi.cwiseMax(n);
    const Vec2 pad = Vec2::Constant(1e-6 * (hi - lo).maxCoeff());
    lo -= pad;
    hi += pad;
    const int gx = nx_, gy = ny_;  // about one cell a bucket on a structured block
    const Vec2 size = (hi - lo).cwiseQuotient(Vec2(gx, gy));
    auto bucket = [&](const Vec2& x, int& bi, int& bj) {
        bi = std::clamp(static_cast<int>((x.x() - lo.x()) / size.x()), 0, gx - 1);
        bj = std::clamp(static_cast<int>((x.y() - lo.y()) / size.y()), 0, gy - 1);
    };
    // Each cell in every bucket its bounding box (widened by the tolerance) meets: CSR lists.
    std::vector<std::array<int, 4>> range(nCells());
    std::vector<int> start(static_cast<size_t>(gx) * gy + 1, 0);
    for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i) {
            Vec2 a = node(i, j), b = a;
            for (const Vec2* n : {&node(i + 1, j), &node(i + 1, j + 1), &node(i, j + 1)}) a = a.cwiseMin(*n), b = b.cwiseMax(*n);
            auto& r = range[cell(i, j)];
            bucket(a - pad, r[0], r[1]);
            bucket(b + pad, r[2], r[3]);
            for (int v = r[1]; v <= r[3]; ++v)
                for (int u = r[0]; u <= r[2]; ++u) ++start[static_cast<size_t>(v) * gx + u + 1];
        }
    for (size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
    std::vector<int> cells(start.back()), fill(start.begin(), start.end() - 1);
    for (int c = 0; c < nCells(); ++c) {  // in index order: each list is sorted
        const auto& r = range[c];
        for (int v = r[1]; v <= r[3]; ++v)
            for (int u = r[0]; u <= r[2]; ++u) cells[fill[static_cast<size_t>(v) * gx + u]++] = c;
    }
    for (size_t p = 0; p < points.size(); ++p) {
        const Vec2& x = points[p];
        if (!(x.x() >= lo.x() && x.x() <= hi.x() && x.y() >= lo.y() && x.y() <= hi.y())) continue;
        int bi, bj;
        bucket(x, bi, bj);
        const size_t b = static_cast<size_t>(bj) * gx + bi;
        for (int k = start[b]; k < start[b + 1]; ++k) {
            const int c = cells[k], i = c % nx_, j = c / nx_;
            const Vec2* q[4] = {&node(i, j), &node(i + 1, j), &node(i + 1, j + 1), &node(i, j + 1)};
            if (inside(q, x, tol)) {
                found[p] = c;
                break;
            }
        }
    }
    return found;
}

Mesh rectangleMesh(double x0, double y0, double lx, double ly, int nx, int ny, double depth,
                   double skew, Geometry geometry) {
    if (nx < 1 || ny < 1) throw InputError("mesh: nx and ny must be at least 1");
    std::vector<Vec2> nodes;
    nodes.reserve((nx + 1) * (ny + 1));
    const double pi = M_PI;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            double s = double(i) / nx, t = double(j) / ny;
            // The perturbation vanishes on the boundary, so the sides stay straight.
            double dx = skew * lx * std::sin(pi * s) * std::sin(2 * pi * t);
            double dy = skew * ly * std::sin(2 * pi * s) * std::sin(pi * t);
            nodes.emplace_back(x0 + s * lx + dx, y0 + t * ly + dy);
        }
    return Mesh(nx, ny, std::move(nodes), geometry, depth);
}

Mesh annulusMesh(double ri, double h, int nr, int ntheta, double depth, double grading, double skew, Geometry geometry) {
    if (nr < 1 || ntheta < 1) throw InputError("mesh: nx and ny must be at least 1");
    if (!(ri > 0 && h > 0)) throw InputError("mesh: inner_radius and thickness must be > 0");
    const double pi = M_PI;
    // Radial node positions: geometric growth q per cell, q^(nr-1) = grading.
    std::vector<double> xi(nr + 1, 0.0);
    const double q = nr > 1 ? std::pow(grading, 1.0 / (nr - 1)) : 1.0;
    double len = 1.0;
    for (int i = 0; i < nr; ++i) {
        xi[i + 1] = xi[i] + len;
        len *= q;
    }
    for (double& x : xi) x /= xi[nr];
    std::vector<Vec2> nodes;
    nodes.reserve((nr + 1) * (ntheta + 1));
    for (int j = 0; j <= ntheta; ++j)
        for (int i = 0; i <= nr; ++i) {
            const double s = xi[i], t = double(j) / ntheta;
            const double r = ri + h * (s + skew * std::sin(pi * s) * std::sin(2 * pi * t));
            const double theta = 0.5 * pi * (t + skew * std::sin(2 * pi * s) * std::sin(pi * t));
            // (theta = 90 degrees exactly on the y axis: the axis of an axisymmetric sphere)
            nodes.emplace_back(geometry == Geometry::axisymmetric && j == ntheta ? 0.0 : r * std::cos(theta), r * std::sin(theta));
        }
    return Mesh(nr, ntheta, std::move(nodes), geometry, depth);
}

}  // namespace unifsi
