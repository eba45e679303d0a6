#include "media/convection.hpp"

namespace unifsi {

ConvectionTerm::ConvectionTerm(const Mesh& m, const Materials& mat) : mesh_(m), rhoF_(m.nFaces(), 0.0) {
    for (int i = 0; i < m.nCells() && !active(); ++i) scheme_ = mat.convectionOf(i);
    if (!active()) return;
    const auto convective = [&](int c) { return mat.convectionOf(c) != Convection::none; };
    for (int f = 0; f < m.nFaces(); ++f) {
        const int P = m.owner[f];
        if (f < m.nInternalFaces()) {
            const int N = m.neighbour[f];
            if (convective(P) && convective(N))
                rhoF_[f] = m.w[f] * mat.cell(P).rho + (1.0 - m.w[f]) * mat.cell(N).rho;
        } else if (convective(P)) {
            rhoF_[f] = mat.cell(P).rho;
        }
    }
    F_.assign(m.nFaces(), 0.0);
    Fnow_ = Fold_ = F_;
}

void ConvectionTerm::fluxOf(const VectorField& U, std::vector<double>& F) const {
    const Mesh& m = mesh_;
    for (int f = 0; f < m.nFaces(); ++f) {
        if (rhoF_[f] == 0.0) {
            F[f] = 0.0;
            continue;
        }
        const Vec2 Uf = f < m.nInternalFaces() ? Vec2(m.w[f] * U.cells[m.owner[f]] + (1.0 - m.w[f]) * U.cells[m.neighbour[f]])
                                               : U.boundary[f - m.nInternalFaces()];
        F[f] = rhoF_[f] * Uf.dot(m.Sf[f]);
    }
}

void ConvectionTerm::startStep(const VectorField& Un, bool first) {
    if (!active()) return;
    std::swap(Fold_, Fnow_);
    fluxOf(Un, Fnow_);
    haveOld_ = haveOld_ && !first;
    for (size_t f = 0; f < F_.size(); ++f) F_[f] = haveOld_ ? 2.0 * Fnow_[f] - Fold_[f] : Fnow_[f];
    haveOld_ = true;
    fvc::div(mesh_, F_, divF_);
    for (double& d : divF_) d = -d;
}

void ConvectionTerm::assemble(const VectorField& U, FvMatrix<Vec2>& out, Assemble what) const {
    fvm::div(mesh_, F_, U, scheme_, out, what);
    if (what == Assemble::sourcesOnly) return;
    for (int i = 0; i < mesh_.nCells(); ++i) out.diag[i] += divF_[i] * mesh_.V[i] * Vec2(1.0, 1.0);  // - div(F) U
}

}  // namespace unifsi
