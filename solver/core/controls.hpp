// How a run's equations are solved: the controls of both formulations, in one
// struct (scene keys "solver", "piso", "pressure_bc").  Data only, so that the
// scene reader needs no solver header.
#pragma once

namespace unifsi {

// The segregated loops' linear solves (solver.linear_solver): a sparse
// LDL^T reused while the matrix is unchanged, or IC-preconditioned CG.
enum class LinearMethod { direct, cg };

// How the equations of a time step are solved (solver.strategy):
//  - segregated: per-component solves with outer (PISO) loops, as the paper;
//  - coupled: all unknowns of the step in one sparse system, factorised once
//    (coupled_step.hpp) -- the answer the segregated loops converge to.
enum class Strategy { segregated, coupled };

// How the coupled strategy solves its step matrix (solver.factorisation):
// automatic (a band LU on small meshes, a sparse direct factor on larger ones,
// BiCGSTAB with a multigrid only when no factor fits in memory:
// coupled_step.cpp), or one of them always: "sparse" is the default sparse
// direct library (UMFPACK), "umfpack", "eigen" (Eigen's SparseLU) and "mumps"
// (a build with make MUMPS=1) name one.
enum class Factorisation { automatic, band, sparse, mumps, umfpack, eigen, krylov };

struct CoupledSolve {
    Factorisation how = Factorisation::automatic;
    double krylovTolerance = 1e-10;  // ||b - J x|| / ||b|| of the equilibrated system
    int krylovMaxIterations = 2000;
    // The memory the run may hold (--max-memory; 0: no limit): a sparse
    // factor whose analysed size would pass it is refused ("auto": the
    // Krylov solve instead).
    double memoryLimitBytes = 0;
    // Whether the coupled system is solved iteratively whatever its size
    // (with "auto" that is decided from the factor's analysed size).
    bool iterative() const { return how == Factorisation::krylov; }
};

// The pressure condition on traction boundaries (velocity-pressure).
enum class PressureBC {
    normalMomentum,   // the paper's: the momentum equation projected on the boundary
                      // normal gives dp/dn = n.(div dev(sigma) + f - rho dU/dt)
    tractionBalance,  // ours: p = n.dev(sigma).n - t.n on the face, with the boundary
                      // gradient that satisfies sigma n = t (Dirichlet)
    cellPressure,     // energy-stable (solver/README.md): the traction condition is closed
                      // with the boundary cell's own pressure, dev(sigma_b) n - p_P n = t,
                      // and continuity takes the displacement flux D_b . S that results
};
inline const char* pressureBCName(PressureBC b) {
    return b == PressureBC::normalMomentum ? "normal-momentum"
           : b == PressureBC::tractionBalance ? "traction-balance" : "cell-pressure";
}

struct PisoControls {
    int correctors = 2;      // pressure corrections per outer loop
    int outer = 4;           // pressure-velocity loops per time step (at most)
    double tolerance = 0.0;  // stop the outer loops when the momentum residual is below (0: never)
    // With a fixed number of loops (tolerance 0): a step whose last loop's
    // momentum residual exceeds this is unconverged (the last loop still
    // changes the answer by about that fraction of the equation's scale).
    double residualLimit = 0.1;
};

// The partitioned coupling (solver.strategy "partitioned"; partitioned_step.hpp):
// the coupled step's system solved by the Dirichlet-Neumann iteration between
// the fluid's and the solid's unknowns, relaxed on the interface data.
struct PartitionedControls {
    bool on = false;
    double relaxation = 0.5;   // the fixed factor, or Aitken's first
    bool aitken = true;        // Aitken's dynamic relaxation
    double tolerance = 1e-10;  // on the step's equilibrated residual, max |R (J x - b)| / max |R b|
    int maxIterations = 100;
};

struct SolverControls {
    // The outer loop: the displacement formulation's (normalised initial
    // residual), and the velocity-pressure static solve's (relative change of
    // the state in one loop).
    double tolerance = 1e-6;
    int maxOuter = 100;
    LinearMethod linear = LinearMethod::direct;
    Strategy strategy = Strategy::segregated;
    CoupledSolve coupledSolve;  // coupled only
    PisoControls piso;                                       // velocity-pressure, transient
    PressureBC pressureBC = PressureBC::normalMomentum;      // velocity-pressure
    PressureBC interfacePressureBC = PressureBC::cellPressure;  // at material interfaces
    PartitionedControls partitioned;                         // coupled, velocity-pressure with a fluid
};

}  // namespace unifsi
