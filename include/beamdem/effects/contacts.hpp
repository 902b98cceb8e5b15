// beamdem/effects/contacts.hpp: contacts<Sp>, frictional contacts between touching
// particles that no intact bond joins (the fragments after fracture). docs/contacts.md
// states the law in the same symbols, the choices and the tests.
//
// The law of one touching pair (normal spring and dashpot without tension, incremental
// tangential spring with a Coulomb cap, loads at the overlap centre) is laws/contact.hpp;
// this file finds the pairs, keeps their histories and hands broken bonds over to them.
// `dissipated` accumulates the law's slip and dashpot work over all pairs.
//
// Neighbours: a Verlet list of the pairs with |d| <= R_i + R_j + skin, built with
// core/cell_grid and rebuilt when a particle has moved more than skin / 2 since the last
// build (so no pair outside the list can touch). Pairs are kept sorted by (i, j); the
// contact history survives rebuilds by a merge on (i, j).
//
// Determinism: one loop over pairs writes each pair's loads (no scattering), one loop over
// particles gathers them in pair order through a CSR adjacency, sums are chunk-ordered:
// results are bit-identical for any number of OpenMP threads.
//
// Bonds: if the scene names effects with a bond list `b` (bond_forces), a pair joined by
// an unbroken bond of any of them gets no contact force; once the bond breaks the pair
// is a contact whose touch distance is min(R_i + R_j, L0), L0 the bond's rest length
// (if its law state has one): delta = min(R_i + R_j, L0) - |d|. The broken beam's faces
// are stress-free where the beam was, so a packing overlap does not turn into a spurious
// push; a beam that breaks while compressed hands its compression over to the contact,
// and the contact's elastic energy at that moment is added to `inherited_energy` (the
// part of the beam's energy that the break did not release). List contacts after
// bond_forces in the scene, so a bond that breaks in an evaluation hands over to the
// contact in that same evaluation.
#pragma once

#include <beamdem/core/bonds.hpp>
#include <beamdem/core/cell_grid.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/core/particles.hpp>
#include <beamdem/core/space.hpp>
#include <beamdem/detail/parallel.hpp>
#include <beamdem/laws/contact.hpp>

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

namespace beamdem {

namespace detail {

/// An effect that owns a bond list `b` whose bonds have ends and a broken flag
/// (bond_forces<Law>). Its unbroken bonds switch contacts off between their ends.
template <class E>
concept bond_list_effect = requires(const E& e, std::size_t k) {
  { e.b.ends[k][0] } -> std::convertible_to<index_t>;
  { e.b.ends[k][1] } -> std::convertible_to<index_t>;
  { e.b.state[k].broken } -> std::convertible_to<bool>;
  { e.b.ends.size() } -> std::convertible_to<std::size_t>;
};

}  // namespace detail

template <Space Sp>
struct contacts {
  using space_type = Sp;
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;
  using angular = typename Sp::angular;
  static constexpr int D = Sp::dim;

  /// Slip work of friction plus dashpot work, accumulated over all evaluations (J).
  S dissipated = S(0);
  /// Elastic energy of the contacts at the evaluation their bond broke, summed (J): the
  /// energy a compressed beam hands over to its contact instead of releasing it.
  S inherited_energy = S(0);

  explicit contacts(const contact_parameters<S>& prm) : prm_(prm) {
    require_positive("contacts: normal stiffness k_n (N/m)", prm.k_n);
    if (!std::isfinite(prm.kt_ratio) || !(prm.kt_ratio >= S(0)))
      detail::fail("contacts: stiffness ratio kt_ratio = k_t / k_n = ", prm.kt_ratio, " must be finite and >= 0");
    if (!std::isfinite(prm.mu) || !(prm.mu >= S(0)))
      detail::fail("contacts: friction coefficient mu = ", prm.mu, " must be finite and >= 0");
    require_in_half_open("contacts: normal damping ratio zeta_n", prm.zeta_n, S(0), S(1));
    if (!std::isfinite(prm.skin) || !(prm.skin >= S(0)))
      detail::fail("contacts: Verlet skin (m) = ", prm.skin, " must be finite and >= 0");
    if (prm.max_contacts < 0)
      detail::fail("contacts: max_contacts = ", prm.max_contacts, " must be >= 0 (0: 6 in 2D, 12 in 3D)");
    if (prm_.max_contacts == 0) prm_.max_contacts = D == 2 ? 6 : 12;
    k_t_ = prm_.kt_ratio * prm_.k_n;
  }

