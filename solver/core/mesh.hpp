// A structured block of nx x ny quadrilateral cells, built from node
// coordinates so that one representation holds a rectangle or a curvilinear
// block.  Faces carry what the finite-volume operators need: centre, area
// vector (with the out-of-plane depth), owner/neighbour, interpolation weight.
#pragma once
#include "core/types.hpp"
#include <array>

namespace unifsi {

enum class Side { left = 0, right = 1, bottom = 2, top = 3 };

// Planar: a slab of the mesh's depth.  Axisymmetric: the x-coordinate is the
// radius r >= 0 and y the axis z; the mesh is revolved a full turn about the
// axis, so a face's area and a cell's volume carry the weight 2 pi r (the
// face's midpoint radius, the cell centroid's: exact for straight edges),
// and the operators then hold per unit of that volume (solver/README.md,
// "Axisymmetric geometry").
enum class Geometry { planar, axisymmetric };
const char* geometryName(Geometry g);
const char* sideName(Side s);

struct Patch {
    Side side;
    int start;  // first face index
    int size;   // number of faces
};

class Mesh {
public:
    // nodes: (nx+1)*(ny+1) points, node (i,j) at index i + (nx+1)*j, with i
    // running along the "left-right" direction and j along "bottom-top", and
    // the block counter-clockwise (positive cell areas).
    Mesh(int nx, int ny, std::vector<Vec2> nodes, double depth);
    // The same nodes revolved about the y axis (Geometry::axisymmetric); the
    // depth is then ignored.  Refused if a node lies at x < 0.
    Mesh(int nx, int ny, std::vector<Vec2> nodes, Geometry geometry, double depth);

    int nx() const { return nx_; }
    int ny() const { return ny_; }
    int nCells() const { return nx_ * ny_; }
    int nFaces() const { return static_cast<int>(Sf.size()); }
    int nInternalFaces() const { return nInternal_; }
    int nBoundaryFaces() const { return nFaces() - nInternal_; }
    double depth() const { return depth_; }
    Geometry geometry() const { return geometry_; }
    bool axisymmetric() const { return geometry_ == Geometry::axisymmetric; }
    // The radius of a point (axisymmetric; the x-coordinate)
    static double radius(const Vec2& x) { return x.x(); }
    // Whether every face of side s lies on the axis r = 0 (axisymmetric only).
    bool onAxis(Side s) const;
    // Whether some but not all of its faces do, or the side touches r = 0 along an edge.
    bool partlyOnAxis(Side s) const;
    int cell(int i, int j) const { return i + nx_ * j; }
    const Vec2& node(int i, int j) const { return nodes_[i + (nx_ + 1) * j]; }
    const std::array<Patch, 4>& patches() const { return patches_; }
    const Patch& patch(Side s) const { return patches_[static_cast<int>(s)]; }
    Side sideOfFace(int f) const;  // f must be a boundary face

    // Index of the cell that contains point x (boundary included), or -1.
    int findCell(const Vec2& x) const;
    // findCell of many points at once (the same answers), through a grid of
    // buckets over the cells' bounding boxes: linear in cells + points.
    std::vector<int> findCells(const std::vector<Vec2>& points) const;

    // Cell data
    std::vector<Vec2> C;    // centroids
    std::vector<double> V;  // volumes: area x depth, or area x 2 pi r (axisymmetric)
    std::vector<double> A;  // the cells' areas in the plane
    // Face data
    std::vector<Vec2> Cf;      // face centres
    std::vector<Vec2> Sf;      // area vectors, owner -> neighbour (outward on boundary)
    std::vector<double> magSf;
    std::vector<int> owner, neighbour;  // neighbour = -1 on boundary faces
    std::vector<double> w;  // owner weight of linear interpolation (1 on boundary)
    std::vector<Vec2> d;    // C_N - C_P, or Cf - C_P on the boundary
    // Skewness vector: face centre minus the point where the line P-N crosses
    // the face (zero on boundary faces and on orthogonal, uniform grids).
    std::vector<Vec2> skew;
    bool skewed() const { return skewed_; }  // any internal face's skew above round-off
    // The over-relaxed split of an internal face's area vector for the
    // Laplacian, S = d |S|^2/(d.S) + k: the compact part's coefficient
    // |S|^2/(d.S) and the non-orthogonal remainder k (deferred); 0 on boundary faces.
    std::vector<double> compact;
    std::vector<Vec2> k;
    // Whether face f has a non-orthogonal part above round-off (|k|^2 > 1e-24 |S|^2).
    bool hasNonOrthogonalPart(int f) const { return k[f].squaredNorm() > kOrthogonalRoundOff * Sf[f].squaredNorm(); }
    static constexpr double kOrthogonalRoundOff = 1e-24;
    bool nonOrthogonal() const { return nonOrthogonal_; }  // any internal k above round-off

private:
    int nx_, ny_, nInternal_;
    bool skewed_ = false, nonOrthogonal_ = false;
    double depth_;
    Geometry geometry_ = Geometry::planar;
    double axisTolerance_ = 0;  // a face whose radius is below it lies on the axis
    std::vector<Vec2> nodes_;
    std::array<Patch, 4> patches_;
    void addFace(const Vec2& a, const Vec2& b, int P, int N);
};

// Mesh generators.  A rectangle [x0, x0+lx] x [y0, y0+ly]; `skew` > 0 moves
// interior nodes by a smooth mapping of amplitude skew * (lx, ly), the same
// at every resolution, so that the cells stay non-orthogonal (and the grid
// smooth) as it is refined: the case that tests non-orthogonal corrections.
Mesh rectangleMesh(double x0, double y0, double lx, double ly, int nx, int ny,
                   double depth, double skew = 0.0, Geometry geometry = Geometry::planar);

// A quarter annulus ri <= r <= ri + h, 0 <= theta <= 90 degrees: i along the
// radius (left side = the inner arc, right = the outer arc), j along the angle
// (bottom = theta 0, the x axis; top = theta 90, the y axis).  `grading`: the
// ratio of the outermost to the innermost radial cell (geometric).  `skew` > 0
// perturbs the mapping smoothly inside (the boundaries stay on their arcs and
// axes), as the rectangle's, to test the non-orthogonal corrections.
Mesh annulusMesh(double ri, double h, int nr, int ntheta, double depth, double grading = 1.0, double skew = 0.0,
                 Geometry geometry = Geometry::planar);

}  // namespace unifsi
