// beamdem/packing/pack.hpp: dense random packings of polydisperse spheres (discs in 2D)
// at a target volume (area) fraction, by swell-and-relax (docs/packing.md, "Algorithm").
//
//   1. Radii are drawn from the size distribution until their volume reaches phi V, then
//      scaled by one common factor (~1 + 1/N) so that sum(v) = phi V exactly.
//   2. Centres are placed uniformly at random in the body, at radii s0 R with s0 chosen so
//      that the packing starts at phi0 = 0.30 (3D), 0.45 (2D); particles are renumbered in
//      cell order so that neighbours are close in memory.
//   3. Stages: the radii are s R; the overlap energy U = sum_pairs d^2 / 2 + sum_walls d^2 / 2
//      (d = overlap) is minimised with FIRE (Bitzek et al. 2006) over a Verlet neighbour
//      list built with the cell grid, then s grows by a factor 1 + eps (eps adapts to how
//      hard the last stage was) until s = 1, where the minimisation runs to the final
//      overlap tolerance. Compression from a random state at a finite rate is isotropic
//      (no gravity, no preferred direction) and gives the random close packing structure.
//   4. Particles still crossing a wall by round-off are moved inside along the wall normal.
//
// A target above what the distribution can reach shows up as a stage whose energy stops
// decreasing (a jammed state): pack() then throws beamdem::error naming the fraction where
// it jammed. Every stage and the whole run also have iteration budgets, so it never hangs.
//
// Determinism: the only random numbers come from std::mt19937_64(seed) through our own
// transforms (sizes.hpp); forces are gathered per particle from a full neighbour list
// (each particle writes only its own force) and sums are reduced over fixed blocks of
// particles in block order, so the result is bit-identical for any number of threads.
//
// Speed: the pair loop and the list build have no data-dependent branch (pair_force,
// build_list); FIRE steps up to dt = 0.6 and the compression steps up to 10 % in phi
// while stages stay cheap (docs/packing.md, "Measured timings").
//
// The FIRE minimisation of one stage (neighbour list, forces, moves) is
// detail/overlap_fire.hpp; this file holds what makes it a packing: the size draw, the
// random start, the compression schedule, the deflation and the final projection.
#pragma once

#include <beamdem/core/cell_grid.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/detail/overlap_fire.hpp>
#include <beamdem/packing/domain.hpp>
#include <beamdem/packing/pack_options.hpp>
#include <beamdem/packing/sizes.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace beamdem {

namespace detail {

template <class T>
std::vector<T> permuted(const std::vector<T>& a, const std::vector<index_t>& order) {
  std::vector<T> b(a.size());
  for (std::size_t k = 0; k < order.size(); ++k) b[k] = a[static_cast<std::size_t>(order[k])];
  return b;
}

template <Domain Dom>
class packer : overlap_fire<Dom> {
  using base = overlap_fire<Dom>;
  using typename base::outcome;
  using base::build_list, base::forces, base::relax;
  using base::dom_, base::opt_, base::n_, base::r_, base::minv_, base::x_, base::v_, base::f_, base::s_,
      base::rmean_, base::rmax_, base::start_, base::nb_, base::tot_, base::dt_max_, base::iterations_,
      base::builds_;

public:
  using Sp = typename Dom::space_type;
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using columns = typename base::columns;
  static constexpr int D = Sp::dim;

  packer(const Dom& dom, const radius_distribution<S>& sizes, const pack_options<S>& opt)
      : base(dom, opt), sizes_(sizes) {}

