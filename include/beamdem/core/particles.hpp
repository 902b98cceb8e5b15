// beamdem/core/particles.hpp: structure-of-arrays particle storage.
//
// Every particle is a sphere of radius R and density rho, also in 2D, where spheres move
// in the xy plane (a monolayer): mass m = 4/3 pi rho R^3 and inertia I = 2/5 m R^2 in
// both dimensions, so a 3D run confined to a plane is exactly the 2D run (docs/model.md).
// Columns are fixed-size Eigen vectors: x.col(i) is a space::vector, and whole-array
// updates (x += dt * v) vectorise.
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/space.hpp>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <type_traits>
#include <vector>

namespace beamdem {

template <Space Sp>
struct particles {
  using space_type = Sp;
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using angular = typename Sp::angular;
  using orientation = typename Sp::orientation;
  static constexpr int D = Sp::dim;
  static constexpr int A = Sp::angular_dim;
  static constexpr int O = Sp::orientation_dim;

  template <int Rows>
  using columns = Eigen::Matrix<S, Rows, Eigen::Dynamic>;
  using values = Eigen::Array<S, Eigen::Dynamic, 1>;

  columns<D> x;  ///< position (m)
  /// Float only (`compensated`): the low part of the position (m), the rounding the
  /// compensated drift carries from step to step; the position is x + x_lo, |x_lo| <=
  /// ulp(x) / 2. Bond chords add it (laws/cohesive_beam.hpp), so a float beam sees its
  /// elongation to the precision of its length, not of its coordinates (docs/model.md,
  /// "Float dynamics"). Empty in double, where positions hold the digits already.
  columns<D> x_lo;
  static constexpr bool compensated = std::is_same_v<S, float>;
  columns<D> v;  ///< velocity (m/s)
  columns<D> f;  ///< force (N), rebuilt every step
  columns<O> q;  ///< orientation coefficients (2D angle in rad; 3D quaternion x, y, z, w)
  columns<A> w;  ///< angular velocity (rad/s), world frame
  columns<A> t;  ///< torque (N m), world frame, rebuilt every step
  values radius;       ///< R (m)
  values mass;         ///< m (kg)
  values inv_mass;     ///< 1/m, or 0 for a particle whose motion is prescribed
  values inertia;      ///< I (kg m^2), sphere: 2/5 m R^2
  values inv_inertia;  ///< 1/I, or 0 for a particle whose rotation is prescribed
  std::vector<std::int32_t> group;  ///< group id (0 = free bulk); driven groups use ids > 0

  index_t size() const { return static_cast<index_t>(radius.size()); }

  /// Sets the count to n; new particles must then be defined with set(). Use this to
  /// build large packings (add() re-allocates every column each call).
  void resize(index_t n) {
    if (n < 0) detail::fail("particle count n = ", n, " must be >= 0");
    const index_t before = size();
    x.conservativeResize(Eigen::NoChange, n);
    if constexpr (compensated) {
      x_lo.conservativeResize(Eigen::NoChange, n);
      if (n > before) x_lo.rightCols(n - before).setZero();
    }
    v.conservativeResize(Eigen::NoChange, n);
    f.conservativeResize(Eigen::NoChange, n);
    q.conservativeResize(Eigen::NoChange, n);
    w.conservativeResize(Eigen::NoChange, n);
    t.conservativeResize(Eigen::NoChange, n);
    radius.conservativeResize(n);
    mass.conservativeResize(n);
    inv_mass.conservativeResize(n);
    inertia.conservativeResize(n);
    inv_inertia.conservativeResize(n);
    group.resize(static_cast<std::size_t>(n));
  }

  /// Defines particle i as a sphere at `pos`, at rest, unrotated.
  void set(index_t i, const vector& pos, S R, S rho, std::int32_t group_id = 0) {
    require_index("particle index i", i, size());
    for (int d = 0; d < D; ++d) require_finite("particle position coordinate", pos(d));
    require_positive("particle radius R", R);
    require_positive("particle density rho", rho);
    x.col(i) = pos;
    if constexpr (compensated) x_lo.col(i).setZero();
    v.col(i).setZero();
    f.col(i).setZero();
    q.col(i) = to_coeffs(identity());
    w.col(i).setZero();
    t.col(i).setZero();
    const S m = S(4) / S(3) * std::numbers::pi_v<S> * rho * R * R * R;
    radius(i) = R;
    mass(i) = m;
    inv_mass(i) = S(1) / m;
    inertia(i) = S(2) / S(5) * m * R * R;
    inv_inertia(i) = S(1) / inertia(i);
    group[static_cast<std::size_t>(i)] = group_id;
  }

  /// Overrides mass m (kg) and inertia I (kg m^2) of particle i (a lumped or scaled mass).
  void set_mass(index_t i, S m, S I) {
    require_index("particle index i", i, size());
    require_positive("particle mass m (kg)", m);
    require_positive("particle inertia I (kg m^2)", I);
    const bool prescribed = is_prescribed(i);
    mass(i) = m;
    inertia(i) = I;
    inv_mass(i) = prescribed ? S(0) : S(1) / m;
    inv_inertia(i) = prescribed ? S(0) : S(1) / I;
  }

  /// Appends a sphere (see set()); returns its index. O(N) per call: for small systems.
  index_t add(const vector& pos, S R, S rho, std::int32_t group_id = 0) {
    const index_t i = size();
    resize(i + 1);
    try {
      set(i, pos, R, rho, group_id);
    } catch (...) {
      resize(i);
      throw;
    }
    return i;
  }

