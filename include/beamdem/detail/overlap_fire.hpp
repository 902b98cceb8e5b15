// beamdem/detail/overlap_fire.hpp: the overlap-energy minimisation at the heart of pack()
// (packing/pack.hpp; docs/packing.md, "Algorithm"). Internal: included by pack.hpp only.
//
// State: N spheres (discs) of radii r scaled by the stage factor s, at positions x. The
// energy U = sum_pairs d^2 / 2 + sum_walls d^2 / 2 (d = overlap of the stage radii s r)
// is minimised with FIRE (Bitzek et al. 2006; the FIRE 2.0 half-step back on an uphill
// step) over a Verlet neighbour list built with the cell grid and rebuilt when some
// particle has moved half the skin. Unit stiffness; the mass of a particle grows as
// (r / r_mean)^(D-1) above the mean radius, which evens out the stiffest modes.
//
// Determinism: forces are gathered per particle from a full list (each particle writes
// only its own force) and sums are reduced over fixed blocks of particles in block order,
// so the result is bit-identical for any number of threads.
#pragma once

#include <beamdem/core/cell_grid.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/packing/domain.hpp>
#include <beamdem/packing/pack_options.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace beamdem::detail {

template <Domain Dom>
class overlap_fire {
public:
  using Sp = typename Dom::space_type;
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using columns = Eigen::Matrix<S, Sp::dim, Eigen::Dynamic>;
  static constexpr int D = Sp::dim;
  static constexpr index_t block = 1024;  // reduction blocks: fixed, so sums do not depend on threads

  overlap_fire(const Dom& dom, const pack_options<S>& opt) : dom_(dom), opt_(opt) {}

protected:
  struct partial {
    double P = 0, FF = 0, VV = 0, E = 0, sum_ov = 0, max_ov = 0, max_disp2 = 0;
    std::int64_t n_ov = 0;
  };

  index_t blocks() const { return (n_ + block - 1) / block; }

