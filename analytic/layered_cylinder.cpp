#include "layered_cylinder.hpp"
#include <Eigen/Dense>
#include <stdexcept>

namespace unifsi::analytic {

LayeredCylinder::LayeredCylinder(double innerRadius, std::vector<CylinderLayer> layers, bool planeStrain, double pIn,
                                 double pOut)
    : a_(innerRadius), layers_(std::move(layers)), planeStrain_(planeStrain) {
    const int n = static_cast<int>(layers_.size());
    if (n == 0) throw std::invalid_argument("LayeredCylinder: no layer");
    for (const auto& l : layers_) {
        const double mu = l.E / (2 * (1 + l.nu));
        mu_.push_back(mu);
        lambda_.push_back(planeStrain ? l.E * l.nu / ((1 + l.nu) * (1 - 2 * l.nu)) : l.E * l.nu / (1 - l.nu * l.nu));
    }
    // Unknowns (A_0, B_0, A_1, B_1, ...).  sigma_rr of layer i at r: [2(lambda+mu), -2mu/r^2].
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * n);
    auto srr = [&](int row, int i, double r, double s) {
        M(row, 2 * i) += s * 2 * (lambda_[i] + mu_[i]);
        M(row, 2 * i + 1) += -s * 2 * mu_[i] / (r * r);
    };
    srr(0, 0, a_, 1.0);
    rhs[0] = -pIn;
    for (int i = 0; i + 1 < n; ++i) {
        const double r = layers_[i].outerRadius;
        const int u = 1 + 2 * i, t = 2 + 2 * i;
        M(u, 2 * i) = r, M(u, 2 * i + 1) = 1 / r, M(u, 2 * i + 2) = -r, M(u, 2 * i + 3) = -1 / r;
        srr(t, i, r, 1.0);
        srr(t, i + 1, r, -1.0);
    }
    srr(2 * n - 1, n - 1, layers_.back().outerRadius, 1.0);
    rhs[2 * n - 1] = -pOut;
    const Eigen::VectorXd x = M.fullPivLu().solve(rhs);
    for (int i = 0; i < n; ++i) A_.push_back(x[2 * i]), B_.push_back(x[2 * i + 1]);
}

int LayeredCylinder::layerAt(double r) const {
    for (size_t i = 0; i + 1 < layers_.size(); ++i)
        if (r < layers_[i].outerRadius) return static_cast<int>(i);
    return static_cast<int>(layers_.size()) - 1;
}
double LayeredCylinder::radialDisplacement(double r) const {
    const int i = layerAt(r);
    return A_[i] * r + B_[i] / r;
}
double LayeredCylinder::sigmaRR(double r) const {
    const int i = layerAt(r);
    return 2 * (lambda_[i] + mu_[i]) * A_[i] - 2 * mu_[i] * B_[i] / (r * r);
}
double LayeredCylinder::sigmaTT(double r) const {
    const int i = layerAt(r);
    return 2 * (lambda_[i] + mu_[i]) * A_[i] + 2 * mu_[i] * B_[i] / (r * r);
}
double LayeredCylinder::sigmaZZ(double r) const { return planeStrain_ ? 2 * lambda_[layerAt(r)] * A_[layerAt(r)] : 0.0; }
double LayeredCylinder::solidPressure(double r) const { return -(sigmaRR(r) + sigmaTT(r) + sigmaZZ(r)) / 3; }

}  // namespace unifsi::analytic
