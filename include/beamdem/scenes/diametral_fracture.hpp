// beamdem/scenes/diametral_fracture.hpp: the diametral compression test driven to failure
// (docs/strength.md).
//
// Starts from the packed and bonded tablet of a diametral_compression (the same particles,
// bonds and contact zones) and integrates the dynamics with velocity Verlet:
//
//   * the two contact zones move towards each other at the platen speed v (each side),
//     rigid and stuck, as in the elastic test, or pushed by sprung platens as a uniform
//     traction (fracture_options::sprung_platens); the speed rises smoothly
//     from 0 over the first `ramp` transits (a sudden start sends a shock that breaks
//     beams early);
//   * the beams are cohesive_beam<Sp, Failure>; a beam whose stresses reach the criterion
//     breaks and leaves the force loop (bond_forces);
//   * mass-proportional Rayleigh damping, ratio zeta at the tablet's lowest diametral
//     mode, keeps the loading quasi-static; its dissipated energy is tracked;
//   * the scene names exactly these effects, plus any Extra effects the caller adds (the
//     post-failure `contacts`, for instance).
//
// Loading rate. The physical test (1 mm/min) is ~1e6 wave transits long, out of reach of an
// explicit scheme. The time unit here is the transit time T = 2R / c of a wave across the
// diameter, with c = mean over bonds of L sqrt(k_n / m) (the lattice's longitudinal wave
// speed, within a factor 1.5 of the medium's). The platens move by `rate` R per transit;
// the peak force converges as rate -> 0 (docs/strength.md measures it: the loading-rate
// knob of accuracy against cost).
//
// Energy balance, checked at every output: W = U + K + D + E_b, with W the work of the
// platens (driven_groups, trapezoid rule), U the stored energy of the effects (bond strain
// energy, contacts), K the kinetic energy of the free particles, D the energy dissipated
// by damping (and by every Extra effect with a `dissipated` member) and E_b the strain
// energy the broken beams released: what they held when they broke, less what an Extra
// effect took over at that moment (`inherited_energy`: a contact that carries on the
// compression of a broken beam, effects/contacts.hpp).
#pragma once

#include <beamdem/effects/bond_forces.hpp>
#include <beamdem/effects/damping.hpp>
#include <beamdem/effects/driven_groups.hpp>
#include <beamdem/integrate/velocity_verlet.hpp>
#include <beamdem/io/checkpoint.hpp>
#include <beamdem/laws/cohesive_beam.hpp>
#include <beamdem/laws/failure.hpp>
#include <beamdem/scene/scene.hpp>
#include <beamdem/scenes/diametral_compression.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace beamdem {

struct fracture_options {
  double rate = 2e-5;             ///< platen displacement / R per wave transit time (each side)
  double zeta = 0.3;              ///< mass-proportional damping ratio at the lowest diametral mode
  double dt_fraction = 0.5;       ///< time step / critical step
  double ramp = 2;                ///< the platen speed rises as sin^2 over this many transits (no shock)
  double drop = 0.5;              ///< failure: F below drop * F_max after beams broke
  double max_strain = 0.02;       ///< stop unbroken at platen displacement / R
  double outputs_per_transit = 2; ///< output points per transit time
  bool stop_at_failure = true;    ///< false: run on to max_strain
  long stop_after_broken = 0;     ///< > 0: stop once this many beams broke (initiation studies)
  /// false: the contact zones are rigid and stuck (a flat punch, as in the elastic test);
  /// true: sprung platens push them as a uniform traction, the particles free to move
  /// against each other and rotate (driven_groups::add_sprung, docs/strength.md "Rigid
  /// and sprung platens"); name `contacts` too, or a loaded particle that loses its
  /// beams is pushed through the tablet
  bool sprung_platens = false;
  /// sprung platens: spring stiffness in units of (zone particles) x (mean beam axial stiffness)
  double platen_stiffness = 1;
};

