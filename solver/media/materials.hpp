// The material of every cell: a scene's "regions" give cells materials of
// their own, the rest keep the scene's "material".  All share one plane
// (strain or stress).  A face whose two cells have different materials is a
// material interface (HookeOperator closes it with one-sided gradients); a
// fluid region (fluid.hpp) is held as the solid of its bulk modulus with the
// regularising shear modulus, and marked as a fluid.
#pragma once
#include "media/fluid.hpp"
#include "media/material.hpp"
#include "core/mesh.hpp"
#include <algorithm>

namespace unifsi {

struct Materials {
    std::vector<Elasticity> list;  // list[0]: the scene's "material"
    std::vector<int> ofCell;       // index into list, per cell
    std::vector<char> fluid;       // per material: a fluid region's (fluid.hpp)
    std::vector<double> viscosity; // per material: eta [Pa s] (0 for solids)
    std::vector<Convection> convection;  // per material: a fluid's convective term (none for solids)
    std::vector<int> ofRegion;     // the material of each of the scene's regions (one medium, one material)

    Materials() = default;
    Materials(const Elasticity& m, int nCells)
        : list{m}, ofCell(nCells, 0), fluid{0}, viscosity{0.0}, convection{Convection::none} {}
    void add(const Elasticity& e) {
        list.push_back(e), fluid.push_back(0), viscosity.push_back(0.0), convection.push_back(Convection::none);
    }
    // A fluid with the regularising shear modulus of its own bulk modulus and
    // the solids' smallest shear modulus, minSolidMu (fluid.hpp).
    void add(const Fluid& f, double minSolidMu) {
        const double mu = Fluid::kShearRegulariser * std::min(f.bulkModulus, minSolidMu);
        list.push_back(f.elastic(mu)), fluid.push_back(1), viscosity.push_back(f.viscosity);
        convection.push_back(f.convection);
    }

    bool isFluid(int cell) const { return fluid[ofCell[cell]]; }
    bool anyFluid() const {
        for (size_t i = 0; i < ofCell.size(); ++i)
            if (isFluid(int(i))) return true;
        return false;
    }

    const Elasticity& cell(int i) const { return list[ofCell[i]]; }
    Plane plane() const { return list.front().plane; }
    bool uniform() const {
        return std::all_of(ofCell.begin(), ofCell.end(), [&](int k) { return k == ofCell.front(); });
    }
    // Internal faces between cells of different materials.
    std::vector<int> interfaces(const Mesh& m) const {
        std::vector<int> faces;
        for (int f = 0; f < m.nInternalFaces(); ++f)
            if (ofCell[m.owner[f]] != ofCell[m.neighbour[f]]) faces.push_back(f);
        return faces;
    }
    // Per cell: rho, and any per-material quantity.
    template <class F> std::vector<double> perCell(F quantity) const {
        std::vector<double> v(ofCell.size());
        for (size_t i = 0; i < v.size(); ++i) v[i] = quantity(list[ofCell[i]]);
        return v;
    }
    template <class F> std::vector<double> perLaw(F quantity) const {
        std::vector<double> v;
        for (const auto& e : list) v.push_back(quantity(e));
        return v;
    }
    // The Hooke-type law of each material: its own (displacement formulation)
    // or its deviatoric part (velocity-pressure).
    std::vector<Hooke> laws(bool deviatoric) const {
        std::vector<Hooke> h;
        for (const auto& e : list) h.push_back(deviatoric ? e.deviatoric() : e.hooke());
        return h;
    }
    // The viscous stress 2 eta dev(sym grad U) = eta (G + G^T) - (2/3) eta tr(G) I
    // of each material, a Hooke-type law on U (zero for the solids).
    std::vector<Hooke> viscousLaws() const {
        std::vector<Hooke> h;
        for (double eta : viscosity) h.push_back({eta, -2.0 * eta / 3.0});
        return h;
    }
    bool anyViscous() const {
        for (size_t k = 0; k < viscosity.size(); ++k)
            if (viscosity[k] > 0 && std::count(ofCell.begin(), ofCell.end(), int(k))) return true;
        return false;
    }
    Convection convectionOf(int cell) const { return convection[ofCell[cell]]; }
    bool anyConvection() const {
        for (size_t i = 0; i < ofCell.size(); ++i)
            if (convectionOf(int(i)) != Convection::none) return true;
        return false;
    }
    double maxE() const {
        double E = 0;
        for (const auto& m : list) E = std::max(E, m.E);
        return E;
    }
};

}  // namespace unifsi