  void build_list() {
    ++builds_;
    skin_ = S(0.4) * s_ * rmean_;
    sr_.resize(r_.size());
    for (index_t i = 0; i < n_; ++i) sr_[i] = s_ * r_[i];
    // cells of the largest cutoff: half-size cells visit less volume but in more, shorter
    // runs, and made the build slower
    grid_.build(x_, S(2) * s_ * rmax_ + skin_);
    const index_t nb = blocks();
    local_.resize(static_cast<std::size_t>(nb));
    count_.resize(static_cast<std::size_t>(n_));
    near_.resize(static_cast<std::size_t>(n_));
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) if (n_ >= 50000)  // small runs: threads cost more than they save
#endif
    for (index_t b = 0; b < nb; ++b) {
      auto& out = local_[static_cast<std::size_t>(b)];
      out.clear();
      for (index_t i = b * block; i < std::min(n_, (b + 1) * block); ++i) {
        const std::size_t before = out.size();
        const vector xi = x_.col(i);
        const S ri = sr_[i];
        grid_.for_each_run(xi, ri + s_ * rmax_ + skin_, [&](index_t k0, index_t k1) {
          // Every candidate is written and kept only if in reach: no branch per candidate
          // (a few in ten are kept, unpredictably).
          std::size_t m = out.size();
          out.resize(m + static_cast<std::size_t>(k1 - k0));
          for (index_t k = k0; k < k1; ++k) {
            const index_t j = grid_.slot_point(k);
            const S c = ri + sr_[j] + skin_;
            out[m] = j;
            m += (j != i) & ((grid_.slot_position(k) - xi).squaredNorm() < c * c);
          }
          out.resize(m);
        });
        count_[i] = static_cast<index_t>(out.size() - before);
        near_[i] = dom_.distance(xi) < ri + skin_;
      }
    }
    start_.resize(static_cast<std::size_t>(n_) + 1);
    start_[0] = 0;
    for (index_t i = 0; i < n_; ++i) start_[i + 1] = start_[i] + count_[i];
    nb_.resize(static_cast<std::size_t>(start_[n_]));
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) if (n_ >= 50000)  // small runs: threads cost more than they save
#endif
    for (index_t b = 0; b < nb; ++b) {
      const auto& in = local_[static_cast<std::size_t>(b)];
      std::copy(in.begin(), in.end(), nb_.begin() + start_[b * block]);
    }
    xref_ = x_;
    if (opt_.verbose && std::getenv("BEAMDEM_PACK_TRACE")) std::fprintf(stderr, "  list: %.1f neighbours per particle\n", double(nb_.size()) / n_);
  }

  // Overlap sums of one particle's list entries, accumulated in `e` (sum ov^2), `so` (sum ov),
  // `mo` (max ov), `no` (count ov > 0); returns the pair force on i. The loop has no
  // data-dependent branch: about half the entries overlap, in no predictable pattern, so a
  // test per entry would cost a mispredicted branch every other entry, more than the sqrt
  // and the division done for every entry (an entry with ov = 0 adds exactly zero).
  // ov = (t + |t|) / 2 is max(t, 0) exactly, without a branch.
  vector pair_force(index_t i, double& e, double& so, double& mo, std::int64_t& no) const {
    const vector xi = x_.col(i);
    const S ri = sr_[i], dmin = S(1e-9) * rmean_;  // ov / dist stays finite; d = 0 at dist = 0
    vector fi = vector::Zero();
    bool coincident = false;
    for (std::int64_t k = start_[i]; k < start_[i + 1]; ++k) {
      const index_t j = nb_[static_cast<std::size_t>(k)];
      const vector d = xi - x_.col(j);
      const S dist = std::sqrt(d.squaredNorm());
      const S t = ri + sr_[j] - dist;
      const S ov = S(0.5) * (t + std::abs(t));
      fi += (ov / std::max(dist, dmin)) * d;
      coincident |= dist == S(0);
      e += double(ov) * double(ov);
      so += double(ov);
      mo = std::max(mo, double(ov));
      no += t > S(0);
    }
    if (coincident) [[unlikely]]  // coincident centres: pushed apart along x
      for (std::int64_t k = start_[i]; k < start_[i + 1]; ++k) {
        const index_t j = nb_[static_cast<std::size_t>(k)];
        if ((xi - x_.col(j)).squaredNorm() == S(0)) fi(0) += (i < j ? -1 : 1) * (ri + sr_[j]);
      }
    return fi;
  }

  // Forces and the block sums of one FIRE iteration. The list is symmetric and
  // ov(i, j) == ov(j, i) bit for bit, so the pair sums are the sums over entries halved.
  void forces() {
    const index_t nb = blocks();
    parts_.assign(static_cast<std::size_t>(nb), partial{});
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) if (n_ >= 50000)  // small runs: threads cost more than they save
#endif
    for (index_t b = 0; b < nb; ++b) {
      partial q;
      double e = 0, so = 0, mo = 0;
      std::int64_t no = 0;
      for (index_t i = b * block; i < std::min(n_, (b + 1) * block); ++i) {
        vector fi = pair_force(i, e, so, mo, no);
        const vector xi = x_.col(i);
        const S ri = sr_[i];
        if (near_[i])
          dom_.walls(xi, ri, [&](const wall_point<Sp>& w) {  // every surface: corners push twice
            const S ov = ri - w.distance;
            fi += ov * w.normal;
            q.E += 0.5 * double(ov) * double(ov);
            q.max_ov = std::max(q.max_ov, double(ov));
          });
        f_.col(i) = fi;
        q.P += double(fi.dot(v_.col(i)));
        q.FF += double(fi.squaredNorm());
        q.VV += double(v_.col(i).squaredNorm());
      }
      q.E += 0.25 * e;  // each pair twice, energy d^2 / 2
      q.sum_ov = 0.5 * so;
      q.max_ov = std::max(q.max_ov, mo);
      q.n_ov = no;  // entries: halved after the block sum (a pair can span two blocks)
      parts_[static_cast<std::size_t>(b)] = q;
    }
    tot_ = partial{};
    for (const auto& q : parts_) {  // block order: deterministic
      tot_.P += q.P, tot_.FF += q.FF, tot_.VV += q.VV, tot_.E += q.E, tot_.sum_ov += q.sum_ov;
      tot_.max_ov = std::max(tot_.max_ov, q.max_ov);
      tot_.n_ov += q.n_ov;
    }
    tot_.n_ov /= 2;
  }

  // One FIRE move: mixing, kick, drift. Returns the largest squared displacement since
  // the last neighbour build.
  double move(bool uphill) {
    const S cv = S(1 - alpha_);
    const S cf = (!uphill && tot_.FF > 0) ? S(alpha_ * std::sqrt(tot_.VV / tot_.FF)) : S(0);
    const S dt = S(dt_);
    const index_t nb = blocks();
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) if (n_ >= 50000)  // small runs: threads cost more than they save
#endif
    for (index_t b = 0; b < nb; ++b) {
      double m2 = 0;
      for (index_t i = b * block; i < std::min(n_, (b + 1) * block); ++i) {
        vector vi = v_.col(i);
        if (uphill) {
          x_.col(i) -= S(0.5) * dt_prev_ * vi;  // FIRE 2.0: step back half a step, stop
          vi.setZero();
        } else {
          vi = cv * vi + cf * f_.col(i);
        }
        vi += (dt * minv_[i]) * f_.col(i);
        v_.col(i) = vi;
        x_.col(i) += dt * vi;
        m2 = std::max(m2, double((x_.col(i) - xref_.col(i)).squaredNorm()));
      }
      parts_[static_cast<std::size_t>(b)].max_disp2 = m2;
    }
    double m2 = 0;
    for (const auto& q : parts_) m2 = std::max(m2, q.max_disp2);
    return m2;
  }

  enum class outcome { converged, stalled, budget };

  // FIRE down to max overlap <= tol (m); tick() is called every 16 iterations, with the
  // sums of the current forces in tot_ (pack()'s progress; an empty tick costs nothing).
  outcome relax(double tol, long budget) {
    return relax(tol, budget, [] {});
  }
  template <class Tick>
  outcome relax(double tol, long budget, Tick&& tick) {
    alpha_ = 0.1;
    dt_ = 0.1;
    dt_prev_ = S(dt_);
    v_.setZero();
    int npos = 0;
    const int window = 100;
    double e_window = -1;
    int slow = 0;
    for (long it = 0;; ++it) {
      forces();
      if (tot_.max_ov <= tol) return outcome::converged;
      if (it >= budget || iterations_ >= opt_.max_iterations) return outcome::budget;
      if (it % 16 == 0) tick();
      if (it % window == 0) {
        // jammed: the energy has a positive minimum; unjammed systems keep losing energy
        slow = (e_window > 0 && tot_.E > 0.98 * e_window) ? slow + 1 : 0;
        if (slow >= 10) return outcome::stalled;  // < 2 % per 100 iterations, 1000 times over
        e_window = tot_.E;
        if (opt_.verbose && it > 0 && std::getenv("BEAMDEM_PACK_TRACE"))
          std::fprintf(stderr, "  it %ld E %.4g max_ov %.4g mean_ov %.4g contacts %lld dt %.3g\n", it, tot_.E, tot_.max_ov, tot_.sum_ov / std::max<double>(1, double(tot_.n_ov)), (long long)tot_.n_ov, dt_);
      }
      ++iterations_;
      const bool uphill = tot_.P < 0;
      dt_prev_ = S(dt_);
      if (!uphill) {
        if (++npos > 5) {
          dt_ = std::min(dt_ * 1.1, dt_max_);
          alpha_ *= 0.99;
        }
      } else {
        npos = 0;
        dt_ = std::max(dt_ * 0.5, 0.02);
        alpha_ = 0.1;
      }
      const double m2 = move(uphill);
      if (m2 > 0.25 * double(skin_) * double(skin_)) build_list();
    }
  }
  const Dom& dom_;
  const pack_options<S>& opt_;
  index_t n_ = 0;
  std::vector<S> r_, minv_, sr_;  // sr_ = s r: radii of the current stage
  columns x_, v_, f_, xref_;
  S s_ = 1, skin_ = 0, rmean_ = 0, rmax_ = 0;
  cell_grid<Sp> grid_;
  std::vector<std::vector<index_t>> local_;
  std::vector<index_t> count_, nb_;
  std::vector<std::int64_t> start_;
  std::vector<std::uint8_t> near_;
  std::vector<partial> parts_;
  partial tot_;
  double alpha_ = 0.1, dt_ = 0.1, dt_max_ = 0.6;
  S dt_prev_ = S(0.1);
  long iterations_ = 0;
  int builds_ = 0;
};

}  // namespace beamdem::detail