/// One output point of the loading curve.
struct fracture_point {
  double time = 0;          ///< s
  double delta = 0;         ///< platen displacement, each side (m)
  double F = 0;             ///< diametral load (N), mean of the two reactions
  double F_left = 0, F_right = 0;  ///< x reactions (N)
  double W = 0;             ///< work of the platens (J)
  double U = 0;             ///< stored (elastic) energy gained since the start (J; contacts of the packing may hold some at t = 0)
  double K = 0;             ///< kinetic energy (J)
  double D = 0;             ///< dissipated energy (J)
  double E_broken = 0;      ///< strain energy released by the broken beams (J): held at the break, less what contacts inherited
  long broken = 0;          ///< broken beams so far
  double balance_error() const { return W > 0 ? std::abs(W - (U + K + D + E_broken)) / W : 0.0; }
};

struct fracture_result {
  std::vector<fracture_point> curve;
  double F_max = 0;                ///< peak load (N)
  double delta_at_peak = 0;        ///< platen displacement at the peak, each side (m)
  double sigma_t = 0;              ///< tensile strength F_max / (pi R h) (Pa)
  double F_first = 0;              ///< load when the first beam broke (N)
  double delta_first = 0;          ///< platen displacement then, each side (m)
  long broken_bonds = 0;
  double broken_fraction = 0;      ///< broken / all beams
  double energy_balance_error = 0; ///< max over the output points of |W - (U + K + D + E_b)| / W
  bool failed = false;             ///< the load dropped below drop * F_max
  long steps = 0;
  double dt = 0, dt_crit = 0;      ///< s
  double speed = 0;                ///< platen speed, each side (m/s)
  double transit_time = 0;         ///< 2R / c (s)
  double wave_speed = 0;           ///< c (m/s)
  double alpha = 0;                ///< mass-proportional damping coefficient (1/s)
  double seconds = 0;              ///< wall time
};

template <Space Sp, class Failure = max_tensile_stress<typename Sp::scalar>, class... Extra>
class diametral_fracture {
public:
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using law = cohesive_beam<Sp, Failure>;
  using scene_type = scene<Sp, bond_forces<law>, driven_groups<Sp>, rayleigh_damping<Sp>, Extra...>;
  static constexpr std::int32_t left_group = diametral_compression<Sp>::left_group;
  static constexpr std::int32_t right_group = diametral_compression<Sp>::right_group;

  diametral_fracture(const diametral_compression<Sp>& test, Failure failure, const fracture_options& o = {}, Extra... extra)
      : o_(o), R_(test.options().R), h_(test.options().h) {
    require_positive("diametral_fracture: rate (platen displacement / R per transit)", o.rate);
    require_positive("diametral_fracture: dt_fraction", o.dt_fraction);
    if (!(o.dt_fraction <= 1))
      detail::fail("diametral_fracture: dt_fraction = ", o.dt_fraction, " must be <= 1 (the critical step)");
    if (!(o.zeta >= 0 && o.zeta < 1)) detail::fail("diametral_fracture: damping ratio zeta = ", o.zeta, " must lie in [0, 1)");
    if (!(o.drop > 0 && o.drop < 1)) detail::fail("diametral_fracture: drop = ", o.drop, " must lie in (0, 1)");
    require_positive("diametral_fracture: max_strain", o.max_strain);
    require_positive("diametral_fracture: outputs_per_transit", o.outputs_per_transit);
    if (!(o.stop_after_broken >= 0))
      detail::fail("diametral_fracture: stop_after_broken = ", o.stop_after_broken, " must be >= 0");
    if (!(o.ramp >= 0)) detail::fail("diametral_fracture: ramp = ", o.ramp, " transits must be >= 0");
    const auto& to = test.options();
    law l(S(to.E_mu), S(to.r_mu), S(to.nu_mu), std::move(failure));
    bond_forces<law> bf(std::move(l));
    particles<Sp> p = test.reference_particles();
    bf.connect(p, test.network().pairs);
    bf.b.build_adjacency(p.size());
    c_ = wave_speed(p, bf);
    T_ = 2 * R_ / c_;
    v_ = o.rate * R_ / T_;
    alpha_ = 2 * o.zeta * std::numbers::pi / T_;  // omega_1 ~ pi c / (2R)
    driven_groups<Sp> dg;
    vector e = vector::Zero();
    e(0) = S(v_);
    if (o.sprung_platens) {
      require_positive("diametral_fracture: platen_stiffness", o.platen_stiffness);
      const double kn = mean_axial_stiffness(bf.b);
      for (const std::int32_t id : {left_group, right_group}) {
        const auto n = std::count(p.group.begin(), p.group.end(), id);
        dg.add_sprung(id, id == left_group ? e : vector(-e), S(o.platen_stiffness * double(n) * kn));
      }
    } else {
      dg.add(left_group, e);
      dg.add(right_group, -e);
    }
    rayleigh_damping<Sp> rd(S(alpha_), S(0));
    rd.track_dissipation = true;
    s_.emplace(std::move(p), std::move(bf), std::move(dg), std::move(rd), std::move(extra)...);
  }

