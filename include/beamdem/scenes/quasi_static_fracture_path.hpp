// beamdem/scenes/quasi_static_fracture_path.hpp: the sequentially linear fracture path on
// any bonded particles with two rigid platen groups (quasi_static_fracture(p, b, ...));
// scenes/quasi_static_fracture.hpp explains the algorithm and adds the diametral tablet's
// form, which is the header to include.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/effects/bond_forces.hpp>
#include <beamdem/integrate/direct_static.hpp>
#include <beamdem/integrate/linear_tangent.hpp>
#include <beamdem/laws/cohesive_beam.hpp>
#include <beamdem/laws/failure.hpp>
#include <beamdem/scenes/quasi_static_fracture_options.hpp>
#include <beamdem/solvers/linear_solver.hpp>
#include <beamdem/stress/zhou.hpp>

#include <Eigen/Sparse>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <type_traits>
#include <vector>

namespace beamdem {

namespace detail {

/// The local tensile stress criterion's ratios n . sigma_b . n / (c_k sigma_f) of the
/// unbroken bonds under the displacements U, as bond_forces::check_local_stress computes
/// them from the loads (Zhou tensors summed over `smoothing` rings of unbroken bonds).
template <Space Sp, class Law>
void local_tensile_ratios(const particles<Sp>& p, const bonds<Sp, Law>& b, const std::vector<typename Sp::vector>& chord_n,
                          const std::vector<typename Sp::scalar>& chord_L, const Eigen::VectorXd& U,
                          const quasi_static_fracture_options& o, std::vector<double>& ratio) {
  using lb = linear_beam<Sp, Law>;
  constexpr int D = Sp::dim, B = lb::B;
  using tensor = stress_tensor<D>;
  const std::size_t n = static_cast<std::size_t>(p.size()), nb = static_cast<std::size_t>(b.size());
  std::vector<tensor> half(nb, tensor::Zero()), M(n), Ms(n);
  std::vector<double> V(n), Vs(n);
  for (std::size_t k = 0; k < nb; ++k) {
    if (b.state[k].broken) continue;
    typename lb::element ue;
    ue.template segment<B>(0) = U.template segment<B>(b.ends[k][0] * B);
    ue.template segment<B>(B) = U.template segment<B>(b.ends[k][1] * B);
    const typename lb::element g = lb::loads(b.state[k], lb::deform(b.state[k], chord_n[k], chord_L[k], ue));
    const Eigen::Matrix<double, D, 1> f_on_0 = g.template segment<D>(0);
    half[k] = bond_dipole(f_on_0, Eigen::Matrix<double, D, 1>((chord_L[k] * chord_n[k]).template cast<double>())) / 2;
  }
  for (std::size_t i = 0; i < n; ++i) {
    tensor m = tensor::Zero();
    for (index_t e = b.offset[i]; e < b.offset[i + 1]; ++e) m += half[static_cast<std::size_t>(b.entry[static_cast<std::size_t>(e)] >> 1)];
    M[i] = m;
    const double r = double(p.radius(static_cast<index_t>(i)));
    V[i] = (D == 3 ? 4.0 / 3.0 * std::numbers::pi * r * r * r : std::numbers::pi * r * r * o.thickness) / o.phi;
  }
  for (int pass = 0; pass < o.smoothing; ++pass) {
    for (std::size_t i = 0; i < n; ++i) {
      tensor m = M[i];
      double v = V[i];
      for (index_t e = b.offset[i]; e < b.offset[i + 1]; ++e) {
        const index_t code = b.entry[static_cast<std::size_t>(e)];
        if (b.state[static_cast<std::size_t>(code >> 1)].broken) continue;
        const std::size_t other = static_cast<std::size_t>(b.ends[static_cast<std::size_t>(code >> 1)][(code & 1) ? 0 : 1]);
        m += M[other];
        v += V[other];
      }
      Ms[i] = m;
      Vs[i] = v;
    }
    std::swap(M, Ms);
    std::swap(V, Vs);
  }
  for (std::size_t k = 0; k < nb; ++k) {
    if (b.state[k].broken) continue;
    const std::size_t i = static_cast<std::size_t>(b.ends[k][0]), j = static_cast<std::size_t>(b.ends[k][1]);
    const tensor sb = (M[i] / V[i] + M[j] / V[j]) / 2;
    const Eigen::Matrix<double, D, 1> u = chord_n[k].template cast<double>();
    ratio[k] = u.dot(sb * u) / ((o.factor.empty() ? 1.0 : o.factor[k]) * o.sigma_f);
  }
}

}  // namespace detail

/// The sequentially linear fracture path on particles p at rest (positions as bonded,
/// orientations identity, prescribed particles flagged, as diametral_compression's
/// reference_particles() are) and their bonds b (adjacency built). The prescribed
/// particles of group_a move by +delta_ref / 2 along x and those of group_b by
/// -delta_ref / 2 (the other prescribed ones stay); delta_ref > 0 only sets the units of
/// the reference solve (the field is linear in it). The bonds that break are marked broken
/// in b. The solves run on `solver`: a reused_factor<Base> (or any backend with update(K))
/// reuses its factor after each step, another backend factorises anew every step.
template <Space Sp, class Law, LinearSolver Solver>
quasi_static_fracture_result quasi_static_fracture(const particles<Sp>& p, bonds<Sp, Law>& b, std::int32_t group_a,
                                                   std::int32_t group_b, double delta_ref,
                                                   const quasi_static_fracture_options& o, Solver& solver) {
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using lb = detail::linear_beam<Sp, Law>;
  static_assert(std::is_same_v<S, double>,
                "beamdem::quasi_static_fracture: needs S = double (the residual of every step is checked to 1e-6 F)");
  constexpr int D = Sp::dim, B = lb::B, E = lb::E;
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  // ---- the options
  const bool shear = o.criterion == "tensile_shear" || o.criterion == "local_tensile_shear";
  const bool local = o.criterion == "local_tensile_stress" || o.criterion == "local_tensile_shear";
  if (!shear && !local && o.criterion != "max_tensile_stress")
    detail::refuse("quasi_static_fracture: criterion = \"", o.criterion,
                 "\" is not known: it must be max_tensile_stress, tensile_shear, local_tensile_stress or "
                 "local_tensile_shear");
  if (local) {
    if (!(o.phi > 0 && o.phi <= 1)) detail::refuse("quasi_static_fracture: solid fraction phi = ", o.phi, " must lie in (0, 1]");
    require_positive("quasi_static_fracture: thickness (m)", o.thickness);
    if (!(o.smoothing >= 0 && o.smoothing <= 8))
      detail::refuse("quasi_static_fracture: smoothing = ", o.smoothing, " bond rings must lie in [0, 8]");
  }
  require_positive("quasi_static_fracture: beam tensile strength sigma_f (Pa)", o.sigma_f);
  if (shear) require_positive("quasi_static_fracture: beam shear strength tau_f (Pa)", o.tau_f);
  require_in_half_open("quasi_static_fracture: tolerance", o.tolerance, 0.0, 1.0);
  if (!(o.stop_fraction > 0 && o.stop_fraction < 1))
    detail::refuse("quasi_static_fracture: stop_fraction = ", o.stop_fraction, " must lie in (0, 1)");
  if (!(o.max_events >= 1)) detail::refuse("quasi_static_fracture: max_events = ", o.max_events, " must be >= 1");
  require_positive("quasi_static_fracture: floating_stiffness", o.floating_stiffness);
  require_positive("quasi_static_fracture: residual_limit", o.residual_limit);
  require_positive("quasi_static_fracture: energy_limit", o.energy_limit);
  require_positive("quasi_static_fracture: reference approach delta_ref (m)", delta_ref);
  if (!o.factor.empty() && o.factor.size() != static_cast<std::size_t>(b.size()))
    detail::refuse("quasi_static_fracture: factor has ", o.factor.size(), " strength factors for ", b.size(), " bonds");
  for (std::size_t k = 0; k < o.factor.size(); ++k)
    if (!std::isfinite(o.factor[k]) || !(o.factor[k] > 0))
      detail::refuse("quasi_static_fracture: strength factor[", k, "] = ", o.factor[k], " must be finite and > 0");
  const index_t n = p.size();
  if (!b.adjacency_valid(n)) b.build_adjacency(n);
  index_t in_a = 0, in_b = 0;
  for (index_t i = 0; i < n; ++i) {
    const auto g = p.group[static_cast<std::size_t>(i)];
    if (p.inv_mass(i) != 0) continue;
    in_a += g == group_a, in_b += g == group_b;
  }
  if (in_a == 0 || in_b == 0)
    detail::fail("quasi_static_fracture: the platen groups ", group_a, " and ", group_b, " hold ", in_a, " and ", in_b,
                 " prescribed particles: each needs at least one");

  // ---- the rest state: chords, dofs, the prescribed displacements of the reference solve
  const std::size_t nb = static_cast<std::size_t>(b.size());
  std::vector<vector> chord_n(nb);
  std::vector<S> chord_L(nb);
  for (std::size_t k = 0; k < nb; ++k) {
    const vector dx = p.x.col(b.ends[k][1]) - p.x.col(b.ends[k][0]);
    chord_L[k] = dx.norm();
    chord_n[k] = dx / chord_L[k];
  }
  std::int64_t n_free = 0;
  const std::vector<std::int64_t> dof = free_dofs(p, n_free);
  Eigen::VectorXd U = Eigen::VectorXd::Zero(n * B);  // every particle's (u, theta)
  Eigen::VectorXd up = Eigen::VectorXd::Zero(n * B);  // the prescribed part
  for (index_t i = 0; i < n; ++i) {
    if (p.inv_mass(i) != 0) continue;
    const auto g = p.group[static_cast<std::size_t>(i)];
    if (g == group_a) up(i * B) = 0.5 * delta_ref;
    else if (g == group_b) up(i * B) = -0.5 * delta_ref;
  }
  const auto element_of = [&](std::size_t k, const Eigen::VectorXd& u) {
    typename lb::element ue;
    ue.template segment<B>(0) = u.template segment<B>(b.ends[k][0] * B);
    ue.template segment<B>(B) = u.template segment<B>(b.ends[k][1] * B);
    return ue;
  };
  // generalised loads of every particle from the unbroken bonds under u
  Eigen::VectorXd G(n * B);
  const auto gather = [&](const Eigen::VectorXd& u, double* energy) {
    G.setZero();
    double Usum = 0;
    for (std::size_t k = 0; k < nb; ++k) {
      const auto& st = b.state[k];
      if (st.broken) continue;
      const auto d = lb::deform(b.state[k], chord_n[k], chord_L[k], element_of(k, u));
      const typename lb::element g = lb::loads(st, d);
      G.template segment<B>(b.ends[k][0] * B) += g.template segment<B>(0);
      G.template segment<B>(b.ends[k][1] * B) += g.template segment<B>(B);
      if (energy) Usum += lb::energy(st, d);
    }
    if (energy) *energy = Usum;
  };

  // ---- K at rest, the ties' spring constants
  sparse_matrix K = linear_bond_tangent(p, b, dof, n_free);
  double tie[2] = {0, 0};  // rotation, translation
  {
    double sum[2] = {0, 0};
    std::int64_t cnt[2] = {0, 0};
    for (index_t i = 0; i < n; ++i)
      for (int c = 0; c < B; ++c) {
        const std::int64_t d = dof[static_cast<std::size_t>(i) * B + c];
        if (d < 0) continue;
        sum[c < D] += K.coeff(d, d), ++cnt[c < D];
      }
    for (int t = 0; t < 2; ++t) tie[t] = o.floating_stiffness * sum[t] / double(std::max<std::int64_t>(cnt[t], 1));
  }
  std::vector<char> tied(static_cast<std::size_t>(n), 0);
  quasi_static_fracture_result r;
  const auto tie_loose = [&] {  // ties the particles that came loose since the last call
    const std::vector<char> loose = floating_particles(p, b);
    long count = 0;
    for (index_t i = 0; i < n; ++i) {
      if (!loose[static_cast<std::size_t>(i)]) continue;
      ++count;
      if (tied[static_cast<std::size_t>(i)]) continue;
      tied[static_cast<std::size_t>(i)] = 1;
      for (int c = 0; c < B; ++c) {
        const std::int64_t d = dof[static_cast<std::size_t>(i) * B + c];
        if (d >= 0) K.coeffRef(d, d) += tie[c < D];
      }
    }
    r.floating = count;
    K.makeCompressed();  // a lone unbonded particle's diagonal was inserted
  };
  tie_loose();
  const auto linked = [&] {  // a chain of unbroken bonds from group_a to group_b
    std::vector<char> seen(static_cast<std::size_t>(n), 0);
    std::vector<index_t> stack;
    for (index_t i = 0; i < n; ++i)
      if (p.inv_mass(i) == 0 && p.group[static_cast<std::size_t>(i)] == group_a) seen[static_cast<std::size_t>(i)] = 1, stack.push_back(i);
    while (!stack.empty()) {
      const index_t i = stack.back();
      stack.pop_back();
      if (p.inv_mass(i) == 0 && p.group[static_cast<std::size_t>(i)] == group_b) return true;
      for (index_t e = b.offset[static_cast<std::size_t>(i)]; e < b.offset[static_cast<std::size_t>(i) + 1]; ++e) {
        const index_t entry = b.entry[static_cast<std::size_t>(e)], k = entry / 2;
        if (b.state[static_cast<std::size_t>(k)].broken) continue;
        const index_t j = b.ends[static_cast<std::size_t>(k)][1 - entry % 2];
        if (!seen[static_cast<std::size_t>(j)]) seen[static_cast<std::size_t>(j)] = 1, stack.push_back(j);
      }
    }
    return false;
  };
  if (!linked()) {
    r.split = true;
    r.seconds = detail::seconds_since(t0);
    return r;
  }

  // ---- the solver
  constexpr bool updatable = requires(Solver& s, const sparse_matrix& M) { s.update(M); };
  const bool reuse = updatable && o.refactor != refactor_policy::every_event;
  const bool pays = o.refactor == refactor_policy::when_it_pays;
  const Eigen::MatrixXd Z = n_free > 0 ? rigid_body_modes(p, dof, n_free) : Eigen::MatrixXd();
  bool factor_now = true;
  double since_factor = 0;  // seconds of the last factorisation and the solves since
  long solves_since = 0;
  const auto factorize = [&] {
    const auto t = clock::now();
    solver.factorize(K, Z);
    since_factor = detail::seconds_since(t);
    r.factor_seconds += since_factor;
    solves_since = 0;
    factor_now = false;
  };
  Eigen::VectorXd g(n_free), x(n_free);
  bool broke = false;  // bonds broke in an earlier step
  for (long step = 0; step < o.max_events; ++step) {
    // ---- the reference solve
    if (n_free > 0) {
      gather(up, nullptr);
      for (index_t i = 0; i < n; ++i)
        for (int c = 0; c < B; ++c) {
          const std::int64_t d = dof[static_cast<std::size_t>(i) * B + c];
          if (d >= 0) g(d) = G(i * B + c);
        }
      if (factor_now || !reuse) factorize();
      else if constexpr (updatable) solver.update(K);
      const int refs = solver.report().refactorizations;
      const auto t = clock::now();
      x = solver.solve(g);
      const double ts = detail::seconds_since(t);
      r.solve_seconds += ts;
      const solver_report sr = solver.report();
      if (reuse) r.cg_iterations += sr.iterations;
      if (sr.refactorizations > refs) since_factor = 0, solves_since = 0;  // reused_factor renewed its factor itself
      since_factor += ts;
      ++solves_since;
      if (reuse && pays && ts > since_factor / double(solves_since) && solves_since > 1) factor_now = true;
    }
    U = up;
    for (index_t i = 0; i < n; ++i)
      for (int c = 0; c < B; ++c) {
        const std::int64_t d = dof[static_cast<std::size_t>(i) * B + c];
        if (d >= 0) U(i * B + c) = x(d);
      }
    // ---- loads, reactions, checks
    double energy = 0;
    gather(U, &energy);
    double Fa = 0, Fb = 0, res2 = 0;
    for (index_t i = 0; i < n; ++i) {
      const auto grp = p.group[static_cast<std::size_t>(i)];
      if (p.inv_mass(i) == 0) {
        if (grp == group_a) Fa += G(i * B);
        else if (grp == group_b) Fb += G(i * B);
        continue;
      }
      for (int c = 0; c < B; ++c) {
        const std::int64_t d = dof[static_cast<std::size_t>(i) * B + c];
        if (d < 0) continue;
        double gi = G(i * B + c);
        if (tied[static_cast<std::size_t>(i)]) gi -= tie[c < D] * U(i * B + c);
        const double w = c < D ? gi : gi / double(p.radius(i));  // torques over the radius, as relax.hpp
        res2 += w * w;
      }
    }
    const double F_ref = 0.5 * (Fb - Fa);
    if (!std::isfinite(F_ref) || !std::isfinite(energy))
      detail::fail("quasi_static_fracture: non-finite load F = ", F_ref, " N or energy ", energy, " J at step ", step);
    if (!(F_ref > 0)) {  // nothing carries the load any more
      r.split = !linked();
      r.unloaded = !r.split;
      break;
    }
    const double residual = std::sqrt(res2) / F_ref, work = 0.5 * F_ref * delta_ref;
    const double energy_error = std::abs(energy - work) / std::max(energy, work);
    r.worst_residual = std::max(r.worst_residual, residual);
    r.worst_energy = std::max(r.worst_energy, energy_error);
    r.worst_balance = std::max(r.worst_balance, std::abs(Fa + Fb) / F_ref);
    if (!(residual <= o.residual_limit))
      detail::fail("quasi_static_fracture: relative residual ||g_free|| / F = ", residual, " at step ", step,
                   " must be <= residual_limit = ", o.residual_limit, " (", solver.report().name, ")");
    if (!(energy_error <= o.energy_limit))
      detail::fail("quasi_static_fracture: |U - F delta / 2| / U = ", energy_error, " at step ", step,
                   " must be <= energy_limit = ", o.energy_limit, " (U = ", energy, " J, F delta / 2 = ", work, " J)");
    // ---- the criterion ratios
    std::vector<double> ratio(nb, 0.0);
    std::vector<failure_mode> mode(nb, failure_mode::none);
    double r_max = 0;
    if (local) {
      detail::local_tensile_ratios<Sp, Law>(p, b, chord_n, chord_L, U, o, ratio);
      for (std::size_t k = 0; k < nb; ++k) {
        if (b.state[k].broken) continue;
        mode[k] = failure_mode::tension;
        if (shear) {  // the beam's own shear stress, tau / (c tau_f)
          const auto d = lb::deform(b.state[k], chord_n[k], chord_L[k], element_of(k, U));
          const double rs = double(Law::stresses(b.state[k], d, bond_load<Sp>{}).tau) /
                            ((o.factor.empty() ? 1.0 : o.factor[k]) * o.tau_f);
          if (rs > ratio[k]) ratio[k] = rs, mode[k] = failure_mode::shear;
        }
        r_max = std::max(r_max, ratio[k]);
      }
    } else {
      for (std::size_t k = 0; k < nb; ++k) {
        const auto& st = b.state[k];
        if (st.broken) continue;
        const auto d = lb::deform(b.state[k], chord_n[k], chord_L[k], element_of(k, U));
        const beam_stresses<S> s = Law::stresses(st, d, bond_load<Sp>{});
        const double c = o.factor.empty() ? 1.0 : o.factor[k];
        double rk = double(s.sigma) / (c * o.sigma_f);
        failure_mode m = failure_mode::tension;
        if (shear) {
          const double rs = double(s.tau) / (c * o.tau_f);
          if (rs > rk) rk = rs, m = failure_mode::shear;
        }
        ratio[k] = rk;
        mode[k] = m;
        r_max = std::max(r_max, rk);
      }
    }
    if (!(r_max > 0)) {
      r.unloaded = true;
      break;
    }
    const double lambda = 1 / r_max, F = lambda * F_ref, delta = lambda * delta_ref;
    r.steps = step + 1;
    if (F > r.F_max) r.F_max = F, r.delta_at_peak = delta;
    const double cut = (1 - o.tolerance) * r_max;
    for (std::size_t k = 0; k < nb; ++k) {
      if (b.state[k].broken || !(ratio[k] >= cut)) continue;
      quasi_static_fracture_event ev;
      ev.step = step;
      ev.delta = delta;
      ev.F = F;
      ev.bond = static_cast<index_t>(k);
      ev.mode = mode[k];
      const vector mid = 0.5 * (p.x.col(b.ends[k][0]) + p.x.col(b.ends[k][1]));
      ev.x = double(mid(0));
      ev.y = double(mid(1));
      r.events.push_back(ev);
      b.state[k].broken = 1;
      // the element leaves K: exactly what linear_bond_tangent added
      const auto Ke = lb::stiffness(b.state[k], chord_n[k], chord_L[k]);
      for (int cc = 0; cc < E; ++cc) {
        const std::int64_t dc = dof[static_cast<std::size_t>(b.ends[k][cc / B]) * B + cc % B];
        if (dc < 0) continue;
        for (int rr = 0; rr < E; ++rr) {
          const std::int64_t dr = dof[static_cast<std::size_t>(b.ends[k][rr / B]) * B + rr % B];
          if (dr >= dc) K.coeffRef(dr, dc) -= Ke(rr, cc);
        }
      }
    }
    if (o.progress) {
      r.seconds = detail::seconds_since(t0);
      o.progress(r);
    }
    if (broke && F < o.stop_fraction * r.F_max) {
      r.dropped = true;
      break;
    }
    broke = true;
    tie_loose();
    if (!linked()) {
      r.split = true;
      break;
    }
  }
  const solver_report sr = solver.report();
  r.solver = sr.name;
  r.refactorizations = sr.refactorizations;
  r.reused_solves = sr.reused_solves;
  r.seconds = detail::seconds_since(t0);
  return r;
}

}  // namespace beamdem
