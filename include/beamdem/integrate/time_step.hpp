// beamdem/integrate/time_step.hpp: the highest natural frequency of a scene measured by
// power iteration on M^-1/2 K M^-1/2, K applied by finite differences of the scene's
// forces. A check of the per-particle estimate scene::critical_dt() (which is what the
// integrator uses) and a tool for stability studies; it costs `iterations` force
// evaluations. Double precision scenes only (finite differences need the digits).
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/detail/parallel.hpp>

#include <cmath>
#include <cstdint>
#include <random>

namespace beamdem {

template <class S>
struct measured_frequency {
  S omega_max;     ///< highest angular frequency found (rad/s): a lower bound that converges from below
  S critical_dt;   ///< 2 / omega_max: the true critical step is at most this
  int iterations;
};

/// Power iteration for the largest eigenvalue of M^-1/2 K M^-1/2 (linearised about the
/// current state; prescribed particles held fixed). The scene's state is restored.
template <class Scene>
measured_frequency<typename Scene::S> measure_highest_frequency(Scene& s, int iterations = 200,
                                                                std::uint64_t seed = 1) {
  using S = typename Scene::S;
  static_assert(std::is_same_v<S, double>, "beamdem::measure_highest_frequency: needs a double-precision scene");
  constexpr int D = Scene::D, A = Scene::space_type::angular_dim;
  auto& p = s.p;
  const index_t n = p.size();
  s.prepare();
  const auto x0 = p.x;
  const auto q0 = p.q;
  const auto v0 = p.v;
  const auto w0 = p.w;
  p.v.setZero();  // linearise the elastic part only (no damping forces)
  p.w.setZero();
  s.compute_forces();
  const auto f0 = p.f;
  const auto t0 = p.t;
  Eigen::Matrix<S, D, Eigen::Dynamic> zx(D, n);
  Eigen::Matrix<S, A, Eigen::Dynamic> zr(A, n);
  std::mt19937_64 gen(seed);
  std::normal_distribution<S> g(0, 1);
  for (index_t i = 0; i < n; ++i) {
    const S free = p.inv_mass(i) > 0 ? 1 : 0;
    for (int d = 0; d < D; ++d) zx(d, i) = free * g(gen);
    for (int d = 0; d < A; ++d) zr(d, i) = free * g(gen);
  }
  S lambda = 0;
  // length scale of the perturbation: 1e-7 of the mean radius, in mass-scaled units
  const S Rm = p.radius.mean();
  for (int it = 0; it < iterations; ++it) {
    const S norm = std::sqrt(zx.squaredNorm() + zr.squaredNorm());
    zx /= norm;
    zr /= norm;
    // perturb x by eps M^-1/2 z
    S eps = 0;
    for (index_t i = 0; i < n; ++i) eps = std::max(eps, std::sqrt(p.inv_mass(i)));
    eps = S(1e-7) * Rm / (eps > 0 ? eps : S(1)) * std::sqrt(S(n));
    for (index_t i = 0; i < n; ++i) {
      p.x.col(i) = x0.col(i) + eps * std::sqrt(p.inv_mass(i)) * zx.col(i);
      const typename Scene::space_type::angular dr = eps * std::sqrt(p.inv_inertia(i)) * zr.col(i);
      p.set_orientation(i, advance(from_coeffs<typename Scene::space_type>(q0.col(i)), dr, S(1)));
    }
    s.compute_forces();
    S rq = 0;
    for (index_t i = 0; i < n; ++i) {
      const auto kx = (-(p.f.col(i) - f0.col(i)) / eps * std::sqrt(p.inv_mass(i))).eval();
      const auto kr = (-(p.t.col(i) - t0.col(i)) / eps * std::sqrt(p.inv_inertia(i))).eval();
      rq += kx.dot(zx.col(i)) + kr.dot(zr.col(i));
      zx.col(i) = kx;
      zr.col(i) = kr;
    }
    lambda = rq;
  }
  p.x = x0;
  p.q = q0;
  p.v = v0;
  p.w = w0;
  s.compute_forces();
  if (!(lambda > 0)) detail::fail("measure_highest_frequency: no positive stiffness found (lambda = ", lambda, ")");
  const S omega = std::sqrt(lambda);
  return {omega, S(2) / omega, iterations};
}

}  // namespace beamdem
