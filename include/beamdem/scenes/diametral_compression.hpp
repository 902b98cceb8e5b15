// beamdem/scenes/diametral_compression.hpp: the diametral compression (Brazilian) test of a
// tablet, with or without a central hole, as a ready-made scene, on any bond law
// (docs/diametral-compression.md explains each choice below).
//
// Geometry (loading axis x, as in analytic/): a tablet of radius R, height h (3D; in 2D a
// disc of discs, h the thickness that normalises), central hole a = lambda R. The outer
// particles within the half-angle alpha of the x axis form the platen groups (ids 1 at
// x = -R, 2 at x = +R), driven along x: rigid and stuck (no slip, no rotation), or with
// options.platens = sprung pulled through springs that spread their force as a uniform
// traction (driven_groups::add_sprung), the closed form's load (rigid zones read the
// centre low: docs/studies/2026-12-18-one-run-centre-and-sprung-platens.md). F is the
// reaction of the body on the driven particles or of the springs.
//
// The quasi-static path ("The quasi-static path"): the normalised field does not depend on
// the displacement magnitude, so the scene moves both groups by delta = strain R (1e-5:
// the co-rotational bonds stay linear), starts the free particles from the affine guess
// u_x = -delta x / R, and relaxes with FIRE (integrate/relax.hpp) until the residual is
// below `tolerance` F and the reactions balance within balance_tolerance F / 2, or with
// options.solver = direct iterates modified Newton on one factor of the bonds' rest
// tangent (integrate/direct_static.hpp, eigen_ldlt or the backend given to solve). The
// equilibrium is then checked (|F_1 + F_2| <= balance_tolerance F, residual <= tolerance),
// else beamdem::error: a run never returns an unconverged field silently.
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/effects/bond_forces.hpp>
#include <beamdem/effects/driven_groups.hpp>
#include <beamdem/integrate/direct_static.hpp>
#include <beamdem/integrate/relax.hpp>
#include <beamdem/laws/bond_law.hpp>
#include <beamdem/laws/cohesive_beam.hpp>
#include <beamdem/packing/bond_network.hpp>
#include <beamdem/packing/carve.hpp>
#include <beamdem/packing/domain.hpp>
#include <beamdem/packing/pack.hpp>
#include <beamdem/packing/sizes.hpp>
#include <beamdem/packing/surface_correction.hpp>
#include <beamdem/scenes/diametral_compression_options.hpp>
#include <beamdem/scenes/memory_estimate.hpp>
#include <beamdem/scenes/saved_packing.hpp>
#include <beamdem/scene/scene.hpp>
#include <beamdem/stress/halo.hpp>
#include <beamdem/stress/zhou.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace beamdem {

/// The test on bonds of law Law (laws/bond_law.hpp): the cohesive beam of options.E_mu,
/// options.r_mu by default, or any BondLaw given to the constructor (the parallel bond of
/// laws/parallel_bond.hpp, say: docs/laws.md, "Which law to choose").
template <Space Sp, BondLaw Law = cohesive_beam<Sp>>
  requires std::same_as<typename Law::space_type, Sp>
class diametral_compression {
public:
  using space_type = Sp;
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using law = Law;
  using scene_type = scene<Sp, bond_forces<law>, driven_groups<Sp>>;
  static constexpr int D = Sp::dim;
  static constexpr std::int32_t left_group = 1, right_group = 2;
  static constexpr bool beam = std::same_as<Law, cohesive_beam<Sp>>;