  const contact_parameters<S>& parameters() const { return prm_; }
  S k_n() const { return prm_.k_n; }
  S k_t() const { return k_t_; }

  /// Restitution coefficient of a head-on pair collision at damping ratio zeta (no
  /// tension: the contact ends when f_n returns to 0, before the overlap does):
  ///   e = exp(-zeta (pi - 2 asin zeta) / sqrt(1 - zeta^2))   (docs/contacts.md).
  static S restitution(S zeta) {
    require_in_half_open("contacts: normal damping ratio zeta_n", zeta, S(0), S(1));
    return std::exp(-zeta * (std::numbers::pi_v<S> - S(2) * std::asin(zeta)) / std::sqrt(S(1) - zeta * zeta));
  }
  /// The damping ratio giving restitution coefficient e, e in (exp(-2), 1] (bisection
  /// on restitution(), which decreases monotonically from 1 to exp(-2) on [0, 1)).
  static S zeta_for_restitution(S e) {
    const S e_min = std::exp(S(-2));
    if (!(e > e_min && e <= S(1)))
      detail::fail("contacts: restitution coefficient e = ", e, " must lie in (exp(-2) = ", e_min,
                   ", 1] (the least a no-tension linear dashpot reaches as zeta_n -> 1)");
    double lo = 0, hi = 1;
    for (int it = 0; it < 60; ++it) {
      const double mid = (lo + hi) / 2;
      const double em = std::exp(-mid * (std::numbers::pi - 2 * std::asin(mid)) / std::sqrt(1 - mid * mid));
      (em > double(e) ? lo : hi) = mid;
    }
    return S(std::min(lo, std::nextafter(1.0, 0.0)));
  }

  // ------------------------------------------------------------------ scene hooks

  /// The pair list is (re)built at the next evaluation (after the bond effects prepared).
  template <class Scene>
  void prepare(Scene&) {
    stale_ = true;
  }

  template <class Scene>
  void accumulate(Scene& s) {
    auto& p = s.p;
    const index_t n = p.size();
    if (n != n_) reset(p);
    if (n == 0) return;
    if (stale_ || bonds_changed(s) || moved_beyond_skin(p)) build(s);
    refresh_bond_flags(s);
    increments(p);
    compute_pair_loads(p);
    dissipated += detail::ordered_sum<S>(static_cast<std::int64_t>(pairs_.size()), S(0),
                                         [&](std::int64_t k) { return diss_[static_cast<std::size_t>(k)]; });
    if (!links_.empty())
      inherited_energy += detail::ordered_sum<S>(static_cast<std::int64_t>(pairs_.size()), S(0),
                                                 [&](std::int64_t k) { return born_[static_cast<std::size_t>(k)]; });
    x_ref_ = p.x;
    q_ref_ = p.q;
    gather(p);
  }

  /// Elastic energy of the contacts at the last evaluation (J):
  /// sum k_n delta^2 / 2 + k_t |xi|^2 / 2.
  template <class Scene>
  S energy(const Scene&) const {
    return detail::ordered_sum<S>(static_cast<std::int64_t>(pairs_.size()), S(0), [&](std::int64_t k) {
      const history& h = hist_[static_cast<std::size_t>(k)];
      return h.touching ? S(0.5) * (prm_.k_n * h.overlap * h.overlap + k_t_ * h.xi.squaredNorm()) : S(0);
    });
  }

