// beamdem/integrate/direct_static.hpp: static equilibrium of a bonded scene by Newton
// iterations on a sparse direct factorisation of the bond network's tangent stiffness, the
// second quasi-static path next to FIRE (integrate/relax.hpp).
//
// The tangent K = -d g / d u of the generalised loads g = (f_i, t_i) of the particles with
// respect to their generalised displacements u = (x_i, theta_i) is assembled bond by bond
// by central differences of the law's static evaluate(state, x_i, x_j, q_i, q_j): any bond
// law works, none needs a hand-written stiffness. A translation is perturbed by
// h_x = cbrt(eps) L (L the bond's current length), a rotation by h_theta = cbrt(eps) rad
// about a world axis, applied as the integrators turn orientations (q <- exp(h/2) q).
// K is symmetrised and its lower triangle over the free degrees of freedom (inv_mass != 0
// for translations, inv_inertia != 0 for rotations) is factorised once by a LinearSolver
// backend (solvers/linear_solver.hpp: eigen_ldlt by default, Eigen's SimplicialLDLT with an
// AMD ordering; cholmod_llt, solvers/cholmod.hpp, when that component is used), which is
// also given the free particles' rigid-body modes as the near-null space an algebraic
// multigrid backend needs. A backend passed in keeps its factor: with reuse_factor a later
// call skips the assembly and the factorisation and iterates on the factor it holds. Each
// iteration then computes the scene's forces,
// stops when the residual r = sqrt(sum_free |f_i|^2 + |t_i / R_i|^2) (as relax.hpp)
// is below tolerance * scale, and otherwise moves the free particles by
// du = K^-1 g (modified Newton: the tangent of the start state is reused, which converges
// at a rate set by how far the loads are from linear, ~ the strain for small strains). It
// stops, unconverged, at max_iterations or after three iterations without a 10 % gain
// (the round-off floor of the positions: ~1e-9 F for 2D double tablets at strain 1e-5).
//
// The scale is force_scale (N) when that is > 0, and by default (force_scale = 0) the
// residual r_0 of the starting state (the first evaluation, before any move), as in
// relax.hpp: the same tolerance then means the same for any unit of force. A start with
// r_0 = 0 exactly is in equilibrium: converged after 0 iterations (the tangent is still
// assembled and factorised, or the held factor checked, so a backend passed in is ready
// for reuse_factor). A caller that solves in passes (reuse_factor, each pass resuming the
// last) must fix force_scale, or each pass is relative to its own start.
//
// Calls: direct_static(scene, options[, solver]) takes relax(scene, options)'s order and
// the bonds of the scene's one bond effect; direct_static(scene, bonds, options[, solver])
// names the bonds (a scene with several bond effects).
//
// Effects other than the bonds enter the tangent only if they offer their stiffness
// (add_stiffness(); sprung platens do, and hold the body through mark_held(), so a body
// pushed by sprung platens needs no prescribed particle). The loads of the others
// (contacts, gravity) enter the residual but not the tangent, so they slow or stop
// convergence, which the residual reports; broken bonds carry no stiffness. A free
// particle that no chain of bonds links to a prescribed or held one (a floating cluster,
// a lone unbonded particle) would make K singular:
// such particles are found on the bond graph before factorising, counted in the result,
// and each of their dofs is tied to its place by a spring of floating_stiffness times the
// mean diagonal of K. The spring resists only the cluster's rigid drift: its own loads
// are self-equilibrated, so it relaxes to its stress-free shape where it is.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/effects/effect.hpp>
#include <beamdem/integrate/bond_tangent.hpp>
#include <beamdem/integrate/direct_static_options.hpp>
#include <beamdem/integrate/relax.hpp>
#include <beamdem/laws/bond_law.hpp>
#include <beamdem/solvers/linear_solver.hpp>

#include <Eigen/Sparse>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

