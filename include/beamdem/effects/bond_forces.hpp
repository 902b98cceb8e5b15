// beamdem/effects/bond_forces.hpp: the bonds of one law as a scene effect.
//
// accumulate() runs two loops: over bonds (each bond's loads into bonds::load, nothing
// scattered) and over particles (each sums its bonds' loads in CSR order). No atomics,
// and the same sums in the same order for any thread count: results are bit-identical
// for 1 and 2 threads. If the scene also names rayleigh_damping, the stiffness-
// proportional part beta K v is added in the bond loop (docs/model.md, "Damping").
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/detail/parallel.hpp>
#include <beamdem/laws/bond_law.hpp>
#include <beamdem/laws/cohesive_beam.hpp>
#include <beamdem/laws/failure.hpp>
#include <beamdem/stress/zhou.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace beamdem {

template <Space Sp>
struct rayleigh_damping;

/// The bonds of one law (a BondLaw, laws/bond_law.hpp) as a scene effect.
template <BondLaw Law>
struct bond_forces {
  using space_type = typename Law::space_type;
  using Sp = space_type;
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using angular = typename Sp::angular;

  Law law;
  bonds<Sp, Law> b;

  /// A beam that broke (recorded only when the law's failure criterion is enabled).
  struct breakage {
    index_t bond;
    S time;                ///< s
    vector position;       ///< bond midpoint at failure (m)
    failure_mode mode;
    S energy;              ///< strain energy released (J)
    template <class Archive>
    void fields(Archive& a) {  // io/checkpoint.hpp
      a(bond, time, position, mode, energy);
    }
  };
  std::vector<breakage> broken_log;  ///< in order of failure (bond order within a step)
  S broken_energy = S(0);           ///< total strain energy of the broken beams (J)

  explicit bond_forces(Law l) : law(std::move(l)) {}
  bond_forces(Law l, bonds<Sp, Law> bb) : law(std::move(l)), b(std::move(bb)) {}

  /// Bonds every pair in the particles' current configuration (the stress-free state).
  void connect(const particles<Sp>& p, const std::vector<bond_pair>& pairs) { b.add_all(law, p, pairs); }

  template <class Scene>
  void prepare(Scene& s) {
    if (!b.adjacency_valid(s.p.size())) b.build_adjacency(s.p.size());
  }

  template <class Scene>
  void accumulate(Scene& s) {
    constexpr bool damped = Scene::template has<rayleigh_damping<Sp>>;
    S beta = S(0);
    if constexpr (damped) beta = s.template get<rayleigh_damping<Sp>>().beta;
    if constexpr (local_criterion) {
      compute_bond_loads<damped>(s.p, beta);
      if (check_local_stress(s.p) > 0) record_breakages(s.p, s.time);
    } else if constexpr (Law::can_break) {
      if (compute_bond_loads<damped>(s.p, beta) > 0) record_breakages(s.p, s.time);
    } else {
      compute_bond_loads<damped>(s.p, beta);
    }
    gather(s.p);
  }

  index_t broken_count() const { return static_cast<index_t>(broken_log.size()); }

  /// Checkpoints (io/checkpoint.hpp): every bond's law state (the broken flags among it),
  /// the last loads, the breakage log and the released energy. The bond ends are the
  /// scene's configuration, checked by count.
  template <class Archive>
  void state(Archive& a) {
    std::uint64_t n = b.ends.size();
    a(n);
    if (n != b.ends.size()) detail::fail("bond_forces: a checkpoint of ", n, " bonds, this scene has ", b.ends.size());
    a(b.state, b.load, broken_log, broken_energy);
  }

  /// Whether the criterion reads the local stress (local_tensile_stress): it is then
  /// checked after the bond loop, over all bonds at once, not per bond inside it.
  static constexpr bool local_criterion = requires { Law::failure_type::local_stress; };