  scene_type& get_scene() { return *s_; }
  const scene_type& get_scene() const { return *s_; }
  const bond_forces<law>& bonds_effect() const { return s_->template get<bond_forces<law>>(); }
  double platen_speed() const { return v_; }
  double transit_time() const { return T_; }

  /// Loads until the force drops below drop * F_max (or to max_strain); `progress` sees
  /// every output point. After load_checkpoint(), continues from the checkpoint's state
  /// (the first points of the curve are the checkpoint's, and progress sees only the new
  /// ones): the result is bit for bit that of the run that was never stopped.
  fracture_result run(const std::function<void(const fracture_point&)>& progress = {}) {
    const auto t0 = std::chrono::steady_clock::now();
    scene_type& s = *s_;
    s.prepare();
    fracture_result& r = r_;
    r.dt_crit = double(s.critical_dt());
    r.dt = o_.dt_fraction * r.dt_crit;
    r.speed = v_;
    r.transit_time = T_;
    r.wave_speed = c_;
    r.alpha = alpha_;
    velocity_verlet<scene_type> vv(s, S(r.dt));
    auto& dg = s.template get<driven_groups<Sp>>();
    const auto& bf = s.template get<bond_forces<law>>();
    dg.measure_all(s);
    const bool resumed = pending_.has_value();
    if constexpr (scene_type::checkpointable) {
      if (resumed) {  // after everything that prepares or evaluates the scene: the state is the checkpoint's
        auto in = pending_->reader();
        restore(in);
        pending_.reset();
      }
    }
    if (!resumed) U0_ = double(s.stored_energy());
    const double U0 = U0_;
    const double seconds_before = r.seconds;
    const long every = std::max(1L, std::lround(T_ / (o_.outputs_per_transit * r.dt)));
    const auto load = [&] { return 0.5 * (double(dg[right_group].reaction(0)) - double(dg[left_group].reaction(0))); };
    const auto point = [&] {
      fracture_point q;
      q.time = double(s.time);
      q.delta = std::abs(double(dg[right_group].displacement(0)));
      q.F_left = double(dg[left_group].reaction(0));
      q.F_right = double(dg[right_group].reaction(0));
      q.F = 0.5 * (q.F_right - q.F_left);
      q.W = double(dg[left_group].work + dg[right_group].work);
      q.U = double(s.stored_energy()) - U0;
      q.K = double(s.kinetic_energy());
      q.E_broken = double(bf.broken_energy);
      s.for_each([&](const auto& e) {
        if constexpr (requires { e.dissipated; }) q.D += double(e.dissipated);
        if constexpr (requires { e.inherited_energy; }) q.E_broken -= double(e.inherited_energy);
      });
      q.broken = long(bf.broken_count());
      r.energy_balance_error = std::max(r.energy_balance_error, q.balance_error());
      r.seconds = seconds_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      r.curve.push_back(q);
      if (progress) progress(q);
    };
    if (!resumed) point();
    while (!done_) {
      if (o_.ramp > 0) {
        // speed of the step's midpoint, so the displacement is the integral of the ramp
        const double u = std::min(1.0, (double(s.time) + 0.5 * r.dt) / (o_.ramp * T_));
        const double k = std::sin(0.5 * std::numbers::pi * u);
        vector e = vector::Zero();
        e(0) = S(v_ * k * k);
        dg.set_velocity(left_group, e);
        dg.set_velocity(right_group, -e);
      }
      vv.step();
      const double F = load();
      const double delta = std::abs(double(dg[right_group].displacement(0)));
      if (F > r.F_max) r.F_max = F, r.delta_at_peak = delta;
      if (r.F_first == 0 && bf.broken_count() > 0) r.F_first = F, r.delta_first = delta;
      const bool failed = bf.broken_count() > 0 && F < o_.drop * r.F_max;
      done_ = (failed && o_.stop_at_failure) || delta >= o_.max_strain * R_ ||
              (o_.stop_after_broken > 0 && long(bf.broken_count()) >= o_.stop_after_broken);
      if (failed) r.failed = true;
      if (done_ || s.steps % every == 0) point();
    }
    r.steps = long(s.steps);
    r.sigma_t = r.F_max / (std::numbers::pi * R_ * h_);
    r.broken_bonds = long(bf.broken_count());
    r.broken_fraction = double(r.broken_bonds) / double(bf.b.size());
    r.seconds = seconds_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  }

