// Small vector/tensor types shared by the whole solver (2D, in-plane).
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>
#include <stdexcept>

namespace unifsi {

using Vec2 = Eigen::Vector2d;
using Tensor2 = Eigen::Matrix2d;  // grad(U)(i,j) = dU_i/dx_j

// A field: one value per cell, and one per boundary face (the boundary
// value the Gauss gradient and the output use).
template <class T>
struct Field {
    std::vector<T> cells;
    std::vector<T> boundary;  // indexed by face - nInternalFaces
};
using ScalarField = Field<double>;
using VectorField = Field<Vec2>;

// A convective term and its face value: linear (second order) or upwind
// (first order, bounded); none: no convection (a fluid's regions[].fluid.convection).
enum class Convection { none, linear, upwind };

inline Tensor2 symm(const Tensor2& G) { return 0.5 * (G + G.transpose()); }
inline Tensor2 dev(const Tensor2& T) {
    // In-plane deviator of a 2D tensor: the out-of-plane component is handled
    // by the formulation that needs it (plane strain / plane stress).
    return T - 0.5 * T.trace() * Tensor2::Identity();
}

// Thrown for anything a user can get wrong (scene, command line): main()
// prints the message and exits non-zero.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Thrown when a result cannot be written (an unwritable or busy output
// directory, a full disk): its own exit status (3), so that a script can tell
// it from a bad scene (2) or a failed run (1).
struct IoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace unifsi
