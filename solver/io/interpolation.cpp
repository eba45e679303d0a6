#include "io/interpolation.hpp"
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

namespace unifsi {

namespace {

Vec2 constrain(const Mesh& m, const Formulation& form, const Constraints& sides, const std::vector<int>& faces, Vec2 v) {
    const int nI = m.nInternalFaces();
    const VectorField& D = form.displacement();
    // A fixed side imposes the whole vector: the mean of its faces' values.
    Vec2 fixedSum = Vec2::Zero();
    int nFixed = 0;
    for (int f : faces)
        if (sides[static_cast<int>(m.sideOfFace(f))] == Constraint::fixed) {
            fixedSum += D.boundary[f - nI];
            ++nFixed;
        }
    if (nFixed > 0) return fixedSum / nFixed;
    // A symmetry plane imposes no normal component.
    for (int f : faces)
        if (sides[static_cast<int>(m.sideOfFace(f))] == Constraint::symmetry) {
            const Vec2 n = m.Sf[f] / m.magSf[f];
            v -= n * n.dot(v);
        }
    return v;
}

}  // namespace

int boundaryFaceAt(const Mesh& m, int cell, const Vec2& x) {
    const int i = cell % m.nx(), j = cell / m.nx();
    const double tol = 1e-9 * std::sqrt(m.A[cell]);
    for (const Patch& p : m.patches()) {
        const bool along = p.side == Side::left || p.side == Side::right;
        const bool here = p.side == Side::left ? i == 0 : p.side == Side::right ? i == m.nx() - 1
                        : p.side == Side::bottom ? j == 0 : j == m.ny() - 1;
        if (!here) continue;
        const int f = p.start + (along ? j : i);
        const Vec2 n = m.Sf[f] / m.magSf[f];
        if (std::abs(n.dot(x - m.Cf[f])) < tol) return f;
    }
    return -1;
}

int boundaryFaceOn(const Mesh& m, int cell, Side side) {
    const int i = cell % m.nx(), j = cell / m.nx();
    const bool along = side == Side::left || side == Side::right;
    const bool here = side == Side::left ? i == 0 : side == Side::right ? i == m.nx() - 1 : side == Side::bottom ? j == 0 : j == m.ny() - 1;
    return here ? m.patch(side).start + (along ? j : i) : -1;
}

Vec2 pointDisplacement(const Mesh& m, const Formulation& form, const Constraints& sides, int cell, const Vec2& x) {
    // On a traction side nothing is imposed: the linear reconstruction is the
    // estimate there as inside.
    const int f = boundaryFaceAt(m, cell, x);
    if (f < 0 || sides[static_cast<int>(m.sideOfFace(f))] == Constraint::none) return form.displacementAt(cell, x);
    // The face value moved along the face by the owner's gradient.
    const Vec2 v = form.displacement().boundary[f - m.nInternalFaces()] + form.displacementAt(cell, x) -
                   form.displacementAt(cell, m.Cf[f]);
    return constrain(m, form, sides, {f}, v);
}

std::vector<Vec2> nodeDisplacements(const Mesh& m, const Formulation& form, const Constraints& sides) {
    const int nx = m.nx(), ny = m.ny(), nI = m.nInternalFaces();
    const VectorField& D = form.displacement();
    std::vector<Vec2> out((nx + 1) * (ny + 1));
    std::vector<int> faces;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            const Vec2& x = m.node(i, j);
            faces.clear();
            auto add = [&](Side s, int k) {
                if (k >= 0 && k < m.patch(s).size) faces.push_back(m.patch(s).start + k);
            };
            if (i == 0) add(Side::left, j - 1), add(Side::left, j);
            if (i == nx) add(Side::right, j - 1), add(Side::right, j);
            if (j == 0) add(Side::bottom, i - 1), add(Side::bottom, i);
            if (j == ny) add(Side::top, i - 1), add(Side::top, i);
            Vec2 sum = Vec2::Zero();
            int n = 0;
            if (faces.empty()) {
                for (int jj = j - 1; jj <= j; ++jj)
                    for (int ii = i - 1; ii <= i; ++ii) {
                        sum += form.displacementAt(m.cell(ii, jj), x);
                        ++n;
                    }
                out[i + (nx + 1) * j] = sum / n;
                continue;
            }
            for (int f : faces) {
                const int P = m.owner[f];
                sum += D.boundary[f - nI] + form.displacementAt(P, x) - form.displacementAt(P, m.Cf[f]);
                ++n;
            }
            out[i + (nx + 1) * j] = constrain(m, form, sides, faces, sum / n);
        }
    return out;
}

