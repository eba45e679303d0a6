// Mesh::findCells (a bucket grid, for many probes) gives findCell's answer
// (the first cell in index order that holds the point) for every point:
// inside, on edges and nodes, and outside, on rectangles and skewed annuli.
#include "core/mesh.hpp"
#include "catch.hpp"
#include <random>

using namespace unifsi;

TEST_CASE("findCells agrees with findCell, on and between cells and outside", "[mesh]") {
    std::mt19937 gen(7);
    const Mesh meshes[] = {rectangleMesh(0, -2.5, 20, 5, 40, 10, 1.0), rectangleMesh(1, 1, 3, 2, 17, 9, 1.0, 0.08),
                           annulusMesh(1.0, 0.5, 12, 20, 1.0, 3.0, 0.05)};
    for (const Mesh& m : meshes) {
        std::vector<Vec2> pts;
        Vec2 lo = m.node(0, 0), hi = lo;
        for (int j = 0; j <= m.ny(); ++j)
            for (int i = 0; i <= m.nx(); ++i) {
                lo = lo.cwiseMin(m.node(i, j));
                hi = hi.cwiseMax(m.node(i, j));
                pts.push_back(m.node(i, j));  // nodes: shared by up to four cells
                if (i < m.nx()) pts.push_back(0.5 * (m.node(i, j) + m.node(i + 1, j)));  // edges
            }
        std::uniform_real_distribution<double> ux(lo.x() - 0.1, hi.x() + 0.1), uy(lo.y() - 0.1, hi.y() + 0.1);
        for (int k = 0; k < 2000; ++k) pts.emplace_back(ux(gen), uy(gen));
        const std::vector<int> fast = m.findCells(pts);
        int outside = 0, mismatches = 0;
        for (size_t p = 0; p < pts.size(); ++p) {
            const int slow = m.findCell(pts[p]);
            outside += slow < 0;
            mismatches += slow != fast[p];
        }
        CHECK(mismatches == 0);
        CHECK(outside > 0);
    }
}
