// Test fixtures: small bonded systems built without the packer.
#pragma once

#include <beamdem/beamdem.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace beamdem::test {

/// Closed-form Euler-Bernoulli section properties of a beam of radius a.
struct section {
  double a, S, I, J;
  explicit section(double a_) : a(a_), S(std::numbers::pi * a_ * a_), I(std::numbers::pi * std::pow(a_, 4) / 4), J(2 * I) {}
};

/// The two bond laws as tags for tests templated over them: law<Sp>, and make<Sp>() with
/// the parameters of millimetre bonds of a stiff polymer (E_mu = E_c = 2 GPa).
struct beam_law {
  template <class Sp>
  using law = cohesive_beam<Sp>;
  template <class Sp>
  static law<Sp> make() {
    return law<Sp>(typename Sp::scalar(2e9), typename Sp::scalar(0.5));
  }
};
struct bpm_law {
  template <class Sp>
  using law = parallel_bond<Sp>;
  template <class Sp>
  static law<Sp> make() {
    return law<Sp>(typename Sp::scalar(2e9), typename Sp::scalar(0.5), typename Sp::scalar(2.5));
  }
};

template <class Sp>
typename Sp::vector vec(double x, double y, double z = 0) {
  typename Sp::vector v;
  v(0) = static_cast<typename Sp::scalar>(x);
  v(1) = static_cast<typename Sp::scalar>(y);
  if constexpr (Sp::dim == 3) v(2) = static_cast<typename Sp::scalar>(z);
  return v;
}

/// Orientation turned by `angle` about z (2D) or about `axis` (3D).
template <class Sp>
typename Sp::orientation turned(double angle, Eigen::Vector3d axis = Eigen::Vector3d::UnitZ()) {
  using S = typename Sp::scalar;
  if constexpr (Sp::dim == 2)
    return typename Sp::orientation(static_cast<S>(angle));
  else
    return typename Sp::orientation(Eigen::AngleAxis<S>(static_cast<S>(angle), axis.normalized().cast<S>()));
}

/// A jittered cubic (square) lattice of polydisperse spheres, nx x ny (x nz) sites of
/// spacing h, bonded to neighbours closer than cut_over_h * h (1.5: face and edge diagonals). Deterministic from the seed.
template <class Sp>
struct lattice_cluster {
  particles<Sp> p;
  std::vector<bond_pair> pairs;

  lattice_cluster(int nx, int ny, int nz, double h, double rho, unsigned seed, double jitter = 0.1, double cut_over_h = 1.5) {
    std::mt19937_64 gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int nzz = Sp::dim == 3 ? nz : 1;
    p.resize(nx * ny * nzz);
    beamdem::index_t k = 0;
    for (int iz = 0; iz < nzz; ++iz)
      for (int iy = 0; iy < ny; ++iy)
        for (int ix = 0; ix < nx; ++ix, ++k) {
          const double R = h * (0.4 + 0.08 * u(gen));
          auto x = vec<Sp>(h * (ix + jitter * u(gen)), h * (iy + jitter * u(gen)),
                           Sp::dim == 3 ? h * (iz + jitter * u(gen)) : 0.0);
          p.set(k, x, static_cast<typename Sp::scalar>(R), static_cast<typename Sp::scalar>(rho));
        }
    const double cut = cut_over_h * h;
    for (beamdem::index_t i = 0; i < p.size(); ++i)
      for (beamdem::index_t j = i + 1; j < p.size(); ++j)
        if ((p.x.col(j) - p.x.col(i)).template cast<double>().norm() < cut) pairs.push_back({i, j});
  }
};

/// A straight chain of 20 beams along x (radius R = 1 mm, E_mu 2 GPa, r_mu 0.5, nu_mu 0.3),
/// clamped at particle 0, with an optional detached row of `extra` particles above it (the
/// last one unbonded). tip_load() deflects the tip by 1e-4 L, in the geometrically linear
/// range, where the beam elements reproduce the cantilever w = P L^3 / (3 E I) exactly.
/// With a stiffness_factor c the beams' E_mu is c E: tip_load() is c times as large and
/// deflects the tip as far (the same chain with forces in another unit).
template <int D>
struct chain {
  using Sp = space<D, double>;
  using law = cohesive_beam<Sp>;
  using sc = scene<Sp, bond_forces<law>, external_loads<Sp>>;
  static constexpr int n = 21;
  static constexpr double R = 1e-3, E = 2e9, r_mu = 0.5, nu = 0.3;
  double E_mu;  ///< Pa: E times the stiffness factor
  sc s;
  double L = 2 * R * (n - 1), EI = E_mu * section(r_mu * R).I;

  explicit chain(int extra = 0, double stiffness_factor = 1)
      : E_mu(E * stiffness_factor), s{particles<Sp>{}, bond_forces<law>(law(E_mu, r_mu, nu)), external_loads<Sp>{}} {
    s.p.resize(n + extra);
    std::vector<bond_pair> pairs;
    for (int k = 0; k < n; ++k) {
      s.p.set(k, vec<Sp>(2 * R * k, 0, 0), R, 1500);
      if (k > 0) pairs.push_back({k - 1, k});
    }
    for (int k = 0; k < extra; ++k) {  // a detached row above the chain
      s.p.set(n + k, vec<Sp>(2 * R * k, 10 * R, 0), R, 1500);
      if (k > 0 && k < extra - 1) pairs.push_back({n + k - 1, n + k});  // the last one stays unbonded
    }
    s.p.prescribe(0);
    s.template get<bond_forces<law>>().connect(s.p, pairs);
  }
  const bonds<Sp, law>& b() const { return s.template get<bond_forces<law>>().b; }
  double tip_load() const { return 1e-4 * 3 * EI / (L * L); }
  double deflection(double P) const { return P * L * L * L / (3 * EI); }  ///< the closed form
  /// Loads the tip by P along axis dir.
  void load_tip(double P, int dir) {
    typename Sp::vector F = Sp::vector::Zero();
    F(dir) = P;
    s.template get<external_loads<Sp>>().add(n - 1, F);
  }
};

}  // namespace beamdem::test