  /// The loading so far: the points of the curve and the peak, as run() has them.
  const fracture_result& result_so_far() const { return r_; }

  /// Writes the state reached (call it from run()'s progress, at an output point) to
  /// `path`, atomically (io/checkpoint.hpp). `fingerprint` names the run: every option
  /// that shapes it, composed by the caller, so that a resume with other options is
  /// refused. Needs every Extra effect to archive its state (scene::state).
  void save_checkpoint(const std::string& path, const std::string& fingerprint) {
    static_assert(scene_type::checkpointable, "diametral_fracture::save_checkpoint: an Extra effect does not archive its "
                                              "state (scene::state, io/checkpoint.hpp)");
    io::state_out out;
    archive(out);
    io::save_checkpoint<Sp::dim, S>(path, fingerprint, out);
  }

  /// Reads a checkpoint of this run (the same tablet and options, named by the same
  /// fingerprint); the next run() continues from it, and result_so_far() holds the
  /// checkpoint's curve at once. Throws beamdem::invalid_input for a missing, corrupt or
  /// foreign file before anything is restored (a file that passes those checks but holds
  /// another scene type's state throws while restoring, and leaves this object unusable).
  void load_checkpoint(const std::string& path, const std::string& fingerprint) {
    static_assert(scene_type::checkpointable, "diametral_fracture::load_checkpoint: an Extra effect does not archive its "
                                              "state (scene::state, io/checkpoint.hpp)");
    pending_ = io::load_checkpoint<Sp::dim, S>(path, fingerprint);
    s_->prepare();  // the platen groups' members, which the state checks against
    auto in = pending_->reader();
    restore(in);  // now, so result_so_far() holds the checkpoint's curve; run() restores again once it has prepared
  }

private:
  /// c = mean over bonds of L sqrt(k_n / m), m the mean mass of the two ends.
  static double wave_speed(const particles<Sp>& p, const bond_forces<law>& bf) {
    double sum = 0;
    for (index_t k = 0; k < bf.b.size(); ++k) {
      const auto& ends = bf.b.ends[static_cast<std::size_t>(k)];
      const double L = double((p.x.col(ends[1]) - p.x.col(ends[0])).norm());
      const double m = 0.5 * double(p.mass(ends[0]) + p.mass(ends[1]));
      sum += L * std::sqrt(double(law::stiffness(bf.b.state[static_cast<std::size_t>(k)]).axial) / m);
    }
    if (!(sum > 0)) detail::fail("diametral_fracture: the tablet has no bonds");
    return sum / double(bf.b.size());
  }

  /// The run's own evolving state after the scene's: the curve, the peak, U_0, done.
  template <class Archive>
  void archive(Archive& a) {
    s_->state(a);
    a(r_.curve, r_.F_max, r_.delta_at_peak, r_.F_first, r_.delta_first, r_.energy_balance_error, r_.failed, r_.seconds, U0_,
      done_);
  }
  void restore(io::state_in& in) {
    archive(in);
    if (!in.finished()) detail::refuse("diametral_fracture: the checkpoint holds more state than this run (another scene type?)");
  }

  fracture_options o_;
  double R_, h_;
  double c_ = 0, T_ = 0, v_ = 0, alpha_ = 0;
  std::optional<scene_type> s_;
  fracture_result r_;
  double U0_ = 0;
  bool done_ = false;
  std::optional<io::checkpoint_file> pending_;
};

}  // namespace beamdem
