#include "run/splitting_check.hpp"
#include "conditions/boundary_types.hpp"
#include "media/materials.hpp"
#include "scene/resources.hpp"
#include "run/model.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace unifsi {

namespace {

// The scene solved by the coupled strategy: the step's equations exactly.
Scene coupledOf(const Scene& s) {
    Scene c = s;
    c.solver.strategy = Strategy::coupled;
    c.solver.coupledSolve.how = Factorisation::automatic;
    c.propagate = false;
    return c;
}

// Whether the cells can be halved along x (or y) and still make the same
// scene: an even count of at least 4, an ungraded mesh, regions chosen by
// position (rows and columns are cell indices).
bool halvable(const Scene& s, int n) {
    if (n < 4 || n % 2 != 0 || s.mesh.grading != 1) return false;
    for (const RegionSpec& r : s.regions)
        if (r.cells == RegionSpec::Cells::rows || r.cells == RegionSpec::Cells::columns) return false;
    return true;
}

}  // namespace

SplittingReference::SplittingReference(const Scene& s, const Model& model, bool tell) {
    const Mesh& mesh = model.mesh;
    SplittingCheck& c = check_;
    c.applies = s.formulation == FormulationKind::velocityPressure && !s.time.steady &&
                s.solver.strategy == Strategy::segregated && !s.solver.partitioned.on;
    if (!c.applies) return;
    if (!s.splittingCheck) {
        c.skipped = "solver.splitting_check is false";
        return;
    }
    const long K = std::min(s.time.steps, std::clamp(s.time.steps / 10, kMinSteps, kMaxSteps)) / 2 * 2;
    if (K < 2) {
        c.skipped = "the run has fewer than 2 steps";
        return;
    }
    const Scene fineScene = coupledOf(s);
    // The coupled solve beside the run: within what --max-memory leaves it, and
    // within auto's default threshold (a large mesh's loops are not slowed by
    // a factor they chose to avoid).
    const double need = estimateMemoryBytes(fineScene, Strategy::coupled, false);
    const double limit = std::min(s.coupledMemoryLimitBytes > 0 ? s.coupledMemoryLimitBytes : 2048.0 * 1048576.0,
                                  s.maxMemoryBytes - s.memoryEstimateBytes);
    if (need > limit) {
        c.skipped = "the coupled solve would need about " + messageNumber(need / 1048576.0, 3) + " MB, over the " +
                    messageNumber(std::max(0.0, limit) / 1048576.0, 3) + " MB it may take (solver.coupled_memory_mb, --max-memory)";
        return;
    }
    if (tell)
        std::fprintf(stderr, "unifsi: splitting check (solver.splitting_check): the first %ld steps with the coupled solve, "
                             "on this mesh and on a coarser one, before the run\n", K);
    const auto start = std::chrono::steady_clock::now();
    for (const std::string& name : mediumNames(s, model.media)) c.media.push_back({name});
    medium_ = model.media.ofCell;
    volumes_ = mesh.V;
    order_ = s.time.scheme == Scheme::bdf2 ? 2.0 : 1.0;
    try {
        auto fine = makeFormulation(fineScene, model);
        startState(fineScene, mesh, *fine);
        for (long n = 1; n <= K; ++n) {
            fine->advance();
            const std::vector<Vec2>& U = fine->velocity()->cells;
            for (size_t i = 0; i < U.size(); ++i)
                c.media[medium_[i]].amplitude = std::max(c.media[medium_[i]].amplitude, U[i].norm());
        }
        fine_ = fine->velocity()->cells;
        fine.reset();
        // The coarse answer: cells halved where they can be, the step doubled.
        Scene coarseScene = fineScene;
        const int cx = halvable(s, s.mesh.nx) ? 2 : 1, cy = halvable(s, s.mesh.ny) ? 2 : 1;
        coarseScene.mesh.nx /= cx;
        coarseScene.mesh.ny /= cy;
        coarseScene.time.dt *= 2;
        coarseScene.time.steps = s.time.steps / 2;
        c.coarser = std::string(cx == 2 && cy == 2 ? "the cells halved in x and y"
                                : cx == 2          ? "the cells halved in x"
                                : cy == 2          ? "the cells halved in y"
                                                   : "the same cells") +
                    " and the step doubled";
        const Mesh coarseMesh = buildMesh(coarseScene.mesh);
        auto coarse = makeFormulation(coarseScene, coarseMesh);
        startState(coarseScene, coarseMesh, *coarse);
        for (long n = 1; n <= K / 2; ++n) coarse->advance();
        coarse_ = coarse->velocity()->cells;
        parent_.resize(fine_.size());
        for (int j = 0; j < s.mesh.ny; ++j)
            for (int i = 0; i < s.mesh.nx; ++i) parent_[mesh.cell(i, j)] = coarseMesh.cell(i / cx, j / cy);
    } catch (const std::exception& e) {
        c.skipped = std::string("the coupled solve failed: ") + e.what();
        c.media.clear();
        return;
    }
    c.steps = K;
    c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

SplittingCheck SplittingReference::compare(const Formulation& run) const {
    SplittingCheck c = check_;
    c.compared = true;
    const std::vector<Vec2>& U = run.velocity()->cells;
    // Coarse cells' means of the fine coupled answer (volume-weighted).
    std::vector<Vec2> mean(coarse_.size(), Vec2::Zero());
    std::vector<double> volume(coarse_.size(), 0.0);
    for (size_t i = 0; i < fine_.size(); ++i) {
        mean[parent_[i]] += volumes_[i] * fine_[i];
        volume[parent_[i]] += volumes_[i];
    }
    const double richardson = std::pow(2.0, order_) - 1;
    for (size_t i = 0; i < fine_.size(); ++i) {
        SplittingCheck::Medium& m = c.media[medium_[i]];
        if (!(m.amplitude > 0)) continue;
        const int P = parent_[i];
        m.splitting = std::max(m.splitting, (U[i] - fine_[i]).norm() / m.amplitude);
        m.discretisation = std::max(m.discretisation, (mean[P] / volume[P] - coarse_[P]).norm() / richardson / m.amplitude);
    }
    return c;
}

std::vector<std::string> SplittingCheck::warnings(const Scene& s) const {
    std::vector<std::string> w;
    double largest = 0;
    for (const Medium& m : media) largest = std::max(largest, m.amplitude);
    for (const Medium& m : media) {
        // A medium that hardly moves has no amplitude of its own to judge by.
        if (!(m.amplitude > 1e-3 * largest) || !(m.splitting > kFloor) || !(m.splitting > m.discretisation)) continue;
        w.push_back("solver.strategy \"segregated\": in " + m.name + " the loops' splitting error after the first " +
                    std::to_string(steps) + " steps is " + messageNumber(100 * m.splitting, 3) +
                    "% of its velocity amplitude (" + messageNumber(m.amplitude, 3) + " m/s), " +
                    messageNumber(m.splitting / m.discretisation, 3) +
                    " times the discretisation error the mesh and step give there (" +
                    messageNumber(100 * m.discretisation, 3) + "%, from coupled solves on this mesh and with " + coarser +
                    "): the answer's error is the loops', not the mesh's; raise piso.outer (now " +
                    std::to_string(s.solver.piso.outer) + "), set piso.tolerance, or use solver.strategy \"coupled\"");
    }
    return w;
}

}  // namespace unifsi