  /// Packs and bonds the tablet, with beams of options.E_mu, r_mu and nu_mu, and marks the
  /// contact zones. Throws for a bad lambda, sizes or an unreachable packing.
  explicit diametral_compression(const diametral_compression_options& o, pack_report<S>* report = nullptr)
    requires beam
      : diametral_compression(o, nullptr, report) {}
  /// The same with bonds of the given law (options.E_mu, r_mu and nu_mu are not read).
  diametral_compression(const diametral_compression_options& o, const Law& bond_law, pack_report<S>* report = nullptr)
      : diametral_compression(o, &bond_law, report) {}

private:
  diametral_compression(const diametral_compression_options& o, const Law* given, pack_report<S>* report)
      : o_(o), body_(make_body(o)) {
    require_positive("diametral_compression: strain", o.strain);
    require_positive("diametral_compression: tolerance", o.tolerance);
    require_positive("diametral_compression: balance_tolerance", o.balance_tolerance);
    require_positive("diametral_compression: platen_stiffness", o.platen_stiffness);
    if (D == 3 && o.platens == diametral_compression_options::platen_kind::sprung &&
        o.solver == diametral_compression_options::solver_kind::direct)
      detail::refuse("diametral_compression: sprung platens on the direct solver need dimension 2, not ", D,
                   ": the springs hold the zones' mean positions, which leaves the tablet free to turn about the "
                   "line through them (a singular tangent); use the fire solver");
    const double mean_r = diametral_mean_radius<D>(o);
    // checked before anything is packed: a thin ring, or a run larger than the memory
    if (o.lambda > 0 && (1 - o.lambda) * o.R < 3 * 2 * mean_r)
      detail::refuse("diametral_compression: the ring around the hole, (1 - lambda) R = ", (1 - o.lambda) * o.R,
                   " m (lambda = ", o.lambda, "), is ", (1 - o.lambda) * o.R / (2 * mean_r),
                   " mean diameters wide; at least 3 are needed for a bonded ring (more particles, or a smaller lambda)");
    const double solved = diametral_particle_count<D>(o, mean_r);
    const double packed = o.lambda > 0 && o.carve_hole ? solved / (1 - o.lambda * o.lambda) : solved;
    const bool direct = o.solver == diametral_compression_options::solver_kind::direct;
    std::ostringstream what;
    what << "diametral_compression with " << std::llround(packed) << " particles packed";
    if (packed > solved) {
      what << " (the whole tablet, then drilled to lambda = ";
      detail::write_part(what, o.lambda);
      what << ")";
    }
    what << (direct ? ", direct solver" : ", fire solver");
    mem_ = estimate_memory<D>(packed, solved, direct, o.factor_free);
    require_memory(what.str(), mem_, o.memory_limit);
    const radius_distribution<S> sizes(S(mean_r), S(o.cv));
    pack_options<S> po;
    po.target_phi = S(o.phi);
    po.compress_phi = S(o.compress_phi);
    po.seed = o.seed;
    po.density = S(o.density);
    po.progress = o.pack_progress;
    if constexpr (!restores_cut)
      if (o.surface_correction)
        detail::refuse("diametral_compression: surface_correction needs a law with uniaxial_energy and scale_stiffness "
                       "(the cohesive beam's, packing/surface_correction.hpp); this law has neither");
    if (o.surface_correction && o.lambda > 0 && !o.carve_hole)
      detail::refuse("diametral_compression: surface_correction needs a drilled hole (carve_hole = true): a hole "
                   "packed against its wall (lambda = ", o.lambda, ") cut no bonds to restore");
    bond_network_options<S> bo;
    bo.target_Z = S(o.Z);
    bo.min_bonds = o.min_bonds;
    bo.reach = S(o.bond_reach);
    particles<Sp> p, whole;
    std::vector<index_t> kept;
    std::vector<bond_pair> whole_pairs;
    std::vector<bond_pair> loaded_pairs;
    const auto packed_in = [&](const cylinder<Sp>& b) {
      if (o.packing_file.empty()) return pack(b, sizes, po, report);
      return detail::load_saved_packing(o.packing_file, b, mean_r, loaded_pairs, report);
    };
    if (o.lambda > 0 && o.carve_hole) {  // drill the hole into a packed tablet (packing/carve.hpp)
      diametral_compression_options solid = o;
      solid.lambda = 0;
      const cylinder<Sp> solid_body = make_body(solid);
      whole = packed_in(solid_body);
      kept = carve_indices(whole, body_);
      if (o.surface_correction) whole_pairs = loaded_pairs.empty() ? bond_network(whole, solid_body, bo).pairs : loaded_pairs;
      if (!o.save_packing_file.empty()) save_packing(o.save_packing_file, whole, whole_pairs);
      p = subset(whole, kept);
      if (report) report->particles = p.size();
      if (!o.surface_correction) whole = particles<Sp>{};
      net_ = bond_network(p, body_, bo);
    } else {
      p = packed_in(body_);
      if (loaded_pairs.empty()) {
        net_ = bond_network(p, body_, bo);
      } else {  // the file's bonds, with the statistics bond_network gives
        net_ = {};
        net_.pairs = std::move(loaded_pairs);
        net_.gap = std::numeric_limits<S>::quiet_NaN();  // not known: the file holds the pairs only
        coordination<S>(net_.pairs, p.size(), net_.histogram, net_.Z, net_.fraction_below_3);
      }
      if (!o.save_packing_file.empty()) save_packing(o.save_packing_file, p, net_.pairs);
    }
    mean_d_ = 2 * mean_r;
    alpha_ = o.alpha > 0 ? o.alpha : std::max(o.alpha_min, std::asin(std::min(1.0, 3 * mean_d_ / o.R)));
    if (!(alpha_ > 0 && alpha_ < std::numbers::pi / 2))
      detail::fail("diametral_compression: contact half-angle alpha = ", alpha_, " rad must lie in (0, pi/2)");
    mark_contact_zones(p);
    const law l = make_law(o, given);
    bond_forces<law> bf(l);
    bf.connect(p, net_.pairs);
    if constexpr (restores_cut)
      if (!kept.empty() && o.surface_correction) sc_ = restore_cut_stiffness(l, whole, whole_pairs, kept, p, bf.b);
    driven_groups<Sp> dg;
    if (sprung()) {
      const double kn = mean_axial_stiffness(bf.b);
      for (const std::int32_t id : {left_group, right_group})
        dg.add_sprung(id, vector::Zero(), S(o.platen_stiffness * double(std::count(p.group.begin(), p.group.end(), id)) * kn));
    } else {
      dg.add(left_group, vector::Zero());
      dg.add(right_group, vector::Zero());
    }
    s_.emplace(std::move(p), std::move(bf), std::move(dg));
    s_->prepare();
    x0_ = s_->p.x;
  }
  /// The law's surface correction (packing/surface_correction.hpp): the beam has it.
  static constexpr bool restores_cut = requires(typename Law::state& st, const vector& n) {
    Law::uniaxial_energy(st, n, n);
    Law::scale_stiffness(st, S(1));
  };
  /// The beam of the options (after the checks above) or the given law.
  static law make_law(const diametral_compression_options& o, const Law* given) {
    if constexpr (beam)
      return given ? *given : law(S(o.E_mu), S(o.r_mu), S(o.nu_mu));
    else
      return *given;
  }

public:

