#include "run/model.hpp"
#include "formulations/displacement_solver.hpp"
#include "formulations/velocity_pressure_solver.hpp"

namespace unifsi {

namespace {

DisplacementBCs displacementBCs(const Scene& s) {
    DisplacementBCs bcs;
    for (int side = 0; side < 4; ++side) bcs[side] = boundaryType(s.boundaries[side].type).make(s.boundaries[side]);
    return bcs;
}

Constraints constraintsOf(const Scene& s) {
    Constraints c;
    for (int side = 0; side < 4; ++side) c[side] = boundaryType(s.boundaries[side].type).constraint;
    return c;
}

std::unique_ptr<Formulation> formulationOf(const Scene& s, const Mesh& mesh, const Materials& materials) {
    TimeScheme ts{s.time.scheme, s.time.steady ? 1.0 : s.time.dt};
    // body_force: rho g per unit volume (none: no body-force term at all).
    BodyForce body;
    if (s.bodyForce.norm() > 0)
        body = [rho = materials.perCell([](const Elasticity& e) { return e.rho; }), g = s.bodyForce](int cell, double) {
            return Vec2(rho[cell] * g);
        };
    SolverControls c = s.solver;
    c.coupledSolve.memoryLimitBytes = s.maxMemoryBytes;  // --max-memory, which the scene was checked against
    if (s.formulation == FormulationKind::velocityPressure)
        return std::make_unique<VelocityPressureSolver>(mesh, materials, displacementBCs(s), ts, c, body);
    return std::make_unique<DisplacementSolver>(mesh, materials, displacementBCs(s), ts, c, body);
}

}  // namespace

Model::Model(const Scene& s) : mesh(buildMesh(s.mesh)), media(buildMaterials(s, mesh)), sides(constraintsOf(s)) {}

std::unique_ptr<Formulation> makeFormulation(const Scene& s, const Model& model) {
    return formulationOf(s, model.mesh, model.media);
}

std::unique_ptr<Formulation> makeFormulation(const Scene& s, const Mesh& mesh) {
    return formulationOf(s, mesh, buildMaterials(s, mesh));
}

void startState(const Scene& s, const Mesh& mesh, Formulation& form) {
    if (s.initial.atRest()) return;
    // initial.displacement "static": the static solution of the scene's
    // loads at full value (a second formulation, solved once).
    VectorField D0{std::vector<Vec2>(mesh.nCells(), Vec2::Zero()), std::vector<Vec2>(mesh.nBoundaryFaces(), Vec2::Zero())};
    const std::vector<Vec2> V0(mesh.nCells(), s.initial.velocity);
    if (s.initial.fromStatic) {
        Scene st = s;
        st.time.steady = true;
        auto statics = makeFormulation(st, mesh);
        const StepInfo info = statics->solveSteady();
        if (!info.converged)
            throw DivergenceError("the static solve of initial.displacement \"static\" did not converge (residual " +
                                  std::to_string(info.residual) + ")");
        statics->prepareOutput();
        D0 = statics->displacement();
    }
    form.setInitialState(D0, V0);
}

}  // namespace unifsi