  /// Stable step bound, independent of the current contacts (they come and go):
  ///   Omega^2 = 2 z max_i max(k_n / m_i, k_t (1/m_i + R_i^2 / I_i))
  ///   Gamma   = 2 z zeta_n sqrt(2 k_n / m_min)
  ///   dt      = 2 / (sqrt(Omega^2 + Gamma^2 / 4) + Gamma / 2)
  /// over the free particles, z = max_contacts (docs/contacts.md, "Time step").
  template <class Scene>
  S stable_dt(const Scene& s) const {
    const auto& p = s.p;
    const S z = S(prm_.max_contacts);
    const S g = detail::parallel_max<S>(p.size(), S(0), [&](std::int64_t i) {
      if (!(p.inv_mass(i) > S(0))) return S(0);
      const S m = p.mass(i), R = p.radius(i);
      return std::max(prm_.k_n / m, k_t_ * (S(1) / m + R * R / p.inertia(i)));
    });
    const S inv_m = detail::parallel_max<S>(p.size(), S(0), [&](std::int64_t i) {
      return p.inv_mass(i) > S(0) ? S(1) / p.mass(i) : S(0);
    });
    if (!(g > S(0))) return std::numeric_limits<S>::infinity();
    const S W2 = S(2) * z * g;
    const S G = S(2) * z * prm_.zeta_n * std::sqrt(S(2) * prm_.k_n * inv_m);
    return S(2) / (std::sqrt(W2 + G * G / S(4)) + G / S(2));
  }

  // ------------------------------------------------------------------ results

  /// One touching pair at the last evaluation.
  struct contact_info {
    index_t i, j;        ///< i < j
    S overlap;         ///< delta (m), from min(R_i + R_j, L0) for a formerly bonded pair
    vector force;      ///< F on j (N); -F on i
    vector point;      ///< contact point, the overlap centre (m)
    bool sliding;      ///< |f_t| reached mu f_n
  };
  /// Calls f(contact_info) for every touching pair, in (i, j) order.
  template <class Scene, class F>
  void for_each_contact(const Scene& s, F&& f) const {
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
      const history& h = hist_[k];
      if (!h.touching) continue;
      const index_t i = pairs_[k][0], j = pairs_[k][1];
      vector d = s.p.x.col(j) - s.p.x.col(i);
      const S L = d.norm();
      d /= L;
      const S dg = s.p.radius(i) + s.p.radius(j) - L;  // geometric overlap: the point is its centre
      f(contact_info{i, j, h.overlap, load_[k].f, vector(s.p.x.col(i) + (s.p.radius(i) - dg / S(2)) * d),
                     h.sliding != 0});
    }
  }
  /// Number of touching (force-carrying) pairs at the last evaluation.
  index_t contact_count() const {
    return detail::ordered_sum<index_t>(static_cast<std::int64_t>(pairs_.size()), index_t(0),
                                      [&](std::int64_t k) { return index_t(hist_[static_cast<std::size_t>(k)].touching); });
  }
  /// Candidate pairs in the Verlet list.
  index_t pair_count() const { return static_cast<index_t>(pairs_.size()); }
  /// Verlet list builds so far.
  std::int64_t builds() const { return builds_; }
  /// Skin in use (m); 0 before the first build when chosen automatically.
  S skin() const { return skin_; }

private:
  using history = contact_history<Sp>;
  struct bond_link {
    index_t pair;
    index_t bond;
    int effect;  ///< ordinal among the scene's bond-list effects
  };

  void reset(const particles<Sp>& p) {
    n_ = p.size();
    pairs_.clear();
    hist_.clear();
    load_.clear();
    x_ref_ = p.x;
    q_ref_ = p.q;
    stale_ = true;
  }

  template <class Scene>
  bool bonds_changed(const Scene& s) const {
    bool changed = false;
    std::size_t o = 0;
    s.for_each([&](const auto& e) {
      if constexpr (detail::bond_list_effect<std::decay_t<decltype(e)>>) {
        changed = changed || o >= bond_sizes_.size() || bond_sizes_[o] != e.b.ends.size();
        ++o;
      }
    });
    return changed || o != bond_sizes_.size();
  }

  bool moved_beyond_skin(const particles<Sp>& p) const {
    const S lim = skin_ / S(2);
    const S worst = detail::parallel_max<S>(p.size(), S(0), [&](std::int64_t i) {
      return (p.x.col(i) - x_build_.col(i)).squaredNorm();
    });
    return !(worst <= lim * lim);  // NaN positions rebuild (and fail in the grid)
  }

