#pragma once
/// @file
/// RK4 with extrapolated loads, Eq. (3.43): when the loads come from a flow solver they are known
/// only at past steps, so each load component is fitted by a least-squares polynomial of order r
/// through the latest N samples and evaluated at the RK4 stage times t_n, t_n + h/2, t_n + h.
/// The dissertation gives neither r nor N; defaults r = 2, N = 5, lower order during start-up.
///
/// The load type must form a vector space: `Load + Load` and `double * Load`.

#include <Eigen/Dense>
#include <deque>
#include <utility>

namespace flapsim::integrate {

/// Weights w_j with p(τ) = Σ w_j g_j for the least-squares polynomial of order `order` through
/// the samples (t_j, g_j): w = A (AᵀA)⁻¹ φ(τ), A_jk = ((t_j - t_ref)/s)^k, φ_k = ((τ - t_ref)/s)^k.
inline Eigen::VectorXd extrapolation_weights(const std::deque<double>& t, double tau, int order) {
  const int n = static_cast<int>(t.size());
  const int p = std::min(order, n - 1);
  const double t_ref = t.back();
  const double s = n > 1 ? (t.back() - t.front()) : 1.0;
  Eigen::MatrixXd A(n, p + 1);
  for (int j = 0; j < n; ++j)
    for (int k = 0; k <= p; ++k) A(j, k) = std::pow((t[j] - t_ref) / s, k);
  Eigen::VectorXd phi(p + 1);
  for (int k = 0; k <= p; ++k) phi[k] = std::pow((tau - t_ref) / s, k);
  return A * (A.transpose() * A).ldlt().solve(phi);
}

/// Load history and settings of the extrapolated scheme.
template <class Load>
struct LoadHistory {
  int order = 2;    ///< r
  int samples = 5;  ///< N
  std::deque<double> t;
  std::deque<Load> loads;

  void push(double tn, Load L) {
    t.push_back(tn);
    loads.push_back(std::move(L));
    while (static_cast<int>(t.size()) > samples) {
      t.pop_front();
      loads.pop_front();
    }
  }
  void clear() {
    t.clear();
    loads.clear();
  }
  Load at(double tau) const {
    const Eigen::VectorXd w = extrapolation_weights(t, tau, order);
    Load out = w[0] * loads[0];
    for (std::size_t j = 1; j < loads.size(); ++j) out = out + w[static_cast<int>(j)] * loads[j];
    return out;
  }
};

/// One step: the load at (t_n, y_n) is appended to the history (what a flow solver returns at
/// t_n), then RK4 runs with the extrapolated load at its stage times.
template <class System>
void extrapolated_rk4_step(const System& sys, double t, typename System::State& y, double h,
                           LoadHistory<typename System::Load>& hist) {
  using State = typename System::State;
  hist.push(t, sys.load(t, y));
  const auto L0 = hist.at(t), Lh = hist.at(t + 0.5 * h), L1 = hist.at(t + h);
  const auto axpy = [](const State& a, double s, const State& b) {
    State r;
    for (std::size_t i = 0; i < a.size(); ++i) r[i] = a[i] + s * b[i];
    return r;
  };
  const State k1 = sys.derivative(t, y, L0);
  const State k2 = sys.derivative(t + 0.5 * h, axpy(y, 0.5 * h, k1), Lh);
  const State k3 = sys.derivative(t + 0.5 * h, axpy(y, 0.5 * h, k2), Lh);
  const State k4 = sys.derivative(t + h, axpy(y, h, k3), L1);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

}  // namespace flapsim::integrate
