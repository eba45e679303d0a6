#include "io/signal.hpp"
#include <algorithm>
#include <cmath>
#include <gsl/gsl_fft_real.h>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace unifsi {

std::vector<double> upCrossings(const std::vector<double>& t, const std::vector<double>& x, double level) {
    std::vector<double> c;
    for (size_t i = 1; i < x.size(); ++i) {
        double a = x[i - 1] - level, b = x[i] - level;
        if (a < 0 && b >= 0) c.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a));
    }
    return c;
}

namespace {
// Trapezoidal mean of x over [t0, t1].
double meanOver(const std::vector<double>& t, const std::vector<double>& x, double t0, double t1) {
    double integral = 0;
    for (size_t i = 1; i < t.size(); ++i) {
        double a = std::max(t[i - 1], t0), b = std::min(t[i], t1);
        if (b <= a) continue;
        auto at = [&](double s) { return x[i - 1] + (x[i] - x[i - 1]) * (s - t[i - 1]) / (t[i] - t[i - 1]); };
        integral += 0.5 * (at(a) + at(b)) * (b - a);
    }
    return integral / (t1 - t0);
}
}  // namespace

SignalStats analyseSignal(const std::vector<double>& t, const std::vector<double>& x) {
    if (t.size() != x.size()) throw std::invalid_argument("analyseSignal: t and x differ in length");
    SignalStats s;
    if (x.empty()) return s;
    s.min = *std::min_element(x.begin(), x.end());
    s.max = *std::max_element(x.begin(), x.end());
    s.mean = x.size() > 1 ? meanOver(t, x, t.front(), t.back()) : x[0];
    s.frequency = std::numeric_limits<double>::quiet_NaN();
    // The mean over whole periods and the up-crossings about it depend on
    // each other: two passes settle both.
    for (int pass = 0; pass < 3; ++pass) {
        std::vector<double> c = upCrossings(t, x, s.mean);
        if (c.size() < 2) return s;
        s.periods = static_cast<int>(c.size()) - 1;
        s.frequency = s.periods / (c.back() - c.front());
        s.mean = meanOver(t, x, c.front(), c.back());
    }
    return s;
}

Envelope envelope(const std::vector<double>& t, const std::vector<double>& x, double level) {
    Envelope e;
    std::vector<double> c = upCrossings(t, x, level);
    size_t i = 0;
    for (size_t k = 1; k < c.size(); ++k) {
        while (i < t.size() && t[i] < c[k - 1]) ++i;
        size_t best = i;
        for (size_t j = i; j < t.size() && t[j] < c[k]; ++j)
            if (x[j] > x[best]) best = j;
        double tp = t[best], xp = x[best];
        if (best > 0 && best + 1 < t.size()) {  // parabola through the three samples
            double a = x[best - 1], b = x[best], cc = x[best + 1], h = t[best + 1] - t[best];
            double den = a - 2 * b + cc;
            if (den < 0) {
                double off = 0.5 * (a - cc) / den;
                tp += off * h;
                xp = b - 0.25 * (a - cc) * off;
            }
        }
        e.t.push_back(tp);
        e.peak.push_back(xp);
    }
    return e;
}

double fftFrequency(const std::vector<double>& t, const std::vector<double>& x) {
    const size_t n = x.size();
    if (n < 8) return std::numeric_limits<double>::quiet_NaN();
    const double dt = (t.back() - t.front()) / (n - 1);
    size_t N = 1;
    while (N < 8 * n) N <<= 1;  // zero padding: a finer frequency grid
    std::vector<double> y(N, 0.0);
    const double mean = std::accumulate(x.begin(), x.end(), 0.0) / n;
    for (size_t i = 0; i < n; ++i) y[i] = (x[i] - mean) * (0.5 - 0.5 * std::cos(2 * M_PI * i / (n - 1)));
    gsl_fft_real_radix2_transform(y.data(), 1, N);
    std::vector<double> mag(N / 2);
    mag[0] = std::abs(y[0]);
    for (size_t k = 1; k < N / 2; ++k) mag[k] = std::hypot(y[k], y[N - k]);
    size_t k = std::max_element(mag.begin() + 1, mag.end()) - mag.begin();
    double off = 0;
    if (k + 1 < mag.size()) {
        double a = mag[k - 1], b = mag[k], c = mag[k + 1];
        double den = a - 2 * b + c;
        if (den < 0) off = 0.5 * (a - c) / den;
    }
    return (k + off) / (N * dt);
}

}  // namespace unifsi
