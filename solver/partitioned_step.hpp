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
#pragma once
#include "controls.hpp"
#include "coupled_step.hpp"
#include <Eigen/SparseLU>

namespace unifsi {

class PartitionedStep {
public:
    // solid: per unknown of the step, whether it is the solid's.
    PartitionedStep(const CoupledStep& step, std::vector<char> solid, PartitionedControls controls);
    struct Result {
        int iterations = 0;
        bool converged = false;
        double residual = 0;
    };
    // One step from the history y (replaced by the new one); x: the last
    // step's unknowns on entry (the first guess of x_S), this step's on exit.
    Result advance(Eigen::VectorXd& y, Eigen::VectorXd& x);

private:
    const CoupledStep& step_;
    PartitionedControls controls_;
    std::vector<int> F_, S_, iface_;  // unknowns of each part; the interface data (positions in S_)
    using LU = Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>>;
    LU luF_, luS_;
    Eigen::SparseMatrix<double> JFS_, JSF_, Jhat_;  // scaled: R J X, and its blocks
};

}  // namespace unifsi