  const diametral_compression_options& options() const { return o_; }
  const cylinder<Sp>& body() const { return body_; }
  scene_type& get_scene() { return *s_; }
  const scene_type& get_scene() const { return *s_; }
  const bond_network_result<S>& network() const { return net_; }
  index_t bond_count() const { return static_cast<index_t>(net_.pairs.size()); }
  double alpha() const { return alpha_; }          ///< contact half-angle (rad)
  bool sprung() const { return o_.platens == diametral_compression_options::platen_kind::sprung; }
  /// Displacement of each platen towards the centre (m): strain R rigid, 2 strain R sprung
  /// (the zone itself moves by less: the spring takes the rest).
  double platen_displacement() const { return (sprung() ? 2 : 1) * o_.strain * o_.R; }
  /// What the surface correction changed (all zero without it or without a hole).
  const surface_correction_report& surface_correction() const { return sc_; }
  double mean_diameter() const { return mean_d_; }  ///< m
  /// Number of particles in a platen group (left_group or right_group).
  index_t driven(std::int32_t group) const {
    return static_cast<index_t>(std::count(s_->p.group.begin(), s_->p.group.end(), group));
  }
  /// Thickness used for 2D areas (the tablet height h); 3D: h.
  double thickness() const { return o_.h; }
  /// Stress unit p = F / (pi R h) (Pa) of a load F (N).
  double stress_unit(double F) const { return F / (std::numbers::pi * o_.R * o_.h); }