  /// Verlet list: every pair i < j with |x_j - x_i| <= R_i + R_j + skin, sorted by (i, j),
  /// the touching histories carried over, the bond links and the CSR adjacency.
  template <class Scene>
  void build(Scene& s) {
    const auto& p = s.p;
    const index_t n = p.size();
    if (!(skin_ > S(0))) {
      for (index_t i = 0; i < n; ++i) require_positive("contacts: particle radius R (m)", p.radius(i));
      skin_ = prm_.skin > S(0) ? prm_.skin : S(0.1) * S(p.radius.mean());
    }
    const S R_max = p.radius.maxCoeff();
    grid_.build(p.x, S(2) * R_max + skin_);
    std::vector<index_t> count(static_cast<std::size_t>(n) + 1, 0);
    auto visit = [&](index_t i, auto&& out) {
      const S Ri = p.radius(i);
      grid_.for_each_within(p.x.col(i), Ri + R_max + skin_, [&](index_t j, S r2) {
        if (j <= i) return;
        const S reach = Ri + p.radius(j) + skin_;
        if (r2 <= reach * reach) out(j);
      });
    };
    detail::parallel_for(n, [&](std::int64_t i) {
      index_t c = 0;
      visit(index_t(i), [&](index_t) { ++c; });
      count[static_cast<std::size_t>(i) + 1] = c;
    });
    for (std::size_t k = 1; k < count.size(); ++k) count[k] += count[k - 1];
    std::vector<bond_pair> pairs(static_cast<std::size_t>(count.back()));
    detail::parallel_for(n, [&](std::int64_t i) {
      index_t at = count[static_cast<std::size_t>(i)];
      visit(index_t(i), [&](index_t j) { pairs[static_cast<std::size_t>(at++)] = {index_t(i), j}; });
      std::sort(pairs.begin() + count[static_cast<std::size_t>(i)], pairs.begin() + at);
    });

    // carry the histories of the touching pairs (both lists sorted by (i, j))
    std::vector<history> hist(pairs.size());
    for (std::size_t a = 0, b = 0; a < pairs_.size() && b < pairs.size();) {
      if (pairs_[a] < pairs[b]) {
        ++a;
      } else if (pairs[b] < pairs_[a]) {
        ++b;
      } else {
        hist[b] = hist_[a];
        ++a;
        ++b;
      }
    }
    pairs_ = std::move(pairs);
    hist_ = std::move(hist);
    pair_start_ = std::move(count);
    load_.assign(pairs_.size(), bond_load<Sp>{});
    diss_.assign(pairs_.size(), S(0));

    // bonds between listed pairs (pairs farther apart cannot touch before the next build)
    links_.clear();
    bond_sizes_.clear();
    int ordinal = 0;
    s.for_each([&](const auto& e) {
      if constexpr (detail::bond_list_effect<std::decay_t<decltype(e)>>) {
        const auto& ends = e.b.ends;
        for (std::size_t k = 0; k < ends.size(); ++k) {
          const index_t a = std::min<index_t>(ends[k][0], ends[k][1]), b = std::max<index_t>(ends[k][0], ends[k][1]);
          if (a < 0 || b >= n) continue;
          const auto first = pairs_.begin() + pair_start_[static_cast<std::size_t>(a)];
          const auto last = pairs_.begin() + pair_start_[static_cast<std::size_t>(a) + 1];
          const auto it = std::lower_bound(first, last, bond_pair{a, b});
          if (it != last && (*it)[1] == b)
            links_.push_back({static_cast<index_t>(it - pairs_.begin()), static_cast<index_t>(k), ordinal});
        }
        bond_sizes_.push_back(ends.size());
        ++ordinal;
      }
    });
    std::stable_sort(links_.begin(), links_.end(), [](const bond_link& l, const bond_link& r) { return l.pair < r.pair; });
    link_start_.assign(pairs_.size() + 1, 0);
    for (const auto& l : links_) ++link_start_[static_cast<std::size_t>(l.pair) + 1];
    for (std::size_t k = 1; k < link_start_.size(); ++k) link_start_[k] += link_start_[k - 1];
    intact_.assign(links_.size(), 1);
    bonded_.assign(pairs_.size(), 0);
    born_.assign(pairs_.size(), S(0));
    // touch distance of a formerly bonded pair: the smallest rest length of its bonds
    touch_.assign(links_.empty() ? 0 : pairs_.size(), std::numeric_limits<S>::infinity());
    if (!links_.empty()) {
      int o = 0;
      s.for_each([&](const auto& e) {
        if constexpr (detail::bond_list_effect<std::decay_t<decltype(e)>>) {
          if constexpr (requires { S(e.b.state[0].L0); }) {
            for (const auto& l : links_)
              if (l.effect == o) {
                S& t = touch_[static_cast<std::size_t>(l.pair)];
                t = std::min(t, S(e.b.state[static_cast<std::size_t>(l.bond)].L0));
              }
          }
          ++o;
        }
      });
    }

    // particle -> (pair, side) adjacency, entries in increasing pair order
    offset_.assign(static_cast<std::size_t>(n) + 1, 0);
    for (const auto& e : pairs_) {
      ++offset_[static_cast<std::size_t>(e[0]) + 1];
      ++offset_[static_cast<std::size_t>(e[1]) + 1];
    }
    for (std::size_t k = 1; k < offset_.size(); ++k) offset_[k] += offset_[k - 1];
    entry_.resize(2 * pairs_.size());
    std::vector<index_t> fill(offset_.begin(), offset_.end() - 1);
    for (std::size_t k = 0; k < pairs_.size(); ++k)
      for (int side = 0; side < 2; ++side)
        entry_[static_cast<std::size_t>(fill[static_cast<std::size_t>(pairs_[k][side])]++)] =
            static_cast<index_t>(2 * k + side);

    x_build_ = p.x;
    stale_ = false;
    ++builds_;
  }