  /// Loop 1: loads of every bond (broken bonds carry none). With a failure criterion, a
  /// beam whose stresses reach its strength is flagged (state.broken = 1 + mode) and
  /// carries no load from this evaluation on; returns the number of newly broken beams.
  template <bool Damped>
  std::int64_t compute_bond_loads(const particles<Sp>& p, S beta = S(0)) {
    const auto& x = p.x;
    const auto& q = p.q;
    const S* x_lo = nullptr;  // low parts of float positions (particles::x_lo)
    if constexpr (particles<Sp>::compensated) x_lo = p.x_lo.data();
    (void)x_lo;
    auto one = [&](std::int64_t k) -> std::int64_t {
      auto& st = b.state[static_cast<std::size_t>(k)];
      auto& out = b.load[static_cast<std::size_t>(k)];
      if (st.broken) {
        out = bond_load<Sp>{};
        return 0;
      }
      const index_t i = b.ends[static_cast<std::size_t>(k)][0], j = b.ends[static_cast<std::size_t>(k)][1];
      const auto d = Law::deform_chord(st, p.chord(i, j), q.col(i), q.col(j));
      out = Law::loads(st, d);
      if constexpr (Law::can_break && !local_criterion) {
        const failure_mode m = law.failure.check(k, Law::stresses(st, d, out));
        if (m != failure_mode::none) {
          st.broken = static_cast<std::uint8_t>(1 + static_cast<int>(m));
          out = bond_load<Sp>{};
          return 1;
        }
      }
      if constexpr (Damped) {
        const end_rates<Sp> r{p.v.col(i), p.v.col(j), p.w.col(i), p.w.col(j)};
        const bond_load<Sp> dl = Law::damping(st, d.n, d.L, r, beta);
        out.f += dl.f;
        out.mi += dl.mi;
        out.mj += dl.mj;
      }
      return 0;
    };
    if constexpr (Law::can_break) {
      return detail::ordered_sum<std::int64_t>(b.size(), 0, one);
    } else if constexpr (batched) {
      // W bonds per SIMD batch; lanes the batch leaves (broken, large angles) and the
      // last n mod W bonds take the scalar path. Batches are fixed by bond index, not by
      // thread, so results stay bit-identical for any thread count.
      constexpr int W = detail::batch_width<S>;
      const std::int64_t nb = b.size() / W;
      detail::parallel_for(
          nb,
          [&](std::int64_t c) {
            const std::size_t k0 = static_cast<std::size_t>(c) * W;
            S nL[W][4];
            const unsigned rest = Law::template batch_loads<W>(&b.state[k0], &b.ends[k0], x.data(), q.data(),
                                                               &b.load[k0], nL, x_lo);
            for (int l = 0; l < W; ++l) {
              const std::int64_t k = static_cast<std::int64_t>(k0) + l;
              if (rest >> l & 1u) {
                one(k);
              } else if constexpr (Damped) {
                const index_t i = b.ends[k0 + l][0], j = b.ends[k0 + l][1];
                const end_rates<Sp> r{p.v.col(i), p.v.col(j), p.w.col(i), p.w.col(j)};
                const bond_load<Sp> dl = Law::damping(b.state[k0 + l], vector(nL[l][0], nL[l][1], nL[l][2]), nL[l][3], r, beta);
                auto& out = b.load[k0 + l];
                out.f += dl.f;
                out.mi += dl.mi;
                out.mj += dl.mj;
              }
            }
          },
          detail::parallel_threshold / W);
      for (std::int64_t k = nb * W; k < b.size(); ++k) one(k);
      return 0;
    } else {
      detail::parallel_for(b.size(), one);
      return 0;
    }
  }

  /// Whether the bond loop evaluates SIMD batches of bonds: the law has batch_loads
  /// (laws/cohesive_beam.hpp: 3D) and no failure criterion (which needs the scalar
  /// deformations of every bond).
  static constexpr bool batched = !Law::can_break && requires(const typename Law::state* st, const bond_pair* e,
                                                              const S* v, bond_load<Sp>* o, S (*nl)[4]) {
    Law::template batch_loads<detail::batch_width<S>>(st, e, v, v, o, nl);
  };

