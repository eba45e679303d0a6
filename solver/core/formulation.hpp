// What the time loop needs from a solid formulation (the standard
// displacement one, or the paper's velocity-pressure one).
#pragma once
#include "core/controls.hpp"
#include "core/mesh.hpp"
#include <cmath>
#include <stdexcept>
#include <string>

namespace unifsi {

class CoupledStep;      // coupled_step.hpp
class PartitionedStep;  // partitioned_step.hpp

struct StepInfo {
    int outer = 0;          // outer (segregated) iterations used
    double residual = 0.0;  // normalised initial residual of the last one
    bool converged = false;
};

// Thrown when a run blows up (NaN, unbounded growth).
struct DivergenceError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class Formulation {
public:
    virtual ~Formulation() = default;
    virtual const char* name() const = 0;
    virtual StepInfo advance() = 0;      // one time step
    // `steps` time steps whose fields are not looked at (see solver.propagate):
    // the coupled strategy can take them at once; otherwise one by one.
    virtual void advanceMany(long steps) {
        for (long i = 0; i < steps; ++i) advance();
    }
    virtual StepInfo solveSteady() = 0;  // the static problem (no inertia)
    // Start the transient at t = 0 from displacement D (cells and boundary
    // faces, as another formulation's displacement()) and velocity V (per
    // cell) instead of rest.  Formulations that cannot are refused by the scene.
    virtual void setInitialState(const VectorField& D, const std::vector<Vec2>& V) {
        (void)D, (void)V;
        throw std::logic_error(std::string(name()) + ": no initial state other than rest");
    }
    // Displacement at point x inside cell `cell` (linear reconstruction).
    virtual Vec2 displacementAt(int cell, const Vec2& x) const = 0;
    virtual const VectorField& displacement() const = 0;
    // The velocity where it is an unknown (velocity-pressure), else null.
    virtual const VectorField* velocity() const { return nullptr; }
    virtual std::vector<Tensor2> stress() const = 0;  // in-plane, per cell
    // The solid pressure p = -tr(sigma)/3 (3D trace) per cell: the unknown of
    // the velocity-pressure formulation, derived from the stress otherwise.
    virtual std::vector<double> pressure() const = 0;
    // What some formulations offer beyond the time loop (so that no caller
    // needs to know which formulation it holds):
    //  - the block-coupled strategy's step (its matrix, factor, spectrum) once a
    //    step or a static solve has used it, else null;
    //  - the mesh's fundamental frequency [Hz] (the displacement formulation's
    //    inverse iteration), NaN where not offered;
    //  - the pressure Hooke's law gives from D, -K tr(grad D), where p is an
    //    unknown of its own (velocity-pressure), else empty.
    virtual const CoupledStep* coupledStep() const { return nullptr; }
    //  - the partitioned iteration (its interface spectrum) once a step used it, else null;
    virtual const PartitionedStep* partitionedStep() const { return nullptr; }
    virtual double fundamentalFrequency() { return std::nan(""); }
    virtual std::vector<double> constitutivePressure() const { return {}; }
    // Bring the derived fields (gradients, boundary values) up to date before
    // displacementAt, stress or pressure are read: the coupled strategy skips
    // them inside the time loop.
    virtual void prepareOutput() {}
    double time() const { return time_; }

protected:
    double time_ = 0.0;
};

}  // namespace unifsi
