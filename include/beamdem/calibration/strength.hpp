// beamdem/calibration/strength.hpp: the beam strength sigma_f from a macroscopic tensile
// strength sigma_t, by a quasi-static virtual tension test to the peak (issue 6,
// docs/calibration.md "Micro strength").
//
// The test (tension_strength) takes the bonded box of make_sample and the smooth platens of
// elastic_test: the platen layers hold their coordinate along the axis at a probe strain
// eps_0, and move and rotate freely otherwise. It then runs the event-driven sequence of
// quasi-static lattice fracture, with no time, no rate and no damping:
//
//   1. relax() to the equilibrium of the current (damaged) lattice at eps_0;
//   2. sigma_0 = F / A, the platen reaction over the nominal section (as elastic_test);
//   3. every intact beam k: the beam stress sigma_k = N/S + |M| a/I of its loads
//      (cohesive_beam::stresses, the max_tensile_stress criterion), and its strength
//      sigma_f c_k (c_k the per-beam factor, 1 without scatter);
//   4. the beams are linear elastic, so the load that breaks the next beam is
//      eps = eps_0 / max_k(sigma_k / (sigma_f c_k)) with macroscopic stress
//      sigma = sigma_0 eps / eps_0 (an event of the curve);
//   5. that beam breaks; repeat until the event stress falls below `stop_fraction` of
//      the peak, or no beam is in tension (the sample came apart).
//
// sigma_f cancels out: every event stress is proportional to it, so the test returns the
// ratio sigma_peak / sigma_f, and the calibration is sigma_f = sigma_t / ratio
// (beam_strength_for). E_mu cancels out too. One beam breaks per event (the standard
// quasi-static lattice algorithm); the curve may snap back (the strain falls between
// events), which a displacement-driven dynamic test would cross dynamically.
#pragma once

#include <beamdem/calibration/elastic.hpp>
#include <beamdem/laws/failure.hpp>

#include <chrono>
#include <cmath>
#include <vector>