double pointValue(const Mesh& m, const std::vector<double>& f, int cell, const Vec2& x) {
    const int i0 = cell % m.nx(), j0 = cell / m.nx();
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    Vec2 b = Vec2::Zero();
    for (int j = std::max(0, j0 - 1); j <= std::min(m.ny() - 1, j0 + 1); ++j)
        for (int i = std::max(0, i0 - 1); i <= std::min(m.nx() - 1, i0 + 1); ++i) {
            const int c = m.cell(i, j);
            if (c == cell) continue;
            const Vec2 d = m.C[c] - m.C[cell];
            const double w = 1.0 / d.squaredNorm();
            A += w * d * d.transpose();
            b += w * d * (f[c] - f[cell]);
        }
    // One row or column of cells: the gradient only along it.
    const Eigen::FullPivLU<Eigen::Matrix2d> lu(A);
    const Vec2 g = lu.rank() == 2 ? Vec2(lu.solve(b)) : Vec2::Zero();
    if (lu.rank() == 1) {
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(A);
        const Vec2 e = es.eigenvectors().col(1);
        const Vec2 ge = e * (e.dot(b) / es.eigenvalues()(1));
        return f[cell] + ge.dot(x - m.C[cell]);
    }
    return f[cell] + g.dot(x - m.C[cell]);
}

namespace {
// The stress at boundary face f's centre (tractionSideStress).
void faceStress(const Mesh& m, const VectorField& D, const Elasticity& law, int f,
                const std::function<Vec2(const Vec2&, const Vec2&)>& traction, Tensor2& sigma, double& szz) {
    const Patch& p = m.patch(m.sideOfFace(f));
    const int nI = m.nInternalFaces();
    const int a = std::max(p.start, f - 1), b = std::min(p.start + p.size - 1, f + 1);
    const Vec2 n = m.Sf[f] / m.magSf[f], s(-n.y(), n.x());
    double ess = 0;
    if (b > a) {
        const Vec2 c = m.Cf[b] - m.Cf[a];
        ess = (D.boundary[b - nI] - D.boundary[a - nI]).dot(c) / c.squaredNorm();
    }
    const Vec2 t = traction(m.Cf[f], n);
    const double mu = law.mu(), lambda = law.lambda(), snn = t.dot(n), sns = t.dot(s);
    const double enn = (snn - lambda * ess) / (lambda + 2 * mu);
    const double sss = (lambda + 2 * mu) * ess + lambda * enn;
    sigma = snn * n * n.transpose() + sss * s * s.transpose() + sns * (n * s.transpose() + s * n.transpose());
    szz = law.plane == Plane::strain ? law.nu * (snn + sss) : 0.0;
}
}  // namespace

void tractionSideStress(const Mesh& m, const VectorField& D, const Elasticity& law, int f, const Vec2& x,
                        const std::function<Vec2(const Vec2& x, const Vec2& n)>& traction, Tensor2& sigma, double& szz) {
    const Patch& p = m.patch(m.sideOfFace(f));
    faceStress(m, D, law, f, traction, sigma, szz);
    if (p.size < 2) return;
    // The neighbouring face centre towards x (past the side's last centre, the one before: extrapolated).
    const Vec2 d = x - m.Cf[f];
    const bool after = f + 1 < p.start + p.size, before = f - 1 >= p.start;
    const int g = after && ((m.Cf[f + 1] - m.Cf[f]).dot(d) >= 0 || !before) ? f + 1 : f - 1;
    const Vec2 c = m.Cf[g] - m.Cf[f];
    const double w = (x - m.Cf[f]).dot(c) / c.squaredNorm();
    if (w == 0) return;
    Tensor2 sg;
    double zg;
    faceStress(m, D, law, g, traction, sg, zg);
    sigma += w * (sg - sigma);
    szz += w * (zg - szz);
}

}  // namespace unifsi