  /// Moves the platens by platen_displacement() each and relaxes to equilibrium; checks it.
  diametral_compression_result solve(const std::function<void(const relax_progress&)>& progress = {}) {
    return solve_impl<eigen_ldlt>(progress, nullptr);
  }
  /// The direct path (Newton on the bonds' tangent) on a LinearSolver backend of the
  /// caller's (solvers/cholmod.hpp, say), whatever options().solver says; the backend keeps
  /// its factor.
  template <LinearSolver L>
  diametral_compression_result solve(L& backend, const std::function<void(const relax_progress&)>& progress = {}) {
    return solve_impl<L>(progress, &backend);
  }
private:
  template <LinearSolver L>
  diametral_compression_result solve_impl(const std::function<void(const relax_progress&)>& progress, L* backend) {
    const auto t0 = std::chrono::steady_clock::now();
    scene_type& s = *s_;
    auto& p = s.p;
    auto& dg = s.template get<driven_groups<Sp>>();
    const double delta = o_.strain * o_.R;
    p.x = x0_;
    for (index_t i = 0; i < p.size(); ++i) p.set_orientation(i, particles<Sp>::identity());
    const bool rigid = !sprung();
    for (index_t i = 0; i < p.size(); ++i) {
      const auto g = p.group[static_cast<std::size_t>(i)];
      if (rigid && g == left_group) p.x(0, i) += S(delta);
      else if (rigid && g == right_group) p.x(0, i) -= S(delta);
      else if (o_.affine_guess) p.x(0, i) -= S(delta * double(x0_(0, i)) / o_.R);
    }
    if (!rigid) {  // the springs' rest is the reference (taken at construction)
      dg[left_group].displacement = vector::Zero();
      dg[right_group].displacement = vector::Zero();
      dg[left_group].displacement(0) = S(platen_displacement());
      dg[right_group].displacement(0) = S(-platen_displacement());
    }
    // The force scale is not known before the solution: estimate it from the affine
    // start (a uniform strain of delta / R over the section) and refine it as F emerges.
    s.compute_forces();
    dg.measure_all(s);
    double F = std::max(std::abs(double(dg[right_group].reaction(0))), std::abs(double(dg[left_group].reaction(0))));
    if (!(F > 0)) detail::fail("diametral_compression: no load on the platens after the displacement");
    const double r0 = double(residual_force(s)) / F;
    if (backend) return solve_direct(t0, F, r0, progress, *backend);
    if (o_.solver == diametral_compression_options::solver_kind::direct) {
      eigen_ldlt own;
      return solve_direct(t0, F, r0, progress, own);
    }
    relax_options<S> ro;
    ro.throw_if_not_converged = false;
    const long chunk = 2000;
    long steps = 0;
    double res = r0;
    double target = o_.tolerance;  // tightened below tolerance while the reactions do not balance
    double best = r0, window_best = std::numeric_limits<double>::infinity();  // the stall test (relax.hpp)
    long window_start = 0;
    for (;;) {
      ro.force_scale = S(F);  // fixed: relax's default would be relative to each chunk's start
      ro.tolerance = S(target);
      ro.max_steps = std::min<long>(chunk, o_.max_steps - steps);
      const relax_result<S> r = relax(s, ro);
      steps += r.steps;
      s.compute_forces();
      dg.measure_all(s);
      const double Fr = double(dg[right_group].reaction(0)), Fl = double(dg[left_group].reaction(0));
      const double Fnew = 0.5 * (Fr - Fl);
      res = double(residual_force(s)) / std::abs(Fnew);
      F = std::abs(Fnew);
      const double bal = std::abs(Fr + Fl) / F;
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (progress) {
        const double frac = std::clamp(std::log(r0 / std::max(res, 1e-300)) / std::log(r0 / o_.tolerance), 0.0, 1.0);
        progress({steps, res, res <= o_.tolerance ? 1.0 : frac, secs});
      }
      if (res <= o_.tolerance && bal <= o_.balance_tolerance / 2) break;
      best = std::min(best, res);
      if (o_.stall_steps > 0 && res > o_.tolerance && steps - window_start >= o_.stall_steps) {
        if (!(best < 0.99 * window_best))
          detail::fail("diametral_compression: FIRE stalled after ", steps, " steps: the best relative residual ", best,
                       " fell by less than 1 % in the last stall_steps = ", o_.stall_steps, " steps, above the tolerance ",
                       o_.tolerance, sizeof(S) == 4 ? ": the round-off floor of float at this size (use double, or a looser "
                                                      "tolerance)"
                                                    : ": a mechanism, or the round-off floor (a looser tolerance)");
        window_best = best;
        window_start = steps;
      }
      // residual met but reactions not yet balanced (or FIRE saw nothing to do): tighten
      if (res <= target || r.steps == 0) target = std::min(target, res) / 4;
      if (steps >= o_.max_steps)
        detail::fail("diametral_compression: no equilibrium after max_steps = ", o_.max_steps,
                     " FIRE steps: relative residual ", res, " (tolerance ", o_.tolerance, "), |F_left + F_right| / F = ",
                     bal, " (limit ", o_.balance_tolerance / 2, ")");
    }
    return finish(t0, res, steps);
  }
private:
  /// The direct path: Newton on the bonds' tangent until the residual and the balance
  /// hold (the force scale, unknown before the solution, refined as F emerges).
  template <LinearSolver L>
  diametral_compression_result solve_direct(std::chrono::steady_clock::time_point t0, double F, double r0,
                                            const std::function<void(const relax_progress&)>& progress, L& backend) {
    scene_type& s = *s_;
    auto& dg = s.template get<driven_groups<Sp>>();
    direct_static_options<S> dso;
    dso.throw_if_not_converged = false;
    dso.progress = o_.solve_progress;
    double target = o_.tolerance / 100, res = r0;  // Newton is cheap past the factorisation
    long iterations = 0;
    const auto& bonds = s.template get<bond_forces<law>>().b;
    {  // the initial-stiffness method: the tangent of the stress-free rest state (positive
       // definite, as an LL^T backend needs), factorised once for every pass below
      const auto x = s.p.x;
      const auto q = s.p.q;
      s.p.x = x0_;
      for (index_t i = 0; i < s.p.size(); ++i) s.p.set_orientation(i, particles<Sp>::identity());
      direct_ = factorize_tangent(s, bonds, dso, backend);
      s.p.x = x;
      s.p.q = q;
      // clusters no bond links to the platens carry no load: back to their rest state. The
      // affine guess would prestress them, and a prestressed cluster's rigid rotation has a
      // negative stiffness the rest tangent (a weak tie there) does not see, which makes
      // modified Newton diverge on it (a million discs hold such clusters)
      const std::vector<char> loose = detail::number_static_dofs(s, bonds).floating;
      for (index_t i = 0; i < s.p.size(); ++i)
        if (loose[static_cast<std::size_t>(i)]) {
          s.p.x.col(i) = x0_.col(i);
          s.p.set_orientation(i, particles<Sp>::identity());
        }
    }
    dso.reuse_factor = true;
    for (int pass = 0;; ++pass) {
      dso.force_scale = S(F);  // fixed, as for FIRE's chunks: each pass resumes the last
      dso.tolerance = S(target);
      const direct_static_result r = direct_static(s, bonds, dso, backend);
      iterations += r.iterations;
      direct_.iterations += r.iterations;
      direct_.residual = r.residual;
      direct_.converged = r.converged;
      direct_.stalled = r.stalled;
      direct_.solve_seconds += r.solve_seconds;
      dg.measure_all(s);
      const double Fr = double(dg[right_group].reaction(0)), Fl = double(dg[left_group].reaction(0));
      F = std::abs(0.5 * (Fr - Fl));
      res = double(residual_force(s)) / F;
      const double bal = std::abs(Fr + Fl) / F;
      if (progress)
        progress({iterations, res, res <= o_.tolerance ? 1.0 : 0.0,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
      if (res <= o_.tolerance && bal <= o_.balance_tolerance / 2) break;
      if (pass >= 3 || !r.converged)
        detail::fail("diametral_compression: the direct solver reached no equilibrium: relative residual ", res,
                     " (tolerance ", o_.tolerance, "), |F_left + F_right| / F = ", bal, " (limit ",
                     o_.balance_tolerance / 2, ") after ", iterations, " Newton iterations",
                     !r.stalled ? std::string()
                     : sizeof(S) == 4
                         ? detail::message(": stalled at float's round-off floor: positions near R carry a rounding of ",
                                           std::numeric_limits<float>::epsilon(), " R, ",
                                           double(std::numeric_limits<float>::epsilon()) / o_.strain,
                                           " of the platen displacement strain R (strain = ", o_.strain,
                                           "); use double, or a larger strain with a looser tolerance")
                               .substr(9)  // without its "beamdem: "
                         : std::string(": stalled at the round-off floor of the residual (it grows with the particle "
                                       "count, about 2e-8 at 200,000 discs); ask for a looser tolerance"));
      target = std::min(target, res) / 4;
    }
    return finish(t0, res, iterations);
  }

  /// Reactions, energies and the balance check of the solved state. Both paths leave the
  /// forces of the final state computed and the reactions measured: nothing is recomputed.
  diametral_compression_result finish(std::chrono::steady_clock::time_point t0, double res, long steps) {
    scene_type& s = *s_;
    auto& dg = s.template get<driven_groups<Sp>>();
    diametral_compression_result out;
    out.F_right = double(dg[right_group].reaction(0));
    out.F_left = double(dg[left_group].reaction(0));
    out.F = 0.5 * (out.F_right - out.F_left);
    if (!(out.F > 0))
      detail::fail("diametral_compression: the load F = ", out.F, " N is not compressive (check the contact zones)");
    out.balance = std::abs(out.F_right + out.F_left) / out.F;
    out.residual = res;
    out.steps = steps;
    out.elastic_energy = double(s.stored_energy());
    out.work = out.F * platen_displacement();  // (1/2) F (2 d_p); sprung: the springs' energy is in elastic_energy
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!(out.balance <= o_.balance_tolerance))
      detail::fail("diametral_compression: the platen reactions do not balance: |F_left + F_right| / F = ", out.balance,
                   " must be <= ", o_.balance_tolerance, " (F_left = ", out.F_left, " N, F_right = ", out.F_right, " N)");
    return out;
  }

public:
  /// Figures of the last direct solve (zero with FIRE): dofs, fill, phase times.
  const direct_static_result& direct_report() const { return direct_; }

  /// The particles in the stress-free state the bonds were made in (as packed, at rest,
  /// unrotated; contact zones marked by group), e.g. to start another scene on them.
  particles<Sp> reference_particles() const {
    particles<Sp> p = s_->p;
    p.x = x0_;
    for (index_t i = 0; i < p.size(); ++i) p.set_orientation(i, particles<Sp>::identity());
    p.v.setZero();
    p.w.setZero();
    p.f.setZero();
    p.t.setZero();
    return p;
  }

  /// Per-particle Zhou tensors at the current state.
  std::vector<stress_tensor<D>> zhou() const { return zhou_tensors(s_->p, s_->template get<bond_forces<law>>().b); }

  /// Halo estimator of the current Zhou tensors (R_h, h_h in m; h_h ignored in 2D) at the
  /// reference positions, where the body is defined: evaluate it there too (a particle
  /// carved at the hole's edge moves into the hole under load).
  halo_estimator<Sp> halo(halo_shape shape) const {
    return halo_estimator<Sp>(body_, shape, reference_particles(), zhou(), o_.h);
  }

  /// The positions of the stress-free state the bonds were made in (m), by particle.
  const typename particles<Sp>::template columns<D>& reference_positions() const { return x0_; }

  /// The peak memory estimated before packing (scenes/memory_estimate.hpp).
  const memory_estimate& memory() const { return mem_; }

private:
  static cylinder<Sp> make_body(const diametral_compression_options& o) {
    require_positive("diametral_compression: tablet radius R (m)", o.R);
    require_positive("diametral_compression: tablet height h (m)", o.h);
    if (!(o.lambda >= 0 && o.lambda < 1))
      detail::refuse("diametral_compression: hole ratio lambda = ", o.lambda, " must lie in [0, 1)");
    // checked before packing, as lambda is (make_body runs first)
    if (!(o.alpha_min > 0)) detail::refuse("diametral_compression: alpha_min = ", o.alpha_min, " rad must be > 0");
    if constexpr (D == 3)
      return cylinder<Sp>(S(o.R), S(o.h), S(o.lambda));
    else
      return cylinder<Sp>(S(o.R), S(o.lambda));
  }

  /// Outer-layer particles (rim clearance below half a mean radius) within alpha of the
  /// x axis join the platen groups. Sprung platens take only particles of the bonded body
  /// (its largest bonded cluster): an unbonded particle in the zone would take its share
  /// of the traction with nothing to hold it (a rigid zone prescribes it, and it carries
  /// nothing).
  void mark_contact_zones(particles<Sp>& p) const {
    const double R = o_.R;
    const std::vector<char> body = sprung() ? largest_cluster(p.size(), net_.pairs) : std::vector<char>();
    index_t nl = 0, nr = 0;
    for (index_t i = 0; i < p.size(); ++i) {
      if (!body.empty() && !body[static_cast<std::size_t>(i)]) continue;
      const double x = double(p.x(0, i)), y = double(p.x(1, i));
      const double rho = std::hypot(x, y);
      if (R - rho - double(p.radius(i)) > 0.25 * mean_d_) continue;
      const double ang = std::atan2(std::abs(y), std::abs(x));
      if (ang > alpha_) continue;
      p.group[static_cast<std::size_t>(i)] = x > 0 ? right_group : left_group;
      (x > 0 ? nr : nl)++;
    }
    if (nl == 0 || nr == 0)
      detail::fail("diametral_compression: a contact zone is empty (", nl, " and ", nr,
                   " particles): alpha = ", alpha_, " rad is too narrow for particles of diameter ", mean_d_, " m");
  }

  diametral_compression_options o_;
  memory_estimate mem_;
  cylinder<Sp> body_;
  bond_network_result<S> net_;
  double mean_d_ = 0, alpha_ = 0;
  surface_correction_report sc_;
  direct_static_result direct_;
  std::optional<scene_type> s_;
  typename particles<Sp>::template columns<D> x0_;
};

}  // namespace beamdem
