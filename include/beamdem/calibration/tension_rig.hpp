// beamdem/calibration/tension_rig.hpp: the rig of the virtual tension tests
// (calibration/elastic.hpp elastic_test_with, calibration/strength.hpp tension_strength):
// smooth platens, relaxation masses, and the sample's double particles in the scalar of
// the law's space.
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <vector>

namespace beamdem::calibration::detail {

/// Smooth platens: after the bonds, records the bond force along `axis` on every platen
/// particle and removes it, so the platens keep their coordinate along the axis but move
/// and turn freely otherwise. Must be the last effect of the scene.
template <class Sp>
struct smooth_platens {
  using space_type = Sp;
  int axis = 0;
  std::vector<index_t> lo, hi;
  std::vector<double> f_lo, f_hi;  ///< recorded axial bond force per member (N)
  double F_lo = 0, F_hi = 0;

  template <class Scene>
  void accumulate(Scene& s) {
    auto take = [&](const std::vector<index_t>& m, std::vector<double>& f, double& F) {
      f.resize(m.size());
      F = 0;
      for (std::size_t k = 0; k < m.size(); ++k) {
        f[k] = s.p.f(axis, m[k]);
        F += f[k];
        s.p.f(axis, m[k]) = 0;
      }
    };
    take(lo, f_lo, F_lo);
    take(hi, f_hi, F_hi);
  }
};

/// The tension test's set-up shared by elastic_test and tension_strength: relaxation
/// masses (m_i proportional to R_i, file comment) and the two platen layers, the particles
/// within `end_layer` mean diameters of the faces normal to `axis`.
template <class Sp, class Sample>
void set_up_tension(particles<Sp>& p, smooth_platens<Sp>& pl, const Sample& smp, int axis, double end_layer) {
  using S = typename Sp::scalar;
  const double Rm = smp.mean_radius, layer = end_layer * 2 * Rm;
  pl.axis = axis;
  for (index_t i = 0; i < p.size(); ++i) {
    const double R = double(p.radius(i)), m = 1500.0 * 4.0 / 3.0 * std::numbers::pi * Rm * Rm * R;
    p.set_mass(i, S(m), S(0.4 * m * R * R));
    if (smp.p.x(axis, i) - smp.lo(axis) < layer) pl.lo.push_back(i);
    else if (smp.hi(axis) - smp.p.x(axis, i) < layer) pl.hi.push_back(i);
  }
  if (pl.lo.empty() || pl.hi.empty()) beamdem::detail::fail("calibration: a platen layer holds no particle");
}

/// Sets particle i's position from double coordinates (with the low parts in float).
template <class Sp, class V>
void set_position(particles<Sp>& p, index_t i, const V& x) {
  using S = typename Sp::scalar;
  p.x.col(i) = x.template cast<S>();
  if constexpr (particles<Sp>::compensated)
    p.x_lo.col(i) = (x - p.x.col(i).template cast<double>()).template cast<S>();
}

/// Particle i's position in double (with the low parts in float).
template <class Sp>
Eigen::Matrix<double, Sp::dim, 1> position(const particles<Sp>& p, index_t i) {
  Eigen::Matrix<double, Sp::dim, 1> x = p.x.col(i).template cast<double>();
  if constexpr (particles<Sp>::compensated) x += p.x_lo.col(i).template cast<double>();
  return x;
}

/// The sample's particles in the scalar of Sp; in float the low parts of the positions
/// (particles::x_lo) keep the double coordinates' digits.
template <class Sp, class Sample>
particles<Sp> particles_in(const Sample& smp) {
  if constexpr (std::is_same_v<typename Sp::scalar, double>) {
    return smp.p;
  } else {
    using S = typename Sp::scalar;
    particles<Sp> p;
    p.resize(smp.p.size());
    for (index_t i = 0; i < p.size(); ++i) {
      p.set(i, smp.p.x.col(i).template cast<S>(), S(smp.p.radius(i)), S(1500));
      set_position(p, i, smp.p.x.col(i));
    }
    return p;
  }
}

}  // namespace beamdem::calibration::detail
