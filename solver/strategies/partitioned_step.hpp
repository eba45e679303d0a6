// The partitioned coupling of the conventional approach (the paper's
// introduction; issue 21, the added-mass test), on the same discrete equations
// as the unified strategies: a step's system J x = b (coupled_step.hpp) split
// into the fluid's unknowns F and the solid's S (the interface's face
// displacements belong to the solid), solved by the Dirichlet-Neumann
// iteration
//   fluid:  J_FF x_F = b_F - J_FS x_S      (the interface's motion given by the solid)
//   solid:  J_SS x_S = b_S - J_SF x_F      (its load, the fluid's traction, given by the fluid)
// relaxed on the interface data x_I (the solid unknowns the fluid's equations
// see) with a fixed factor or Aitken's dynamic one (Irons & Tuck 1969; Kuettler
// & Wall 2008), until the step's equations hold to a tolerance.  The step's
// equations are written with the interfaces in their Dirichlet-Neumann form
// (HookeOperator::setDirichletNeumann): the fluid's rows see the solid through
// D_f alone (solver/README.md, "The partitioned coupling").
//
// Whether it converges is the spectrum of its interface operator: one fluid
// and one solid solve map the interface data z_I to c + M z_I with
//   M = (J_SS^-1 J_SF J_FF^-1 J_FS)_II,
// so that fixed relaxation w multiplies the error by (1 - w) I + w M, which
// shrinks it iff |1 - w (1 - lambda)| < 1 for every eigenvalue lambda of M,
// i.e. w < 2 Re(1 - lambda) / |1 - lambda|^2.  The eigenvalues are negative
// (the fluid's pressure pushes back on the motion it is given): -lambda is the
// fluid's added stiffness over one step times the solid's compliance at the
// interface over one step (solver/README.md, "Why the partitioned iteration
// diverges").
#pragma once
#include "core/controls.hpp"
#include "strategies/coupled_step.hpp"
#include <Eigen/SparseLU>
#include <complex>

namespace unifsi {

struct InterfaceSpectrum {
    int size = 0;                                   // the interface data's unknowns
    std::vector<std::complex<double>> eigenvalues;  // largest modulus first
    bool complete = false;                          // all of them (false: the dominant one, by power iteration)
    // max |1 - w (1 - lambda)|: the factor fixed relaxation w multiplies the error by per iteration
    double factor(double w) const;
    // The largest fixed relaxation that converges (0: none does)
    double relaxationLimit() const;
    // "the interface operator's eigenvalue -361 (of 65): fixed relaxation converges below 0.0055"
    std::string describe() const;
};

class PartitionedStep {
public:
    // solid: per unknown of the step, whether it is the solid's.
    PartitionedStep(const CoupledStep& step, std::vector<char> solid, PartitionedControls controls);
    struct Result {
        int iterations = 0;
        bool converged = false;
        double residual = 0;
        std::vector<double> residuals;  // after each iteration
        // The measured factor per iteration: (r_k / r_(k-m))^(1/m) over the
        // last m = min(k - 2, 10) iterations (NaN with fewer than 4)
        double factor() const;
    };
    // One step from the history y (replaced by the new one); x: the last
    // step's unknowns on entry (the first guess of x_S), this step's on exit.
    // An iteration that diverges (residual above 1e12, or not finite, or at
    // least 1 after the last iteration) throws DivergenceError naming the
    // relaxation keys and the spectrum.
    Result advance(Eigen::VectorXd& y, Eigen::VectorXd& x);
    const InterfaceSpectrum& spectrum() const { return spectrum_; }
    const PartitionedControls& controls() const { return controls_; }
    // The first advance's measured factor per iteration (NaN before, or with fewer than 4 iterations)
    double firstFactor() const { return firstFactor_; }
    const Result& lastResult() const { return last_; }  // the last advance's, a diverged one's too

private:
    const CoupledStep& step_;
    PartitionedControls controls_;
    std::vector<int> F_, S_, iface_;  // unknowns of each part; the interface data (positions in S_)
    using LU = Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>>;
    LU luF_, luS_;
    Eigen::SparseMatrix<double> JFS_, JSF_, Jhat_;  // scaled: R J X, and its blocks
    InterfaceSpectrum spectrum_;
    double firstFactor_ = std::nan("");
    bool advanced_ = false;
    Result last_;
    Eigen::VectorXd applyM(const Eigen::VectorXd& zI) const;  // M z_I
    void computeSpectrum();
    std::string diverged(const Result& r, double omega) const;  // the divergence's message
};

}  // namespace unifsi