namespace beamdem {

namespace detail {
/// Calls of direct_static_options::progress for one phase: begin(), at(), end().
class phase_reporter {
public:
  phase_reporter(const std::function<void(const static_progress&)>& f, static_phase p) : f_(f) {
    if (!f_) return;
    e_.phase = p;
    t0_ = std::chrono::steady_clock::now();
  }
  void begin(double eta = -1, double target = 0) {
    if (!f_) return;
    e_.eta = eta;
    e_.target = target;
    f_(e_);
  }
  void at(double fraction, int iteration = 0, double residual = 0) {
    if (!f_) return;
    e_.fraction = std::max(e_.fraction, std::clamp(fraction, 0.0, 1.0));
    e_.iteration = iteration;
    e_.residual = residual;
    e_.seconds = seconds_since(t0_);
    e_.eta = -1;
    f_(e_);
  }
  void end() {
    if (!f_) return;
    e_.done = true;
    e_.fraction = 1;
    e_.eta = 0;
    e_.seconds = seconds_since(t0_);
    f_(e_);
  }

private:
  const std::function<void(const static_progress&)>& f_;
  static_progress e_;
  std::chrono::steady_clock::time_point t0_;
};

/// The free dofs and the floating particles of a scene, as direct_static numbers them.
struct static_dofs {
  std::vector<std::int64_t> dof;
  std::vector<char> floating;
  std::int64_t count = 0, floating_count = 0;
};
template <class Scene, class Law>
static_dofs number_static_dofs(Scene& s, const bonds<typename Scene::space_type, Law>& b) {
  auto& p = s.p;
  s.prepare();
  static_dofs d;
  std::vector<char> held(static_cast<std::size_t>(p.size()), 0);
  s.for_each([&](const auto& e) { if constexpr (requires { e.mark_held(s, held); }) e.mark_held(s, held); });
  d.floating = floating_particles(p, b, held);
  for (const char f : d.floating) d.floating_count += f;
  if (d.floating_count == p.size())
    fail("direct_static: no particle is prescribed or held by an effect: nothing holds the body");
  d.dof = free_dofs(p, d.count);
  if (d.count == 0) fail("direct_static: no free degree of freedom");
  return d;
}
}  // namespace detail

/// Assembles the tangent of the bonds `b` (plus the stiffness the effects offer) at the
/// scene's current configuration and factorises it in `solver`; a later direct_static with
/// reuse_factor iterates on that factor. Called at the rest state, before the loads, this
/// is the initial-stiffness method: the tangent of a stress-free lattice is positive
/// definite once floating clusters are tied (a prestressed one can make the finite-
/// difference tangent indefinite on its rigid rotation, which an LL^T backend refuses).
/// Fills dofs, floating, the nonzeros and the assembly and factorisation times.
template <class Scene, class Law, LinearSolver Solver>
direct_static_result factorize_tangent(Scene& s, const bonds<typename Scene::space_type, Law>& b,
                                       const direct_static_options<typename Scene::S>& o, Solver& solver) {
  using Sp = typename Scene::space_type;
  constexpr int B = Sp::dim + Sp::angular_dim;
  if (!(o.floating_stiffness > 0))
    detail::fail("direct_static: floating_stiffness = ", o.floating_stiffness, " must be > 0");
  auto t = std::chrono::steady_clock::now();
  detail::phase_reporter assembly(o.progress, static_phase::assembly);
  assembly.begin();
  const detail::static_dofs d = detail::number_static_dofs(s, b);
  direct_static_result out;
  out.dofs = d.count;
  out.floating = d.floating_count;
  const auto& dof = d.dof;
  std::function<void(double)> bonds_done;
  if (o.progress) bonds_done = [&](double f) { assembly.at(f); };
  sparse_matrix K = bond_tangent(s.p, b, dof, d.count, d.floating, o.floating_stiffness, bonds_done);
  {  // the effects' own stiffness (lower triangle over the free dofs)
    std::vector<Eigen::Triplet<double, std::int64_t>> trip;
    const auto add = [&](index_t i, int ci, index_t j, int cj, double k) {
      const std::int64_t r = dof[static_cast<std::size_t>(i) * B + ci], c = dof[static_cast<std::size_t>(j) * B + cj];
      if (r >= 0 && c >= 0 && r >= c) trip.emplace_back(r, c, k);
    };
    s.for_each([&](const auto& e) { if constexpr (requires { e.add_stiffness(s, add); }) e.add_stiffness(s, add); });
    if (!trip.empty()) {
      sparse_matrix Ke(d.count, d.count);
      Ke.setFromTriplets(trip.begin(), trip.end());
      K += Ke;
    }
  }
  out.assemble_seconds = detail::seconds_since(t);
  assembly.end();
  t = std::chrono::steady_clock::now();
  if constexpr (requires { solver.analyse(K); }) {  // the ordering apart, where the backend offers it
    detail::phase_reporter analysis(o.progress, static_phase::analysis);
    analysis.begin();
    solver.analyse(K);
    analysis.end();
  }
  detail::phase_reporter factorisation(o.progress, static_phase::factorisation);
  double eta = -1;
  if constexpr (requires { { solver.factor_seconds_estimate() } -> std::convertible_to<double>; })
    if (o.progress) eta = solver.factor_seconds_estimate();
  factorisation.begin(eta);
  solver.factorize(K, rigid_body_modes(s.p, dof, d.count));
  factorisation.end();
  out.factor_seconds = detail::seconds_since(t);
  const solver_report sr = solver.report();
  out.matrix_nonzeros = sr.matrix_nonzeros;
  out.factor_nonzeros = sr.factor_nonzeros;
  out.solver = sr.name;
  return out;
}

/// Brings the scene to static equilibrium by modified Newton on the tangent of the bonds
/// `b` (the scene's bond effect's bonds) at the current configuration, plus the stiffness
/// of any effect that offers one (add_stiffness(scene, add), e.g. sprung platens); an
/// effect with mark_held(scene, flags) ties the particles it flags to the ground, so they
/// hold the body as prescribed particles do. Prescribed particles keep their positions
/// and orientations.
template <class Scene, class Law, LinearSolver Solver>
direct_static_result direct_static(Scene& s, const bonds<typename Scene::space_type, Law>& b,
                                   const direct_static_options<typename Scene::S>& o, Solver& solver) {
  using Sp = typename Scene::space_type;
  using S = typename Sp::scalar;
  constexpr int D = Sp::dim, A = Sp::angular_dim, B = D + A;
  if (!std::isfinite(o.force_scale) || o.force_scale < S(0))  // isfinite first: NaN >= 0 raises FE_INVALID
    detail::refuse("direct_static: force_scale (N) = ", o.force_scale,
                   " must be finite and >= 0 (0: relative to the residual of the starting state)");
  require_positive("direct_static: tolerance", o.tolerance);
  if (!(o.max_iterations >= 1))
    detail::fail("direct_static: max_iterations = ", o.max_iterations, " must be >= 1");
  auto& p = s.p;
  const auto now = [] { return std::chrono::steady_clock::now(); };
  const auto secs = [](auto a, auto z) { return std::chrono::duration<double>(z - a).count(); };
  auto t = now();
  direct_static_result out;
  const bool reuse = o.reuse_factor && solver.report().refactorizations > 0;
  if (reuse) {
    const detail::static_dofs d = detail::number_static_dofs(s, b);
    if (solver.report().dofs != d.count)
      detail::fail("direct_static: reuse_factor with a factor of ", solver.report().dofs, " dofs for a scene of ", d.count);
    out.dofs = d.count;
    out.floating = d.floating_count;
    out.reused = true;
  } else {
    out = factorize_tangent(s, b, o, solver);
  }
  const std::vector<std::int64_t> dof = free_dofs(p, out.dofs);
  const solver_report sr = solver.report();
  out.matrix_nonzeros = sr.matrix_nonzeros;
  out.factor_nonzeros = sr.factor_nonzeros;
  out.solver = sr.name;
  Eigen::VectorXd g(out.dofs), du;
  double best = std::numeric_limits<double>::infinity();
  int idle = 0;
  detail::phase_reporter solving(o.progress, static_phase::solve);
  solving.begin(-1, double(o.tolerance));
  double r_first = -1;
  for (;;) {
    s.compute_forces();
    if (out.iterations == 0) {
      out.force_scale = o.force_scale > S(0) ? double(o.force_scale) : double(residual_force(s));
      if (out.force_scale == 0) {  // the start is in equilibrium
        out.residual = 0;
        out.converged = true;
        solving.at(1.0, 0, 0.0);
        break;
      }
    }
    out.residual = double(residual_force(s) / S(out.force_scale));
    if (!std::isfinite(out.residual))
      detail::fail("direct_static: non-finite residual after ", out.iterations, " iterations");
    if (o.progress) {
      if (r_first < 0) r_first = out.residual;
      const double span = std::log(r_first / double(o.tolerance));
      solving.at(span > 0 && out.residual > 0 ? std::log(r_first / out.residual) / span : 1.0, out.iterations,
                 out.residual);
    }
    if (out.residual <= double(o.tolerance)) {
      out.converged = true;
      break;
    }
    // three iterations in a row without a 10 % gain on the best residual: the round-off
    // floor (or a start tangent that no longer describes the loads). One poor iteration
    // is normal: a slender chain's second-order axial forces first rival its load.
    if (out.residual < 0.9 * best) {
      best = out.residual;
      idle = 0;
    } else if (++idle >= 3) {
      out.stalled = true;
      break;
    }
    if (out.iterations >= o.max_iterations) break;
    t = now();
    for (index_t i = 0; i < p.size(); ++i)
      for (int c = 0; c < B; ++c) {
        const std::int64_t d = dof[static_cast<std::size_t>(i) * B + c];
        if (d >= 0) g(d) = c < D ? double(p.f(c, i)) : double(p.t(c - D, i));
      }
    du = solver.solve(g);
    for (index_t i = 0; i < p.size(); ++i) {
      typename Sp::angular th = Sp::angular::Zero();
      bool turn = false;
      for (int c = 0; c < B; ++c) {
        const std::int64_t d = dof[static_cast<std::size_t>(i) * B + c];
        if (d < 0) continue;
        if (c < D) p.x(c, i) += S(du(d));
        else th(c - D) = S(du(d)), turn = true;
      }
      if (turn) p.q.col(i) = detail::turned<Sp>(Eigen::Matrix<S, Sp::orientation_dim, 1>(p.q.col(i)), th);
    }
    out.solve_seconds += secs(t, now());
    ++out.iterations;
  }
  solving.end();
  if (!out.converged && o.throw_if_not_converged)
    detail::fail("direct_static: relative residual ", out.residual, " (force_scale ", out.force_scale,
                 " N) above the tolerance ", o.tolerance, " after ",
                 out.iterations, " Newton iterations",
                 out.stalled ? " (stalled: three iterations without progress; the round-off floor of the scalar type, "
                               "loads outside the bonds' tangent, or far from linear)"
                             : " (max_iterations; loads far from linear)");
  return out;
}

/// direct_static on a backend of its own (eigen_ldlt unless named), factorised once.
template <LinearSolver Solver = eigen_ldlt, class Scene, class Law>
direct_static_result direct_static(Scene& s, const bonds<typename Scene::space_type, Law>& b,
                                   const direct_static_options<typename Scene::S>& o = {}) {
  Solver solver;
  return direct_static(s, b, o, solver);
}

namespace detail {
/// The bonds of the scene's one bond effect; a scene with none, or with two, names its
/// bonds explicitly instead.
template <class Scene>
const auto& scene_bonds(Scene& s) {
  using found = bond_effects<decltype(s.effects)>;
  static_assert(found::count == 1, "beamdem::direct_static(scene, options): the scene must name exactly one bond effect "
                                   "(bond_forces); with none or several, pass the bonds: direct_static(scene, bonds, options)");
  return std::get<found::first>(s.effects).b;
}
}  // namespace detail

/// The argument order of relax(scene, options): the bonds are those of the scene's bond
/// effect, and the backend, when given, comes last.
template <class Scene, LinearSolver Solver>
direct_static_result direct_static(Scene& s, const direct_static_options<typename Scene::S>& o, Solver& solver) {
  return direct_static(s, detail::scene_bonds(s), o, solver);
}
template <LinearSolver Solver = eigen_ldlt, class Scene>
  requires requires(Scene& s) { s.effects; }
direct_static_result direct_static(Scene& s, const direct_static_options<typename Scene::S>& o = {}) {
  Solver solver;
  return direct_static(s, detail::scene_bonds(s), o, solver);
}

}  // namespace beamdem
