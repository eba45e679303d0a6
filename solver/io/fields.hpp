// The fields of a run at one time: what fields.csv and the VTK files hold.
//
// Cell columns, each with its unit: Dx Dy [m]; Ux Uy [m/s] (velocity-pressure
// only); sxx syy sxy szz p vonmises [Pa]; on an annulus also the polar
// components about its centre, Dr Dt [m] and srr stt srt [Pa].  szz is the
// out-of-plane stress (plane stress: 0; plane strain: from p = -tr(sigma)/3,
// the 3D trace), so von Mises is the 3D one.  The nodes carry the
// displacement too (interpolation.hpp), for ParaView's Warp By Vector.
//
// The VTK files are XML structured grids (.vts, raw binary appended data,
// Float64, little-endian, UInt64 block headers) over the undeformed nodes,
// one per output time, listed with their times by a .pvd collection.
#pragma once
#include "io/interpolation.hpp"
#include "media/materials.hpp"
#include <string>
#include <utility>
#include <vector>

namespace unifsi {

struct FieldColumn {
    std::string name, unit;
    std::vector<double> values;  // one per cell
};

struct FieldFrame {
    long step = 0;
    double t = 0;
    std::vector<FieldColumn> cells;
    std::vector<Vec2> nodeD;  // at the nodes, index i + (nx+1) j
    const FieldColumn* find(const std::string& name) const;
};

// The frame of a formulation now (after prepareOutput()).  polar: add the
// components about the origin (an annulus mesh).  media: a scene with regions
// adds "region" (0: the scene's material, k: regions[k-1]) and "fluid" (1 in a
// fluid region), so that a viewer can colour the media.
FieldFrame fieldFrame(const Mesh& mesh, const Elasticity& mat, const Formulation& form, const Constraints& sides,
                      bool polar, long step, const Materials* media = nullptr);

// The derived stresses, written once: the out-of-plane stress from the 3D
// pressure (plane strain) or 0 (plane stress), the 3D von Mises stress, and a
// Cartesian stress turned to polar components at angle theta.
double outOfPlaneStress(Plane plane, const Tensor2& sigma, double p);
double vonMises(const Tensor2& sigma, double szz);
struct Polar { double rr, tt, rt; };
Polar polarStress(const Tensor2& sigma, double theta);

// fields.csv: a comment line with the time and units, the column names,
// then one row per cell (x, y, the columns), a blank line after each grid
// row, so that gnuplot's pm3d contours it as it is.  Full precision.
std::string fieldsCsv(const Mesh& mesh, const FieldFrame& frame);
std::string vtsText(const Mesh& mesh, const FieldFrame& frame);
// The collection: its entries, one per frame (time, file name relative to
// the .pvd), kept as text by the writer so that adding a frame formats one.
std::string pvdEntry(double t, const std::string& file);
std::string pvdText(const std::string& entries);

// Reading back what vtsText and pvdText wrote (for `unifsi plot`); IoError
// for a file that is not one of them.
struct VtsGrid {
    int nx = 0, ny = 0;
    std::vector<Vec2> nodes;
    FieldFrame frame;  // step unknown (0)
};
// A frame or a collection that is not what unifsi wrote (torn, edited,
// missing) is an InputError naming the file: a read error, not a write one.
VtsGrid readVts(const std::string& path);
std::vector<std::pair<double, std::string>> readPvd(const std::string& path);

// The unit of a probe column: "m" (x, y, Dr, Dt), "m/s" (Ux, Uy) or "Pa".
std::string probeColumnUnit(const std::string& column);

}  // namespace unifsi