  /// The local tensile stress criterion, after the bond loop: the Zhou tensor M_k and the
  /// volume V_k = v_k / phi of every particle, summed over `smoothing` rings of unbroken
  /// bonds, give each particle's local stress sum M / sum V; a beam whose n . sigma_b . n
  /// (sigma_b the mean of its ends' stresses) reaches its strength is flagged and its load
  /// of this evaluation dropped. Loads are those just computed (their damping part, if any,
  /// included). Returns the number of newly broken beams.
  std::int64_t check_local_stress(const particles<Sp>& p) {
    constexpr int D = Sp::dim;
    using tensor = stress_tensor<D>;
    const auto& crit = law.failure;
    const std::size_t n = static_cast<std::size_t>(p.size());
    local_M_.resize(n);
    local_V_.resize(n);
    detail::parallel_for(p.size(), [&](std::int64_t pi) {
      tensor m = tensor::Zero();
      for (index_t e = b.offset[static_cast<std::size_t>(pi)]; e < b.offset[static_cast<std::size_t>(pi) + 1]; ++e) {
        const index_t k = b.entry[static_cast<std::size_t>(e)] >> 1;
        const auto& ends = b.ends[static_cast<std::size_t>(k)];
        const vector d = p.x.col(ends[1]) - p.x.col(ends[0]);
        const vector f_on_0 = -b.load[static_cast<std::size_t>(k)].f;
        m += bond_dipole(f_on_0, d);  // the same dipole at both ends
      }
      local_M_[static_cast<std::size_t>(pi)] = m / 2;
      const double r = double(p.radius(pi));
      local_V_[static_cast<std::size_t>(pi)] =
          (D == 3 ? 4.0 / 3.0 * std::numbers::pi * r * r * r : std::numbers::pi * r * r * crit.thickness) / crit.phi;
    });
    for (int pass = 0; pass < crit.smoothing; ++pass) {
      smooth_M_.resize(n);
      smooth_V_.resize(n);
      // each pass adds the neighbours' sums of the previous one: the halo grows by a ring
      detail::parallel_for(p.size(), [&](std::int64_t pi) {
        tensor m = local_M_[static_cast<std::size_t>(pi)];
        double v = local_V_[static_cast<std::size_t>(pi)];
        for (index_t e = b.offset[static_cast<std::size_t>(pi)]; e < b.offset[static_cast<std::size_t>(pi) + 1]; ++e) {
          const index_t code = b.entry[static_cast<std::size_t>(e)];
          const auto& st = b.state[static_cast<std::size_t>(code >> 1)];
          if (st.broken) continue;
          const index_t o = b.ends[static_cast<std::size_t>(code >> 1)][(code & 1) ? 0 : 1];
          m += local_M_[static_cast<std::size_t>(o)];
          v += local_V_[static_cast<std::size_t>(o)];
        }
        smooth_M_[static_cast<std::size_t>(pi)] = m;
        smooth_V_[static_cast<std::size_t>(pi)] = v;
      });
      std::swap(local_M_, smooth_M_);
      std::swap(local_V_, smooth_V_);
    }
    return detail::ordered_sum<std::int64_t>(b.size(), 0, [&](std::int64_t k) -> std::int64_t {
      auto& st = b.state[static_cast<std::size_t>(k)];
      if (st.broken) return 0;
      const index_t i = b.ends[static_cast<std::size_t>(k)][0], j = b.ends[static_cast<std::size_t>(k)][1];
      const tensor sb = (local_M_[static_cast<std::size_t>(i)] / local_V_[static_cast<std::size_t>(i)] +
                         local_M_[static_cast<std::size_t>(j)] / local_V_[static_cast<std::size_t>(j)]) / 2;
      Eigen::Matrix<double, D, 1> u = (p.x.col(j) - p.x.col(i)).template cast<double>();
      u /= u.norm();
      const failure_mode m = crit.check_local(k, S(u.dot(sb * u)));
      if (m == failure_mode::none) return 0;
      st.broken = static_cast<std::uint8_t>(1 + static_cast<int>(m));
      b.load[static_cast<std::size_t>(k)] = bond_load<Sp>{};
      return 1;
    });
  }

  /// Local stress of every particle from the last check_local_stress() (Pa), for output.
  stress_tensor<Sp::dim> local_stress(index_t i) const {
    return local_M_[static_cast<std::size_t>(i)] / local_V_[static_cast<std::size_t>(i)];
  }

  /// Records the beams flagged in the last evaluation (state.broken in 2..3), in bond
  /// order, with the strain energy they held; marks them recorded (bit 7).
  void record_breakages(const particles<Sp>& p, S time) {
    for (index_t k = 0; k < b.size(); ++k) {
      auto& st = b.state[static_cast<std::size_t>(k)];
      if (st.broken == 0 || (st.broken & 0x80)) continue;
      const index_t i = b.ends[static_cast<std::size_t>(k)][0], j = b.ends[static_cast<std::size_t>(k)][1];
      const S U = Law::energy_chord(st, p.chord(i, j), p.q.col(i), p.q.col(j));
      broken_log.push_back({k, time, vector((p.x.col(i) + p.x.col(j)) / S(2)),
                            static_cast<failure_mode>(st.broken - 1), U});
      broken_energy += U;
      st.broken |= 0x80;
    }
  }

  /// Loop 2: every particle adds its bonds' loads, in CSR (bond) order.
  void gather(particles<Sp>& p) const { gather_pair_loads(p, b.offset, b.entry, b.load); }

  /// Strain energy of the unbroken bonds (J).
  template <class Scene>
  S energy(const Scene& s) const {
    const auto& p = s.p;
    return detail::ordered_sum<S>(b.size(), S(0), [&](std::int64_t k) {
      const auto& st = b.state[static_cast<std::size_t>(k)];
      if (st.broken) return S(0);
      const index_t i = b.ends[static_cast<std::size_t>(k)][0], j = b.ends[static_cast<std::size_t>(k)][1];
      return Law::energy_chord(st, p.chord(i, j), p.q.col(i), p.q.col(j));
    });
  }

