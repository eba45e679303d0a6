// The scene's checks between sections, each refusing (InputError naming the
// key) or warning (Scene::warnings) with what was measured: rigid-body
// motion, the strategy and the memory, the regions and fluids, the bore, the
// load's resolution, the probes' points.
#include "scene/checks.hpp"
#include "core/memory.hpp"
#include "scene/resources.hpp"
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace unifsi {

namespace {

std::string megabytes(double bytes) {
    std::ostringstream o;
    const double mb = bytes / 1048576.0;
    o.setf(std::ios::fixed);
    o.precision(mb < 10 ? 1 : 0);
    o << mb << " MB";
    return o.str();
}

[[noreturn]] void refusePressureOnSolid(Reader& top, int side) {
    top.fail(std::string("boundaries.") + sideName(static_cast<Side>(side)) + ".type",
             "\"pressure\" is a fluid's condition, and this side touches no fluid: give the solid's \"traction\" with its "
             "\"pressure\" key (or put the side's cells in a fluid region)");
}

}  // namespace

// Axisymmetric: a rectangle's left side off the axis is a bore, where a load's
// hoop strain u_r/r varies as 1/r.  Cells wide against the bore's radius do not
// resolve it (measured, a thick cylinder with a bore of r = 0.01 m, 1 m of wall,
// pressure inside: u_r of the wrong sign on 16 cells across, 37% off on 64, 6.9% on
// 160, 1.8% on 320): refused below half a cell, warned below four.
void checkBore(Reader& b, Scene& s) {
    if (s.mesh.geometry != Geometry::axisymmetric || s.mesh.type != MeshType::rectangle || s.mesh.origin.x() <= 0) return;
    const std::string& type = s.boundaries[static_cast<int>(Side::left)].type;
    if (!loadsSide(s.boundaries[static_cast<int>(Side::left)])) return;
    const double r = s.mesh.origin.x(), cell = s.mesh.length / s.mesh.nx;
    const std::string what = "the bore at r = " + show(r) + " m is loaded (boundaries.left \"" + type + "\") and the cells beside it are " +
                             show(cell) + " m wide: its hoop strain u_r/r (varying as 1/r) is not resolved";
    if (r < 0.5 * cell) b.fail("left", what + " (a bore of r = 0.01 m on 16 cells of 0.0625 m gave u_r of the wrong sign): "
                                       "give mesh.nx at least " + std::to_string(static_cast<long>(std::ceil(8 * s.mesh.length / r))) +
                                       " (cells of r/8)");
    if (r < 4 * cell)
        s.warnings.push_back("boundaries.left: " + what + " well (measured: 37% off with cells 1.6 r wide, 1.8% with r/3): "
                             "refine mesh.nx to cells of r/8 or smaller");
}

// Without inertia, rigid-body motion must be prevented.
void checkConstrained(Reader& top, const Scene& s) {
    if (!s.time.steady) return;
    // A fixed side does it; so do symmetry planes that are not parallel:
    // one vertical and one horizontal side of a rectangle, the two straight
    // edges (bottom, top) of an annulus quarter.
    bool anyFixed = false;
    auto sym = [&](Side side) { return boundaryType(s.boundaries[static_cast<int>(side)].type).constraint == Constraint::symmetry; };
    for (const auto& b : s.boundaries) anyFixed = anyFixed || boundaryType(b.type).holdsBody;
    bool planes = s.mesh.type == MeshType::annulus ? sym(Side::bottom) && sym(Side::top)
                                            : (sym(Side::left) || sym(Side::right)) && (sym(Side::bottom) || sym(Side::top));
    // Axisymmetric: the hoop strain holds the radial motion; only the axial
    // translation is free, held by a symmetry plane z = const (the
    // rectangle's bottom or top, the annulus's bottom).
    if (s.mesh.geometry == Geometry::axisymmetric)
        planes = s.mesh.type == MeshType::annulus ? sym(Side::bottom) : sym(Side::bottom) || sym(Side::top);
    if (!anyFixed && !planes)
        top.fail("boundaries", "a static solve needs a \"fixed\" boundary, or symmetry on two sides that are not parallel, or a \"spring\" support "
                               "(rigid-body motion is otherwise free)");
}

// solver.strategy "auto": the block-coupled solve (the converged equations of
// each step) wherever its memory estimate fits under solver.coupled_memory_mb
// and the run's limit, the segregated loops above.  Then the run's own
// estimate against the limit, before anything is allocated.
void chooseStrategy(Reader& top, Scene& s, const Limits& limits) {
    s.maxMemoryBytes = limits.maxMemoryBytes > 0 ? limits.maxMemoryBytes : defaultMemoryLimitBytes();
    if (s.strategyChoice == "auto") {
        // The solver's own memory against solver.coupled_memory_mb; the whole
        // run's (with its recorded series) against --max-memory.
        // A factor first; with solver.factorisation "auto", the Krylov solve
        // (no factor) where the factor would not fit; the loops last.
        double solver = estimateMemoryBytes(s, Strategy::coupled, false);
        double total = estimateMemoryBytes(s, Strategy::coupled, true);
        bool fits = solver <= s.coupledMemoryLimitBytes, runFits = total <= s.maxMemoryBytes;
        const double factorNeed = solver;
        std::string krylovNote;
        if (!(fits && runFits) && s.solver.coupledSolve.how == Factorisation::automatic && !s.propagate) {
            const double ks = estimateMemoryBytes(s, Strategy::coupled, false, true), kt = estimateMemoryBytes(s, Strategy::coupled, true, true);
            if (ks <= s.coupledMemoryLimitBytes && kt <= s.maxMemoryBytes) {
                krylovNote = " with a factor; " + megabytes(ks) + " with the Krylov solve (solver.factorisation \"krylov\"), which it takes";
                s.solver.coupledSolve.how = Factorisation::krylov;
                solver = ks;
                total = kt;
                fits = runFits = true;
            }
        }
        s.solver.strategy = fits && runFits ? Strategy::coupled : Strategy::segregated;
        s.strategyReason = std::string(s.solver.strategy == Strategy::coupled ? "coupled" : "segregated") +
                           ": the coupled solve needs about " +
                           megabytes(factorNeed) + krylovNote + (fits ? ", within " : ", over ") + megabytes(s.coupledMemoryLimitBytes) +
                           " (solver.coupled_memory_mb)" +
                           (runFits ? "" : ", and the run with it " + megabytes(total) + ", over " +
                                               megabytes(s.maxMemoryBytes) + " (--max-memory)");
        if (s.solver.strategy == Strategy::segregated && s.propagate)
            top.fail("solver.propagate", "needs the coupled strategy, and \"auto\" chose the segregated loops (" + s.strategyReason + ")");
        // Controls of the loops that the coupled solve does not have: say so
        // rather than ignore them silently.
        std::vector<std::string> loops;
        if (s.solver.strategy == Strategy::coupled) {
            if (s.input.contains("piso")) loops.push_back("piso");
            if (s.input.contains("solver"))
                for (const char* k : {"tolerance", "max_outer", "linear_solver"})
                    if (s.input["solver"].contains(k)) loops.push_back(std::string("solver.") + k);
        }
        if (!loops.empty()) {
            std::string keys;
            for (const auto& k : loops) keys += (keys.empty() ? "" : ", ") + k;
            s.warnings.push_back(keys + " set, but solver.strategy \"auto\" chose the coupled solve, which has no outer "
                                 "loops: they have no effect (set solver.strategy \"segregated\" for the loops)");
        }
    }
    s.memoryEstimateBytes = estimateMemoryBytes(s, s.solver.strategy);
    if (s.memoryEstimateBytes > s.maxMemoryBytes)
        top.fail("mesh", "this run needs about " + megabytes(s.memoryEstimateBytes) + " (" +
                             (s.solver.strategy == Strategy::coupled ? "coupled" : "segregated") + " strategy, " +
                             std::to_string(long(s.mesh.nx) * s.mesh.ny) + " cells" +
                             (s.time.steady ? "" : ", " + std::to_string(s.time.steps / s.probeEvery + 1) + " recorded steps") +
                             "), more than the limit of " + megabytes(s.maxMemoryBytes) +
                             " (--max-memory; default half of this machine's memory): fewer cells, fewer recorded steps"
                             " (output.probe_every), or a larger --max-memory");
}

namespace {

// Convective fluids: one face scheme for the grid (fvm::div takes one), and a
// warning where the regularising shear modulus mu (fluid.hpp) would matter: it
// acts on the displacement, which a mean flow makes grow as the integral of U,
// so that by the end of the run its stress is about mu t_end / eta of the
// viscous stress.
void checkConvection(Scene& s, const Materials& media) {
    Convection first = Convection::none;
    for (size_t r = 0; r < s.regions.size(); ++r) {
        const RegionSpec& reg = s.regions[r];
        if (!reg.isFluid || reg.fluid.convection == Convection::none) continue;
        if (first != Convection::none && reg.fluid.convection != first)
            throw InputError("regions[" + std::to_string(r) + "].fluid.convection_scheme: all convective fluids of a "
                             "scene take one scheme (another region asks for the other)");
        first = reg.fluid.convection;
        // As a load history is: the static solve has no velocity to convect.
        if (s.time.steady)
            throw InputError("regions[" + std::to_string(r) + "].fluid.convection: the convective term rho U.grad(U) acts in "
                             "transient runs: a static solve has no velocity (drop it, or give a transient time scheme)");
        const double mu = media.list[media.ofRegion[r]].mu(), ratio = mu * s.time.end / reg.fluid.viscosity;
        const std::string what = "a mean flow makes the fluid's displacement grow, and its regularising shear modulus " +
                                 show(mu) + " Pa (solver/README.md, \"Convection\") then adds a stress of about " +
                                 show(ratio) + " times the viscous one by t = " + show(s.time.end) + " s";
        // Above 1% the flow it gives is wrong (measured: 23 times, the suction profile 68% off)
        if (ratio > 1e-2)
            throw InputError("regions[" + std::to_string(r) + "].fluid.convection: " + what +
                             ": the answer would be wrong; give the scene's solids a smaller modulus or shorten the run");
        if (ratio > 1e-3) s.warnings.push_back("regions[" + std::to_string(r) + "].fluid: " + what);
    }
}

// Fluid regions: no cell claimed by a fluid and another region (which medium
// it holds would hang on the order of the list), and each side's condition one
// that the media it touches take: a fluid boundary is a wall ("fixed", no
// slip), a slip wall ("symmetry") or a given pressure ("pressure"); "pressure"
// is a fluid's condition only (a solid's is "traction" with its "pressure" key).
void checkFluids(Reader& top, Scene& s, const Mesh& mesh) {
    bool anyFluid = false;
    for (const auto& r : s.regions) anyFluid = anyFluid || r.isFluid;
    if (!anyFluid) return;
    for (int i = 0; i < mesh.nCells(); ++i) {
        int first = -1;
        for (size_t r = 0; r < s.regions.size(); ++r) {
            if (!s.regions[r].contains(mesh, i)) continue;
            if (first >= 0 && (s.regions[first].isFluid || s.regions[r].isFluid))
                top.fail("regions[" + std::to_string(r) + "].cells",
                         "overlaps regions[" + std::to_string(first) + "] (\"" + s.regions[first].name +
                             "\") at the cell centred at (" + show(mesh.C[i].x()) + ", " + show(mesh.C[i].y()) +
                             "): regions with a fluid must not overlap");
            first = static_cast<int>(r);
        }
    }
    const Materials media = buildMaterials(s, mesh);
    std::array<bool, 4> touchesFluid{};
    for (int f = mesh.nInternalFaces(); f < mesh.nFaces(); ++f) {
        const int side = static_cast<int>(mesh.sideOfFace(f));
        const std::string& type = s.boundaries[side].type;
        const bool fluid = media.isFluid(mesh.owner[f]);
        touchesFluid[side] = touchesFluid[side] || fluid;
        const std::string key = std::string("boundaries.") + sideName(static_cast<Side>(side)) + ".type";
        if (fluid && boundaryType(type).medium == SideMedium::solid)
            top.fail(key, "\"" + type + "\" is a solid's condition, and this side touches a fluid region: a fluid "
                          "boundary is \"fixed\" (a no-slip wall), \"symmetry\" (a slip wall) or \"pressure\"");
    }
    // A "pressure" side is a fluid's (an inlet, an outlet); where it also
    // crosses a solid (a conduit's end), the solid's faces take the same
    // traction -p n (the reservoir's pressure on the wall's end too).
    for (int side = 0; side < 4; ++side)
        if (boundaryType(s.boundaries[side].type).medium == SideMedium::fluid && !touchesFluid[side])
            refusePressureOnSolid(top, side);
    checkConvection(s, media);
    if (s.formulation != FormulationKind::velocityPressure || s.solver.interfacePressureBC == PressureBC::cellPressure) return;
    for (int f = 0; f < mesh.nInternalFaces(); ++f) {
        const int P = mesh.owner[f], N = mesh.neighbour[f];
        if (media.ofCell[P] == media.ofCell[N]) continue;
        // Traction balance gives each side of an interface its face pressure from
        // that side's compressibility: with none on either side both are free.
        if (s.solver.interfacePressureBC == PressureBC::tractionBalance && media.cell(P).compressibility() == 0 &&
            media.cell(N).compressibility() == 0)
            top.fail(top.has("interface_pressure_bc") ? "interface_pressure_bc" : "pressure_bc",
                     "\"traction-balance\" at an interface between two incompressible media leaves "
                                    "its face pressures undetermined (use \"cell-pressure\")");
        // Two fluids meeting with traction balance: the channel of reports/waves
        // with its inlet as a second water region grew without bound where that
        // interface met the wall's (to 2e12 Pa by t = 1.4 ms); cell-pressure
        // and normal-momentum held.
        if (s.solver.interfacePressureBC == PressureBC::tractionBalance && media.isFluid(P) && media.isFluid(N) &&
            !s.time.steady) {
            s.warnings.push_back("interface pressure condition \"traction-balance\" between two fluid regions: measured "
                                 "growing without bound where such an interface meets a solid (solver/README.md); use "
                                 "interface_pressure_bc \"cell-pressure\" or one region for one fluid");
            return;
        }
        // The static loop lags the interface's pressure correction; a fluid cell,
        // held there by its regularising shear modulus alone, can answer it with
        // a gain of about K/mu (solver/README.md): measured on the Lame cylinder
        // with its gas (reports/fsi/README.md), while the water column converges.
        if (s.time.steady && s.solver.strategy == Strategy::segregated && (media.isFluid(P) || media.isFluid(N))) {
            s.warnings.push_back("interface pressure condition \"" + std::string(pressureBCName(s.solver.interfacePressureBC)) +
                                 "\" at a fluid-solid interface under the segregated static loop: on the Lame cylinder "
                                 "with its gas (reports/fsi/README.md) the loop diverged or did not converge for every "
                                 "wall thickness; use solver.strategy \"coupled\" or pressure_bc \"cell-pressure\"");
            return;
        }
    }
}

}  // namespace

// Each region must select a cell (a box or a radius range that misses the mesh is a mistake).
void checkRegions(Reader& top, Scene& s) {
    bool anyFluid = false;
    for (const auto& r : s.regions) anyFluid = anyFluid || r.isFluid;
    if (!anyFluid && s.solver.partitioned.on)
        top.fail("solver.strategy", "\"partitioned\" couples a fluid and a solid: the scene has no fluid region");
    if (s.regions.empty()) {  // all solid: "pressure" is a fluid's condition
        for (int side = 0; side < 4; ++side)
            if (boundaryType(s.boundaries[side].type).medium == SideMedium::fluid) refusePressureOnSolid(top, side);
        return;
    }
    const Mesh mesh = buildMesh(s.mesh);
    for (size_t r = 0; r < s.regions.size(); ++r) {
        bool any = false;
        for (int i = 0; i < mesh.nCells() && !any; ++i) any = s.regions[r].contains(mesh, i);
        if (!any) top.fail("regions[" + std::to_string(r) + "].cells", "selects no cell of the mesh (a cell belongs to a "
                                                                        "region when its centre does)");
    }
    if (s.solver.partitioned.on) {  // the same refusal as the partitioned step's, before the run (check's too)
        bool anySolid = false;
        for (int i = 0; i < mesh.nCells() && !anySolid; ++i) {
            bool fluid = false;  // a later region overrides an earlier one
            for (const auto& r : s.regions)
                if (r.contains(mesh, i)) fluid = r.isFluid;
            anySolid = !fluid;
        }
        if (!anySolid)
            top.fail("solver.strategy", "\"partitioned\" couples a fluid and a solid: every cell is fluid (no solid cell)");
    }
    checkFluids(top, s, mesh);
}

// The resolution of a load's wave (issue 40): a pulse of duration tau (or a
// harmonic of period tau) travels in each medium as a wave c tau long, which
// the cells of h resolve by N = c tau / h, and the steps by S = tau / dt.
// Measured on plane pulses through two media (reports/fsi/pairs_space.md and
// pairs_time.md, studies/fsi_pairs.hpp): the peak's propagation error over 2
// pulse lengths of path falls to 1% at N = 25.7 cells (the slower medium a
// solid; 17 for a fluid; either time scheme, with the steps resolved) and at
// S = 28 steps with BDF2 (26.6 and 27.2), 1000 with Euler (929 and 998; with
// the cells resolved).  Warned
// below, per region at its own dilatational (or sound) speed and its largest
// cell along the loaded side's normal (the plane wave the load launches);
// velocity-pressure scenes, where it was measured.  A mode slower than every
// medium (the compliant channel's, reports/waves) is not seen.
constexpr double kCellsPerPulse = 26, kStepsPerPulseBdf2 = 28, kStepsPerPulseEuler = 1000;

ResolutionThresholds resolutionThresholds() { return {kCellsPerPulse, kStepsPerPulseBdf2, kStepsPerPulseEuler}; }

void warnResolution(Scene& s) {
    if (s.formulation != FormulationKind::velocityPressure || s.time.steady) return;
    std::string load;
    double tau = std::numeric_limits<double>::infinity();
    bool alongI = true;  // the loaded side's normal: along the i lines (left, right) or the j lines
    for (int side = 0; side < 4; ++side) {
        const LoadHistory& h = s.boundaries[side].history;
        const std::string key = std::string("boundaries.") + sideName(static_cast<Side>(side)) + ".history.";
        const double t = h.kind == LoadHistory::Kind::pulse ? h.duration : h.kind == LoadHistory::Kind::harmonic ? 1.0 / h.frequency : tau;
        if (t < tau) {
            tau = t, load = h.kind == LoadHistory::Kind::pulse ? key + "duration" : key + "frequency";
            alongI = static_cast<Side>(side) == Side::left || static_cast<Side>(side) == Side::right;
        }
    }
    if (!std::isfinite(tau)) return;
    const bool bdf2 = s.time.scheme == Scheme::bdf2;
    const double stepsNeeded = bdf2 ? kStepsPerPulseBdf2 : kStepsPerPulseEuler;
    const double steps = tau / s.time.dt;
    const std::string what = load.find("duration") != std::string::npos ? "pulse" : "period";
    if (steps >= 10 && steps < stepsNeeded)  // (fewer than 10: warned above, the shape itself)
        s.warnings.push_back(load + ": a " + what + " of " + messageNumber(steps, 3) + " steps (time.dt " + messageNumber(s.time.dt, 3) + " s): a 1% peak error over 2 " +
                             what + " lengths of path needs " + messageNumber(stepsNeeded, 3) + " steps or more with time.scheme \"" + (bdf2 ? "bdf2" : "euler") +
                             "\" (measured: reports/fsi/pairs_time.md): time.dt " + messageNumber(tau / stepsNeeded, 3) + " s or shorter");
    // Per medium (buildMaterials: the cells of each, regions of one medium together)
    const Mesh mesh = buildMesh(s.mesh);
    const Materials media = buildMaterials(s, mesh);
    std::vector<double> largest(media.list.size(), 0.0);
    for (int j = 0; j < mesh.ny(); ++j)
        for (int i = 0; i < mesh.nx(); ++i) {
            const double h = alongI ? (mesh.node(i + 1, j) - mesh.node(i, j)).norm() : (mesh.node(i, j + 1) - mesh.node(i, j)).norm();
            double& l = largest[media.ofCell[mesh.cell(i, j)]];
            l = std::max(l, h);
        }
    const std::vector<std::string> names = mediumNames(s, media);
    for (size_t k = 0; k < largest.size(); ++k) {
        if (!(largest[k] > 0)) continue;
        const RegionSpec* r = nullptr;  // the medium's first region (none: the scene's material)
        for (size_t q = 0; q < s.regions.size() && k > 0 && !r; ++q)
            if (media.ofRegion[q] == static_cast<int>(k)) r = &s.regions[q];
        const double c = r && r->isFluid ? r->fluid.soundSpeed() : (r ? r->material : s.material).dilatationalSpeed();
        if (!std::isfinite(c)) continue;  // incompressible: no wave
        const double n = c * tau / largest[k];
        if (n >= kCellsPerPulse) continue;
        s.warnings.push_back(names[k] + ": the load's " + what + " (" + load + ") is " + messageNumber(n, 3) + " cells long at its wave speed " + messageNumber(c, 3) +
                             " m/s (its largest cell " + messageNumber(largest[k], 3) + " m along the loaded side's normal): a 1% peak error over 2 " + what +
                             " lengths of path needs " + messageNumber(kCellsPerPulse, 3) + " cells or more (measured: reports/fsi/pairs_space.md): cells of " +
                             messageNumber(c * tau / kCellsPerPulse, 3) + " m or smaller");
    }
}

void locateProbes(Reader& top, const Scene& s) {
    if (s.probes.empty()) return;
    const Mesh mesh = buildMesh(s.mesh);
    std::vector<Vec2> points;
    for (const auto& p : s.probes) points.push_back(p.point);
    const std::vector<int> cells = mesh.findCells(points);
    for (size_t i = 0; i < s.probes.size(); ++i)
        if (cells[i] < 0)
            top.fail("probes[" + std::to_string(i) + "].point",
                     "(" + show(s.probes[i].point.x()) + ", " + show(s.probes[i].point.y()) + ") is outside the domain");
}

}  // namespace unifsi