namespace beamdem::calibration {

struct strength_options {
  int axis = 0;                 ///< tension along x (0), y (1) or z (2)
  double strain = 1e-4;         ///< probe strain eps_0 of the elastic solves (> 0; linear)
  double end_layer = 1.0;       ///< platen thickness, mean diameters
  double tolerance = 1e-6;      ///< relax residual / |F| of each solve
  double nu_mu = 0.3;           ///< beam Poisson ratio (torsion only)
  double thickness_2d = 0;      ///< 2D stress thickness (m); 0: one mean diameter
  double stop_fraction = 0.5;   ///< stop once an event's stress is below this fraction of the peak
  long max_events = 100000;     ///< at most this many broken beams
  std::int64_t max_steps = 400000;  ///< per relaxation
};

/// One event: the beam that breaks next, and the load at which it does.
struct strength_event {
  index_t bond;
  double strain;        ///< axial strain at the event (per unit sigma_f / E_mu: see strength_result)
  double stress_ratio;  ///< macroscopic stress / sigma_f
};

struct strength_result {
  double peak_ratio = 0;    ///< sigma_peak / sigma_f: the macroscopic strength per unit beam strength
  double first_ratio = 0;   ///< sigma at the first beam failure / sigma_f
  long events_to_peak = 0;  ///< beams broken up to and including the peak event
  long events = 0;          ///< beams broken in all
  bool separated = false;   ///< the sample came apart (no beam left in tension)
  std::vector<strength_event> curve;  ///< strains are for sigma_f = E_mu (scale by sigma_f / E_mu)
  std::int64_t steps = 0;   ///< relaxation steps, all solves
  double worst_residual = 0;  ///< largest final relax residual / |F| over the solves
  double seconds = 0;
};

/// Quasi-static tension test to the peak (file comment). `factor` is empty (all beams
/// equal) or one strength factor c_k per bond of the sample (weibull_factors).
template <int D>
strength_result tension_strength(const sample<D>& smp, double E_mu, double r_mu, const std::vector<double>& factor = {},
                                 const strength_options& o = {}) {
  using Sp = space<D, double>;
  using law = cohesive_beam<Sp>;
  using platens = detail::smooth_platens<Sp>;
  using sc = scene<Sp, bond_forces<law>, platens>;
  const auto t0 = std::chrono::steady_clock::now();
  if (o.axis < 0 || o.axis >= D) beamdem::detail::fail("tension_strength: axis = ", o.axis, " must lie in [0, ", D, ")");
  if (!(o.strain > 0 && o.strain <= 1e-2))
    beamdem::detail::fail("tension_strength: strain = ", o.strain, " must lie in (0, 0.01] (tension, linear elasticity)");
  require_positive("tension_strength: end_layer (mean diameters)", o.end_layer);
  require_positive("tension_strength: tolerance", o.tolerance);
  if (!(o.stop_fraction > 0 && o.stop_fraction < 1))
    beamdem::detail::fail("tension_strength: stop_fraction = ", o.stop_fraction, " must lie in (0, 1)");
  if (!factor.empty() && factor.size() != smp.pairs.size())
    beamdem::detail::fail("tension_strength: ", factor.size(), " strength factors for ", smp.pairs.size(), " bonds");
  for (const double c : factor) require_positive("tension_strength: beam strength factor", c);

  const int a = o.axis;
  const index_t n = smp.p.size();
  const double Rm = smp.mean_radius;
  sc s{smp.p, bond_forces<law>(law(E_mu, r_mu, o.nu_mu)), platens{}};
  auto& bf = s.template get<bond_forces<law>>();
  bf.connect(s.p, smp.pairs);
  auto& pl = s.template get<platens>();
  detail::set_up_tension(s.p, pl, smp, a, o.end_layer);
  const typename Sp::vector c = (smp.lo + smp.hi) / 2;
  for (index_t i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) s.p.x(d, i) = smp.p.x(d, i) + (d == a ? o.strain : -0.25 * o.strain) * (smp.p.x(d, i) - c(d));
  double A = 1;
  for (int b = 0; b < D; ++b)
    if (b != a) A *= smp.hi(b) - smp.lo(b);
  if constexpr (D == 2) A *= o.thickness_2d > 0 ? o.thickness_2d : 2 * Rm;
  s.prepare();

  strength_result r;
  double F_ref = 0;
  for (long event = 0; event < o.max_events; ++event) {
    s.compute_forces();
    const double F_start = 0.5 * std::abs(pl.F_lo - pl.F_hi);
    relax_options<double> ro;
    // the platen load; without one, the first event's reaction (0 at event 0: relative to
    // the start's residual), a scale of the test's loads where 1 N was none
    ro.force_scale = F_start > 0 ? F_start : F_ref;
    ro.tolerance = o.tolerance;
    ro.max_steps = o.max_steps;
    ro.throw_if_not_converged = false;
    const auto rr = relax(s, ro);
    r.steps += rr.steps;
    s.compute_forces();
    const double F = 0.5 * (pl.F_lo - pl.F_hi);  // > 0 in tension
    if (event == 0) F_ref = std::abs(F);
    // nothing carries the load: what is left is the relaxation's residual
    if (!(std::abs(F) > 100 * o.tolerance * F_ref)) {
      r.separated = true;
      break;
    }
    if (!rr.converged)
      beamdem::detail::fail("tension_strength: no equilibrium after ", rr.steps, " relaxation steps at event ", event,
                            " (residual ", rr.residual, " > tolerance ", o.tolerance, ")");
    r.worst_residual = std::max(r.worst_residual, double(rr.residual));
    const double sigma0 = F / A;
    // the beam closest to its strength
    double worst = 0;
    index_t k_worst = -1;
    for (index_t k = 0; k < bf.b.size(); ++k) {
      const auto& st = bf.b.state[static_cast<std::size_t>(k)];
      if (st.broken) continue;
      const auto [i, j] = bf.b.ends[static_cast<std::size_t>(k)];
      const auto dfm = law::deform(st, s.p.x.col(i), s.p.x.col(j), s.p.q.col(i), s.p.q.col(j));
      const double sig = law::stresses(st, dfm, bond_load<Sp>{}).sigma;
      const double q = sig / (E_mu * (factor.empty() ? 1.0 : factor[static_cast<std::size_t>(k)]));  // sigma_f = E_mu
      if (q > worst) worst = q, k_worst = k;
    }
    if (k_worst < 0 || !(worst > 0) || !(sigma0 > 0)) {
      r.separated = true;
      break;
    }
    // with sigma_f = E_mu the event is at eps = eps_0 / worst; ratios do not depend on sigma_f
    const double ratio = sigma0 / worst / E_mu;
    r.curve.push_back({k_worst, o.strain / worst, ratio});
    if (event == 0) r.first_ratio = ratio;
    if (ratio > r.peak_ratio) r.peak_ratio = ratio, r.events_to_peak = event + 1;
    bf.b.state[static_cast<std::size_t>(k_worst)].broken = static_cast<std::uint8_t>(1 + static_cast<int>(failure_mode::tension));
    r.events = event + 1;
    if (ratio < o.stop_fraction * r.peak_ratio) break;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

/// The beam strength sigma_f (Pa) that gives the macroscopic tensile strength sigma_t
/// (Pa) in the test `r`: sigma_f = sigma_t / (sigma_peak / sigma_f).
inline double beam_strength_for(double sigma_t, const strength_result& r) {
  require_positive("beam_strength_for: macroscopic tensile strength sigma_t (Pa)", sigma_t);
  if (!(r.peak_ratio > 0)) beamdem::detail::fail("beam_strength_for: the tension test has no peak (peak_ratio = ", r.peak_ratio, ")");
  return sigma_t / r.peak_ratio;
}

}  // namespace beamdem::calibration