  particles<Sp> run(pack_report<S>* report) {
    const auto t0 = t0_ = last_call_ = std::chrono::steady_clock::now();
    const double phi = opt_.target_phi > S(0) ? double(opt_.target_phi) : default_target_phi<D>;
    if (!(phi > 0 && phi < 1)) fail("pack: target phi = ", phi, " must lie in (0, 1)");
    require_positive("pack density rho", opt_.density);
    require_positive("pack overlap tolerance", opt_.overlap_tolerance);
    const double phi_c = opt_.compress_phi > S(0) ? double(opt_.compress_phi) : phi;
    if (!(phi_c >= phi && phi_c < 1))
      fail("pack: compress_phi = ", phi_c, " must lie in [target_phi = ", phi, ", 1)");
    draw_radii(phi);
    const double k = std::pow(phi_c / phi, 1.0 / D);  // inflation of the compression
    scale_radii(k);
    place(phi_c);
    relax_all(phi_c);
    scale_radii(1 / k);
    project_inside();
    particles<Sp> p;
    p.resize(n_);
    for (index_t i = 0; i < n_; ++i) p.set(i, x_.col(i), r_[i], opt_.density, opt_.group);
    double vol = 0;
    if (report || opt_.progress)
      for (index_t i = 0; i < n_; ++i) vol += volume_of(r_[i]);
    if (opt_.progress) {  // the last call: what the report will say
      pack_progress pp = progress_;
      pp.final_stage = true;
      pp.done = true;
      pp.phi = double(S(vol / double(dom_.volume())));
      pp.phi_goal = phi;
      pp.iterations = iterations_;
      pp.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      pp.fraction = 1;
      opt_.progress(pp);
    }
    if (report) {
      final_overlaps(*report);
      report->particles = n_;
      report->phi = S(vol / double(dom_.volume()));
      report->iterations = iterations_;
      report->stages = stages_;
      report->neighbour_builds = builds_;
      report->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    return p;
  }

private:
  static double volume_of(double R) {
    return D == 3 ? 4.0 / 3.0 * std::numbers::pi * R * R * R : std::numbers::pi * R * R;
  }

  void draw_radii(double phi) {
    const double V = double(dom_.volume());
    const double target = phi * V;
    const double mean_v = D == 3 ? 4.0 / 3.0 * std::numbers::pi * sizes_.moment(3) : std::numbers::pi * sizes_.moment(2);
    const double n_est = target / mean_v;
    if (n_est > double(opt_.max_particles))
      fail("pack: the body needs about ", n_est, " particles, more than max_particles = ", opt_.max_particles,
           " (larger particles or a smaller body)");
    if (n_est < 1) fail("pack: the body (volume ", V, ") holds less than one particle at phi = ", phi);
    std::mt19937_64 g(opt_.seed);
    r_.reserve(static_cast<std::size_t>(n_est * 1.01) + 16);
    double sum = 0;
    while (sum < target) {
      const S R = sizes_(g);
      r_.push_back(R);
      sum += volume_of(R);
    }
    const double c = std::pow(target / sum, 1.0 / D);  // exact phi
    for (auto& R : r_) R = S(R * c);
    n_ = static_cast<index_t>(r_.size());
    double m = 0, mx = 0;
    for (auto R : r_) m += R, mx = std::max<double>(mx, R);
    rmean_ = S(m / n_);
    rmax_ = S(mx);
  }

  bool compressing() const { return opt_.compress_phi > S(0) && opt_.compress_phi != opt_.target_phi; }

  void scale_radii(double k) {
    if (k == 1) return;
    for (auto& R : r_) R = S(R * k);
    rmean_ = S(rmean_ * k);
    rmax_ = S(rmax_ * k);
  }

  void place(double phi) {
    const double phi0 = D == 3 ? 0.30 : 0.45;
    s_ = S(std::min(1.0, std::pow(phi0 / phi, 1.0 / D)));
    const auto bb = dom_.bounds();
    std::mt19937_64 g(opt_.seed ^ 0x9E3779B97F4A7C15ull);
    x_.resize(D, n_);
    for (index_t i = 0; i < n_; ++i) {
      long tries = 0;
      for (;;) {
        vector p;
        for (int d = 0; d < D; ++d) p(d) = bb.lo(d) + S(uniform_open(g)) * (bb.hi(d) - bb.lo(d));
        if (dom_.contains(p, r_[i])) {
          x_.col(i) = p;
          break;
        }
        if (++tries > 1'000'000)
          fail("pack: no place found for a particle of radius ", r_[i], " in the body after 1e6 random tries ",
               "(is the body thinner than a particle?)");
      }
    }
    // renumber in cell order: neighbours near in memory
    cell_grid<Sp> g2(x_, S(4) * rmean_);
    const auto& order = g2.order();
    columns y(D, n_);
    for (index_t k = 0; k < n_; ++k) y.col(k) = x_.col(order[k]);
    x_.swap(y);
    r_ = permuted(r_, order);
    minv_.resize(r_.size());
    for (index_t i = 0; i < n_; ++i) minv_[i] = S(1) / std::max(S(1), S(std::pow(r_[i] / rmean_, S(D - 1))));
    v_ = columns::Zero(D, n_);
    f_ = columns::Zero(D, n_);
  }

  double phi_now(double phi) const { return phi * std::pow(double(s_), D); }

  // pack_progress of the stage running (fields other than the overlap and the clock set
  // by relax_all), passed on when progress_seconds have passed since the last call.
  void report_progress() {
    if (!opt_.progress) return;
    const double d_mean = 2 * double(rmean_);
    if (progress_.final_stage && !(overlap_start_ > 0))  // the first tick of the stage: its start
      overlap_start_ = std::max(tot_.max_ov / d_mean, progress_.overlap_goal);
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_call_).count() < opt_.progress_seconds) return;
    last_call_ = now;
    pack_progress& pp = progress_;
    pp.overlap = tot_.max_ov / d_mean;
    pp.iterations = iterations_;
    pp.seconds = std::chrono::duration<double>(now - t0_).count();
    double f;
    if (!pp.final_stage) {
      f = pp.phi_goal > phi_start_ ? (pp.phi - phi_start_) / (pp.phi_goal - phi_start_) : 0.0;
      f = pack_progress::growth_share * std::clamp(f, 0.0, 1.0);
    } else {
      const double span = std::log(overlap_start_ / pp.overlap_goal);
      const double got = pp.overlap > 0 ? std::log(overlap_start_ / pp.overlap) : span;
      f = span > 0 ? std::clamp(got / span, 0.0, 1.0) : 1.0;
      f = pack_progress::growth_share + (1 - pack_progress::growth_share) * f;
    }
    pp.fraction = std::max(pp.fraction, std::min(f, 0.999));  // 1 only when done
    opt_.progress(pp);
  }