  /// Chord x_j - x_i (m), with the low parts in float: the difference of neighbours'
  /// coordinates is exact (Sterbenz), so the chord carries the precision of its length.
  vector chord(index_t i, index_t j) const {
    if constexpr (compensated)
      return (x.col(j) - x.col(i)) + (x_lo.col(j) - x_lo.col(i));
    else
      return x.col(j) - x.col(i);
  }

  orientation orientation_of(index_t i) const { return from_coeffs<Sp>(q.col(i)); }
  /// Sets the orientation of particle i. 2D: the angle is wrapped into (-pi, pi] (the beam
  /// law folds sums of wrapped angles only); 3D: the quaternion is normalised, so any
  /// non-zero multiple of a rotation's quaternion means that rotation. A non-finite angle,
  /// or a zero or non-finite quaternion, is refused with the particle and the value.
  void set_orientation(index_t i, const orientation& o) {
    require_index("set_orientation: particle index i", i, size());
    if constexpr (D == 2) {
      if (!std::isfinite(static_cast<double>(o.angle())))
        detail::fail("set_orientation: particle ", i, " angle = ", o.angle(), " rad must be finite");
      q(0, i) = wrap_angle(o.angle());
    } else {
      q.col(i) = unit_orientation_coeffs(o.coeffs(), i, "set_orientation");
    }
  }

  /// Prescribed motion: the integrator moves the particle at its velocity but forces
  /// and torques no longer change that velocity.
  void prescribe(index_t i) {
    inv_mass(i) = S(0);
    inv_inertia(i) = S(0);
  }
  bool is_prescribed(index_t i) const { return inv_mass(i) == S(0); }
  /// Undoes prescribe(): forces and torques move particle i again.
  void release(index_t i) {
    inv_mass(i) = S(1) / mass(i);
    inv_inertia(i) = S(1) / inertia(i);
  }

  /// Kick: v += dt f/m, w += dt t/I for particle i (prescribed particles keep theirs).
  void kick(index_t i, S dt) {
    v.col(i) += (dt * inv_mass(i)) * f.col(i);
    w.col(i) += (dt * inv_inertia(i)) * t.col(i);
  }

  /// Drift: x += dt v, and the orientation turned at w for dt, exactly (2D: angle
  /// wrapped; 3D: exponential map, renormalised; core/space.hpp advance()).
  void drift(index_t i, S dt) {
    if constexpr (compensated) {
      // compensated (Kahan-Babuska) sum: the increment's digits that x cannot hold stay in
      // x_lo instead of being lost every step (float dynamics heat up without it)
      for (int d = 0; d < D; ++d) {
        const S y = dt * v(d, i) + x_lo(d, i);
        const S t = x(d, i) + y;
        x_lo(d, i) = y - (t - x(d, i));
        x(d, i) = t;
      }
    } else {
      x.col(i) += dt * v.col(i);
    }
    if constexpr (D == 2)
      q(0, i) = wrap_angle(q(0, i) + w(0, i) * dt);
    else
      q.col(i) = advance(orientation(q(3, i), q(0, i), q(1, i), q(2, i)), angular(w.col(i)), dt).coeffs();
  }

  void clear_loads() {
    f.setZero();
    t.setZero();
  }

  /// The unit quaternion (x, y, z, w) of a non-zero, finite c, or an error naming the
  /// particle and the value. Scaled by the largest component first, so that 1e-30 c
  /// normalises as well as c does (no underflow of the squared norm).
  template <class Coeffs>
  static Eigen::Matrix<S, 4, 1> unit_orientation_coeffs(const Coeffs& c, index_t i, const char* where)
    requires(D == 3)
  {
    const Eigen::Matrix<S, 4, 1> v = c;
    // std::isfinite before any arithmetic or ordered comparison: a NaN or inf there raises
    // FE_INVALID, which the sanitizer preset traps (BEAMDEM_FPE_TRAPS)
    const bool finite = std::isfinite(v(0)) && std::isfinite(v(1)) && std::isfinite(v(2)) && std::isfinite(v(3));
    const S big = finite ? v.cwiseAbs().maxCoeff() : S(0);
    if (!finite || !(big > S(0)))
      detail::fail(where, ": particle ", i, " orientation quaternion (w, x, y, z) = (", v(3), ", ", v(0), ", ", v(1), ", ",
                   v(2), ") must be finite and non-zero");
    const Eigen::Matrix<S, 4, 1> u = v / big;
    return u / u.norm();
  }

  static orientation identity() {
    if constexpr (D == 2)
      return orientation(S(0));
    else
      return orientation::Identity();
  }

};

/// The particles listed in `keep`, in that order, with every column (state, mass, group)
/// copied: the subset of a packing that a cut keeps (packing/carve.hpp).
template <Space Sp>
particles<Sp> subset(const particles<Sp>& p, const std::vector<index_t>& keep) {
  for (const index_t i : keep) require_index("subset: particle index", i, p.size());
  particles<Sp> out;
  out.x = p.x(Eigen::all, keep);
  if constexpr (particles<Sp>::compensated) out.x_lo = p.x_lo(Eigen::all, keep);
  out.v = p.v(Eigen::all, keep);
  out.f = p.f(Eigen::all, keep);
  out.q = p.q(Eigen::all, keep);
  out.w = p.w(Eigen::all, keep);
  out.t = p.t(Eigen::all, keep);
  out.radius = p.radius(keep);
  out.mass = p.mass(keep);
  out.inv_mass = p.inv_mass(keep);
  out.inertia = p.inertia(keep);
  out.inv_inertia = p.inv_inertia(keep);
  out.group.reserve(keep.size());
  for (const index_t i : keep) out.group.push_back(p.group[static_cast<std::size_t>(i)]);
  return out;
}

}  // namespace beamdem