  /// bonded_[pair] = 1 if an unbroken bond joins the pair now.
  template <class Scene>
  void refresh_bond_flags(const Scene& s) {
    if (links_.empty()) return;
    int ordinal = 0;
    s.for_each([&](const auto& e) {
      if constexpr (detail::bond_list_effect<std::decay_t<decltype(e)>>) {
        detail::parallel_for(static_cast<std::int64_t>(links_.size()), [&](std::int64_t l) {
          const bond_link& lk = links_[static_cast<std::size_t>(l)];
          if (lk.effect == ordinal) intact_[static_cast<std::size_t>(l)] = !e.b.state[static_cast<std::size_t>(lk.bond)].broken;
        });
        ++ordinal;
      }
    });
    detail::parallel_for(static_cast<std::int64_t>(pairs_.size()), [&](std::int64_t k) {
      std::uint8_t any = 0;
      for (index_t l = link_start_[static_cast<std::size_t>(k)]; l < link_start_[static_cast<std::size_t>(k) + 1]; ++l)
        any |= intact_[static_cast<std::size_t>(l)];
      bonded_[static_cast<std::size_t>(k)] = any;
    });
  }

  /// Displacement and rotation vector of every particle since the last evaluation.
  void increments(const particles<Sp>& p) {
    dx_.resize(D, p.size());
    dth_.resize(Sp::angular_dim, p.size());
    detail::parallel_for(p.size(), [&](std::int64_t i) {
      dx_.col(i) = p.x.col(i) - x_ref_.col(i);
      if constexpr (D == 2) {
        constexpr S pi = std::numbers::pi_v<S>;
        S a = p.q(0, i) - q_ref_(0, i);  // both wrapped: a in (-2 pi, 2 pi)
        if (a > pi) a -= S(2) * pi;
        if (a <= -pi) a += S(2) * pi;
        dth_(0, i) = a;
      } else {
        using quat = Eigen::Quaternion<S>;
        const quat qn(p.q(3, i), p.q(0, i), p.q(1, i), p.q(2, i));
        const quat qo(q_ref_(3, i), q_ref_(0, i), q_ref_(1, i), q_ref_(2, i));
        quat dq = qn * qo.conjugate();  // world-frame increment: qn = dq qo
        if (dq.w() < S(0)) dq.coeffs() = -dq.coeffs();
        // rotation vector 2 asin(|v|) v / |v| (w >= 0); the series of asin(s)/s for the small
        // turns of one step (relative error < 1e-15 for s^2 < 2.5e-3) spares the atan2
        const vector v = dq.vec();
        const S s2 = v.squaredNorm();
        S ratio;
        if (s2 < S(2.5e-3)) {
          ratio = S(1) + s2 * (S(1) / S(6) + s2 * (S(3) / S(40) + s2 * (S(5) / S(112) + s2 * (S(35) / S(1152)))));
        } else {
          const S sn = std::sqrt(s2);
          ratio = std::atan2(sn, dq.w()) / sn;
        }
        dth_.col(i) = S(2) * ratio * v;
      }
    });
  }