  /// Critical step estimate 2 / omega_max (docs/model.md, "Time step"). omega_max^2 is
  /// bounded per particle from its bonds' linearised stiffness, mass-scaled as in
  /// M^-1/2 K M^-1/2 and summed as world-frame blocks, so that bonds pointing in
  /// different directions are not counted as if they were aligned (a scalar Gershgorin
  /// sum over-estimates omega^2 by about D in a random packing):
  ///   T = sum_b (k_n n n^T + k_s (1 - n n^T)) (1/m_i + 1/sqrt(m_i m_o))
  ///   R = sum_b (4 k_b (1 - n n^T) + k_t n n^T) / I_i + (2 k_b (1 - n n^T) + k_t n n^T) / sqrt(I_i I_o)
  ///   C = sum_b 6 E I / L^2 (1/sqrt(m_i I_i) + 1/sqrt(m_i I_o))
  ///   omega_i^2 <= max(lambda_max(T), lambda_max(R)) + C
  /// with k_s = 12 E I / L^3; the neighbour (off-diagonal) blocks are taken in phase
  /// with the own ones, the worst (checkerboard) mode. tests/integrate/time_step.cpp
  /// checks it against the highest frequency found by power iteration.
  template <class Scene>
  S stable_dt(const Scene& s) const {
    const auto& p = s.p;
    if (!b.adjacency_valid(p.size())) detail::fail("bond_forces: adjacency not built (call scene.prepare())");
    constexpr int D = Sp::dim;
    using block = Eigen::Matrix<S, D, D>;
    const S w2 = detail::parallel_max<S>(p.size(), S(0), [&](std::int64_t pi) {
      block T = block::Zero(), R = block::Zero();
      S C = S(0);
      const S mp = p.mass(pi), Ip = p.inertia(pi);
      for (index_t e = b.offset[static_cast<std::size_t>(pi)]; e < b.offset[static_cast<std::size_t>(pi) + 1]; ++e) {
        const index_t code = b.entry[static_cast<std::size_t>(e)];
        const auto& st = b.state[static_cast<std::size_t>(code >> 1)];
        if (st.broken) continue;
        const auto& ends = b.ends[static_cast<std::size_t>(code >> 1)];
        const index_t o = ends[(code & 1) ? 0 : 1];
        const S mo = p.mass(o), Io = p.inertia(o);
        const bond_stiffness<S> k = Law::stiffness(st);
        vector n = p.x.col(ends[1]) - p.x.col(ends[0]);
        n /= n.norm();
        const block nn = n * n.transpose(), P = block::Identity() - nn;
        T += (k.axial * nn + k.shear * P) * (S(1) / mp + S(1) / std::sqrt(mp * mo));
        if constexpr (D == 3)
          R += (k.rot_self * P + k.twist * nn) / Ip + (k.rot_other * P + k.twist * nn) / std::sqrt(Ip * Io);
        else
          R(0, 0) += k.rot_self / Ip + k.rot_other / std::sqrt(Ip * Io);
        C += k.coupling * (S(1) / std::sqrt(mp * Ip) + S(1) / std::sqrt(mp * Io));
      }
      const S lt = largest_eigenvalue(T);
      const S lr = D == 3 ? largest_eigenvalue(R) : R(0, 0);
      return std::max(lt, lr) + C;
    });
    return w2 > S(0) ? S(2) / std::sqrt(w2) : std::numeric_limits<S>::infinity();
  }

  /// Largest eigenvalue of a symmetric 2x2 or 3x3 block (closed form).
  template <int N>
  static S largest_eigenvalue(const Eigen::Matrix<S, N, N>& A) {
    if constexpr (N == 2) {
      const S m = (A(0, 0) + A(1, 1)) / S(2), d = (A(0, 0) - A(1, 1)) / S(2);
      return m + std::sqrt(d * d + A(0, 1) * A(0, 1));
    } else {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix<S, N, N>> es;
      es.computeDirect(A, Eigen::EigenvaluesOnly);
      return es.eigenvalues().maxCoeff();
    }
  }

  /// Largest angular frequency of the estimate (rad/s), used by damping to turn ratios
  /// into coefficients.
  template <class Scene>
  S omega_max(const Scene& s) const {
    return S(2) / stable_dt(s);
  }

private:
  std::vector<stress_tensor<Sp::dim>> local_M_, smooth_M_;  // local criterion: Zhou tensors, halo sums
  std::vector<double> local_V_, smooth_V_;                  // and volumes
};

}  // namespace beamdem
