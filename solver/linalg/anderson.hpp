// Anderson acceleration of a fixed-point iteration x <- G(x) (Walker & Ni,
// SIAM J. Numer. Anal. 49, 2011): the next iterate is the combination of the
// last m+1 images G(x_i) whose residuals G(x_i) - x_i combine to the least norm.
// For a linear problem it is a Krylov method (GMRES-like) wrapped around the
// segregated loop, so that the static solves need far fewer outer loops.
#pragma once
#include <Eigen/Dense>
#include <deque>

namespace unifsi {

class AndersonAccelerator {
public:
    explicit AndersonAccelerator(int depth) : depth_(depth) {}
    // Given x (the iterate fed to G) and g = G(x), return the next iterate.
    Eigen::VectorXd next(const Eigen::VectorXd& x, const Eigen::VectorXd& g) {
        Eigen::VectorXd f = g - x;
        if (havePrevious_) {
            dF_.push_back(f - fPrev_);
            dG_.push_back(g - gPrev_);
            if (static_cast<int>(dF_.size()) > depth_) { dF_.pop_front(); dG_.pop_front(); }
        }
        fPrev_ = f;
        gPrev_ = g;
        havePrevious_ = true;
        if (dF_.empty()) return g;
        const int m = static_cast<int>(dF_.size());
        Eigen::MatrixXd F(f.size(), m), G(f.size(), m);
        for (int j = 0; j < m; ++j) { F.col(j) = dF_[j]; G.col(j) = dG_[j]; }
        Eigen::VectorXd gamma = F.colPivHouseholderQr().solve(f);
        return g - G * gamma;
    }
    void reset() { dF_.clear(); dG_.clear(); havePrevious_ = false; }

private:
    int depth_;
    std::deque<Eigen::VectorXd> dF_, dG_;
    Eigen::VectorXd fPrev_, gPrev_;
    bool havePrevious_ = false;
};

}  // namespace unifsi