  /// Loop 1: loads of every listed pair (no scattering); diss_[k] is the work dissipated
  /// in pair k since the last evaluation.
  void compute_pair_loads(const particles<Sp>& p) {
    const S k_n = prm_.k_n, k_t = k_t_;
    detail::parallel_for(static_cast<std::int64_t>(pairs_.size()), [&](std::int64_t kk) {
      const std::size_t k = static_cast<std::size_t>(kk);
      history& h = hist_[k];
      bond_load<Sp>& out = load_[k];
      S& diss = diss_[k];
      diss = S(0);
      const index_t i = pairs_[k][0], j = pairs_[k][1];
      const vector d = p.x.col(j) - p.x.col(i);
      const S Rsum = p.radius(i) + p.radius(j);
      const S Rc = touch_.empty() ? Rsum : std::min(Rsum, touch_[k]);  // touch distance
      const S L2 = d.squaredNorm();
      const bool birth = !links_.empty() && !bonded_[k] && h.was_bonded;  // the bond broke since the last evaluation
      if (!links_.empty()) born_[k] = S(0);
      if (bonded_[k] || !(L2 < Rc * Rc) || !(L2 > S(0))) {  // apart, bonded, or coincident centres
        h = history{};
        h.was_bonded = links_.empty() ? 0 : bonded_[k];
        out = bond_load<Sp>{};
        return;
      }
      const contact_pair<Sp> c{d, p.radius(i), p.radius(j), Rc, p.inv_mass(i), p.inv_mass(j), p.mass(i), p.mass(j),
                               p.v.col(i), p.v.col(j), dx_.col(i), dx_.col(j), dth_.col(i), dth_.col(j)};
      diss = contact_law(prm_, k_t, c, h, out);
      if (birth) born_[k] = S(0.5) * (k_n * h.overlap * h.overlap + k_t * h.xi.squaredNorm());
    });
  }

  /// Loop 2: every particle adds its pairs' loads, in pair order.
  void gather(particles<Sp>& p) const { gather_pair_loads(p, offset_, entry_, load_); }

  contact_parameters<S> prm_;
  S k_t_ = S(0);
  S skin_ = S(0);
  index_t n_ = -1;
  bool stale_ = true;
  std::int64_t builds_ = 0;

  cell_grid<Sp> grid_;
  std::vector<bond_pair> pairs_;      ///< (i, j), i < j, sorted
  std::vector<index_t> pair_start_;     ///< pairs of first end i: [pair_start_[i], pair_start_[i+1])
  std::vector<history> hist_;
  std::vector<bond_load<Sp>> load_;   ///< loads of the last evaluation (force on j, moments)
  std::vector<S> diss_;               ///< work dissipated per pair in the last evaluation (J)
  std::vector<index_t> offset_, entry_; ///< CSR particle -> 2 * pair + side

  std::vector<bond_link> links_;      ///< bonds joining listed pairs, sorted by pair
  std::vector<index_t> link_start_;
  std::vector<std::uint8_t> intact_;  ///< per link: the bond is unbroken
  std::vector<std::uint8_t> bonded_;  ///< per pair: some unbroken bond joins it
  std::vector<S> touch_;              ///< per pair: smallest rest length of its bonds (inf: none); empty without links
  std::vector<S> born_;               ///< per pair: elastic energy at the evaluation its bond broke (J)
  std::vector<std::size_t> bond_sizes_;

  typename particles<Sp>::template columns<D> x_ref_, x_build_, dx_;
  typename particles<Sp>::template columns<Sp::orientation_dim> q_ref_;
  typename particles<Sp>::template columns<Sp::angular_dim> dth_;
};

}  // namespace beamdem