  void relax_all(double phi) {
    const double d_mean = 2 * double(rmean_);
    double eps = 0.02;
    // FIRE's largest step (unit stiffness and mass). 3D, 100,000 particles: about 4,000
    // iterations at 0.35, 3,400 at 0.5, 2,900 at 0.6 and 0.7, and 18,000 at 1.0, beyond
    // the stability of the stiffest modes, where FIRE keeps restarting; 0.6 keeps a
    // margin. 2D, 20,000 discs: about 2,100 at 0.4, 1,700 at 0.6.
    dt_max_ = 0.6;
    for (;;) {
      build_list();
      ++stages_;
      const bool last = s_ == S(1);
      const double tol = last ? double(opt_.overlap_tolerance) * d_mean : 0.01 * d_mean * double(s_);
      const long before = iterations_;
      if (opt_.progress) {
        progress_.stage = stages_;
        progress_.final_stage = last;
        progress_.phi = phi_now(phi);
        progress_.phi_goal = phi;
        progress_.overlap_goal = tol / d_mean;
        if (stages_ == 1) phi_start_ = progress_.phi;
      }
      const outcome o = relax(tol, last ? opt_.max_iterations : 10000, [this] { report_progress(); });
      const long its = iterations_ - before;
      report_progress();
      if (opt_.verbose)
        std::fprintf(stderr, "beamdem::pack: stage %d phi %.5f iterations %ld max overlap %.3g d energy %.3g builds %d\n",
                     stages_, phi_now(phi), its, tot_.max_ov / d_mean, tot_.E, builds_);
      // At the target, a stalled tail is accepted once the mean overlap is within the
      // tolerance (half of it) and the largest within five times it (the acceptance is on the mean;
      // the report gives the max).
      const double mean_ov = tot_.n_ov ? tot_.sum_ov / double(tot_.n_ov) : 0.0;
      const double tol_d = double(opt_.overlap_tolerance) * d_mean;
      const bool good_enough = last && mean_ov <= 0.5 * tol_d && tot_.max_ov <= 5 * tol_d;
      if (o != outcome::converged && !good_enough) {
        const double at = phi_now(phi), ov = tot_.max_ov / d_mean;
        if (o == outcome::stalled)
          throw pack_jammed(detail::message("pack: ", compressing() ? "compress_phi = " : "target phi = ", phi, " is not reachable for this size distribution (cv = ",
                                            sizes_.cv(), ") in this body: the packing jammed at phi = ", at, " (max overlap ",
                                            ov, " mean diameters after ", iterations_,
                                            " iterations); lower ", compressing() ? "compress_phi" : "target_phi", " or widen the size distribution"),
                            at);
        throw pack_jammed(detail::message("pack: iteration budget exhausted at phi = ", at, " of target ", phi,
                                          " (max overlap ", ov, " mean diameters after ", iterations_,
                                          " iterations, max_iterations = ", opt_.max_iterations,
                                          "); the target is at or above jamming for this distribution, or raise max_iterations"),
                          at);
      }
      if (last) return;
      // Growth in phi: a fraction eps of phi (adapted to the cost of the last stage), but
      // at most half the remaining gap (or 0.004): compression slows down near the target,
      // which keeps jamming (whose fraction falls with the compression rate) away.
      eps = its < 150 ? std::min(eps * 1.5, 0.1) : its > 600 ? std::max(eps * 0.5, 0.001) : eps;
      const double now = phi_now(phi);
      const double step = std::min(eps * now, std::max(0.5 * (phi - now), 0.004));
      const double next = (phi - now - step) < 0.004 ? phi : now + step;
      s_ = next >= phi ? S(1) : S(std::pow(next / phi, 1.0 / D));
    }
  }

