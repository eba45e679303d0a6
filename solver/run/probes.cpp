#include "run/probes.hpp"
#include "io/fields.hpp"
#include "io/interpolation.hpp"
#include <algorithm>
#include <cmath>

namespace unifsi {

namespace {

// The columns a probe's quantities add, in probes.csv order.
std::vector<std::string> probeColumns(const Scene& s, const ProbeSpec& p) {
    std::vector<std::string> c;
    const bool polar = s.mesh.type == MeshType::annulus;
    if (polar) c.insert(c.end(), {"Dr", "Dt"});
    if (p.U) c.insert(c.end(), {"Ux", "Uy"});
    if (p.sigma) {
        c.insert(c.end(), {"sxx", "syy", "sxy", "szz", "vonmises"});
        if (polar) c.insert(c.end(), {"srr", "stt", "srt"});
    }
    if (p.p) c.push_back("p");
    return c;
}

}  // namespace

ProbeRecorder::ProbeRecorder(const Scene& s, const Model& model) : scene_(s), model_(model) {
    const Mesh& mesh = model.mesh;
    std::vector<Vec2> points;
    for (const auto& p : s.probes) points.push_back(p.point);
    cells_ = mesh.findCells(points);
    const std::vector<std::string> names = {"Dr", "Dt", "Ux", "Uy", "sxx", "syy", "sxy", "szz", "vonmises", "srr", "stt", "srt", "p"};
    for (const ProbeSpec& p : s.probes) {
        std::vector<Column> cs;
        for (const std::string& c : probeColumns(s, p))
            cs.push_back(static_cast<Column>(std::find(names.begin(), names.end(), c) - names.begin()));
        columns_.push_back(cs);
        needStress_ = needStress_ || p.sigma || p.p;
        needVelocity_ = needVelocity_ || p.U;
    }
    tractionFace_.assign(s.probes.size(), -1);
    for (size_t k = 0; k < s.probes.size(); ++k) {
        // On an annulus's circles by the radius (a point of the bore between
        // two nodes lies off the faces' chords), else on a face's line.
        const Vec2& x = s.probes[k].point;
        const double tol = 1e-9 * s.mesh.extent();
        const bool annulus = s.mesh.type == MeshType::annulus;
        int f;
        if (annulus && std::abs(x.norm() - s.mesh.innerRadius) < tol)
            f = boundaryFaceOn(mesh, cells_[k], Side::left);
        else if (annulus && std::abs(x.norm() - s.mesh.innerRadius - s.mesh.thickness) < tol)
            f = boundaryFaceOn(mesh, cells_[k], Side::right);
        else
            f = boundaryFaceAt(mesh, cells_[k], x);
        if (f >= 0 && boundaryType(s.boundaries[static_cast<int>(mesh.sideOfFace(f))].type).givenTraction &&
            !model.media.isFluid(cells_[k]) && s.mesh.geometry == Geometry::planar)
            tractionFace_[k] = f;
    }
}

std::vector<ProbeSeries> ProbeRecorder::series() const {
    std::vector<ProbeSeries> out;
    for (size_t k = 0; k < scene_.probes.size(); ++k) {
        const std::vector<std::string> columns = probeColumns(scene_, scene_.probes[k]);
        out.push_back({scene_.probes[k].name, scene_.probes[k].point, cells_[k], {}, columns,
                       std::vector<std::vector<double>>(columns.size())});
    }
    return out;
}

void ProbeRecorder::record(Formulation& form, std::vector<double>& t, std::vector<ProbeSeries>& probes) {
    const Scene& s = scene_;
    const Mesh& mesh = model_.mesh;
    form.prepareOutput();
    t.push_back(form.time());
    if (needStress_) {
        const std::vector<Tensor2> sig = form.stress();
        pr_ = form.pressure();
        const size_t n = sig.size();
        sxx_.resize(n), syy_.resize(n), sxy_.resize(n), szz_.resize(n), vm_.resize(n);
        for (size_t i = 0; i < n; ++i) {
            sxx_[i] = sig[i](0, 0), syy_[i] = sig[i](1, 1), sxy_[i] = sig[i](0, 1);
            szz_[i] = outOfPlaneStress(s.material.plane, sig[i], pr_[i]);
            vm_[i] = vonMises(sig[i], szz_[i]);
        }
    }
    if (const VectorField* U = needVelocity_ ? form.velocity() : nullptr) {
        ux_.resize(U->cells.size()), uy_.resize(U->cells.size());
        for (size_t i = 0; i < ux_.size(); ++i) ux_[i] = U->cells[i].x(), uy_[i] = U->cells[i].y();
    }
    for (size_t k = 0; k < probes.size(); ++k) {
        ProbeSeries& p = probes[k];
        const ProbeSpec& spec = s.probes[k];
        const Vec2 D = pointDisplacement(mesh, form, model_.sides, p.cell, p.point);
        p.values.push_back(D);
        const double th = std::atan2(p.point.y(), p.point.x());
        Tensor2 sig;
        double zz = 0;
        if (spec.sigma) {
            sig << pointValue(mesh, sxx_, p.cell, p.point), pointValue(mesh, sxy_, p.cell, p.point),
                pointValue(mesh, sxy_, p.cell, p.point), pointValue(mesh, syy_, p.cell, p.point);
            zz = pointValue(mesh, szz_, p.cell, p.point);
        }
        double pp = std::nan("");  // the pressure, where the traction side gives it
        if (tractionFace_[k] >= 0 && (spec.sigma || spec.p)) {
            const BoundarySpec& b = s.boundaries[static_cast<int>(mesh.sideOfFace(tractionFace_[k]))];
            const double g = s.time.steady ? 1.0 : b.history.factor(form.time());
            tractionSideStress(mesh, form.displacement(), model_.media.cell(p.cell), tractionFace_[k], p.point,
                               [&](const Vec2&, const Vec2& n) { return Vec2(g * (b.traction - b.pressure * n)); }, sig, zz);
            pp = -(sig.trace() + zz) / 3.0;
        }
        for (size_t c = 0; c < columns_[k].size(); ++c) {
            double v = 0;
            switch (columns_[k][c]) {
                case Column::Dr: v = D.x() * std::cos(th) + D.y() * std::sin(th); break;
                case Column::Dt: v = -D.x() * std::sin(th) + D.y() * std::cos(th); break;
                case Column::Ux: v = pointValue(mesh, ux_, p.cell, p.point); break;
                case Column::Uy: v = pointValue(mesh, uy_, p.cell, p.point); break;
                case Column::sxx: v = sig(0, 0); break;
                case Column::syy: v = sig(1, 1); break;
                case Column::sxy: v = sig(0, 1); break;
                case Column::szz: v = zz; break;
                case Column::vonmises: v = vonMises(sig, zz); break;
                case Column::srr: v = polarStress(sig, th).rr; break;
                case Column::stt: v = polarStress(sig, th).tt; break;
                case Column::srt: v = polarStress(sig, th).rt; break;
                case Column::p: v = std::isfinite(pp) ? pp : pointValue(mesh, pr_, p.cell, p.point); break;
            }
            p.series[c].push_back(v);
        }
    }
}

}  // namespace unifsi