  void project_inside() {
    // Wall overlaps are below the tolerance; move them out entirely, with a margin of
    // 1e-6 R plus a few ulp of the body size against round-off, so that every particle
    // lies in the body.
    const auto bb = dom_.bounds();
    const S size = std::max(bb.lo.cwiseAbs().maxCoeff(), bb.hi.cwiseAbs().maxCoeff());
    const S ulp = S(16) * std::numeric_limits<S>::epsilon() * size;
    for (int round = 0; round < 50; ++round) {
      bool all_in = true;
      for (index_t i = 0; i < n_; ++i) {
        const S R = r_[i] + S(1e-6) * r_[i] + ulp;  // accepted clearance
        dom_.walls(x_.col(i), R, [&](const wall_point<Sp>& w) {
          x_.col(i) += (R + S(1e-6) * r_[i] + ulp - w.distance) * w.normal;  // aim above it
          all_in = false;
        });
      }
      if (all_in) return;
    }
    fail("pack: could not move every particle fully inside the body (a corner sharper than a particle?)");
  }

  void final_overlaps(pack_report<S>& rep) {
    build_list();
    forces();
    const double d_mean = 2 * double(rmean_);
    rep.contacts = static_cast<index_t>(tot_.n_ov);
    rep.mean_overlap = tot_.n_ov ? S(tot_.sum_ov / double(tot_.n_ov) / d_mean) : S(0);
    double mx = 0;  // pairs only (wall overlaps are removed by project_inside)
    for (index_t i = 0; i < n_; ++i)
      for (std::int64_t k = start_[i]; k < start_[i + 1]; ++k) {
        const index_t j = nb_[static_cast<std::size_t>(k)];
        const double c = double(r_[i]) + double(r_[j]);
        mx = std::max(mx, c - double((x_.col(i) - x_.col(j)).norm()));
      }
    rep.max_overlap = S(mx / d_mean);
  }

  const radius_distribution<S>& sizes_;
  int stages_ = 0;
  std::chrono::steady_clock::time_point t0_, last_call_;
  pack_progress progress_;
  double phi_start_ = 0, overlap_start_ = 0;
};

}  // namespace detail

/// Packs the body `domain` with spheres (discs) of the size distribution to
/// options.target_phi. The particle count follows from the body volume, the fraction
/// and the mean particle volume. Throws beamdem::error for an unreachable fraction.
template <Domain Dom>
particles<typename Dom::space_type> pack(const Dom& domain, const radius_distribution<typename Dom::space_type::scalar>& sizes,
                                         const pack_options<typename Dom::space_type::scalar>& options = {},
                                         pack_report<typename Dom::space_type::scalar>* report = nullptr) {
  return detail::packer<Dom>(domain, sizes, options).run(report);
}

}  // namespace beamdem
