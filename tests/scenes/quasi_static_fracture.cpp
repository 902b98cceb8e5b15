// The sequentially linear fracture path (scenes/quasi_static_fracture.hpp) against
// mechanics: a chain in tension breaks at exactly sigma_f (N = sigma_f S, at the approach
// n L0 sigma_f / E_mu); parallel chains of graded strengths give the sawtooth
// F_m = (k - m) c_(m) sigma_f S; a fragment that breaks loose is tied and the run goes on
// without NaN; the linearised tangent is bond_tangent's at rest; a 2D disc of the default
// preset splits along its loaded diameter, the first beam breaking in the central band,
// with every step in equilibrium and Clapeyron's identity holding; a clamped beam offset
// sideways breaks at the Euler-Bernoulli bending or shear load; bad options are errors.
#include "test_support.hpp"

#include <beamdem/effects/bond_forces.hpp>
#include <beamdem/scenes/presets.hpp>
#include <beamdem/scenes/quasi_static_fracture.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace beamdem;
using Sp = space<2, double>;
using law = cohesive_beam<Sp>;

namespace {
constexpr std::int32_t group_a = 1, group_b = 2;  // a moves +x, b moves -x
constexpr double r0 = 1e-3, E_mu = 1e9, r_mu = 0.5, sigma_f = 1e6;
const double S_area = std::numbers::pi * (r_mu * r0) * (r_mu * r0);  // beam section pi a^2, a = r_mu r

/// A lattice of equal discs (radius r0, spacing 2 r0 on the given sites) with the given
/// bonds; `a` and `b` list the prescribed particles of the two groups.
struct lattice {
  particles<Sp> p;
  bond_forces<law> bf{law(E_mu, r_mu)};
  lattice(const std::vector<Sp::vector>& sites, const std::vector<bond_pair>& pairs, const std::vector<beamdem::index_t>& a,
          const std::vector<beamdem::index_t>& b) {
    p.resize(static_cast<beamdem::index_t>(sites.size()));
    for (std::size_t i = 0; i < sites.size(); ++i) p.set(static_cast<beamdem::index_t>(i), sites[i], r0, 1000.0);
    for (const beamdem::index_t i : a) p.group[static_cast<std::size_t>(i)] = group_a, p.prescribe(i);
    for (const beamdem::index_t i : b) p.group[static_cast<std::size_t>(i)] = group_b, p.prescribe(i);
    bf.connect(p, pairs);
    bf.b.build_adjacency(p.size());
  }
  quasi_static_fracture_result run(const quasi_static_fracture_options& o) {
    reused_factor<eigen_ldlt> solver;
    return quasi_static_fracture(p, bf.b, group_a, group_b, 1e-6, o, solver);
  }
};

Sp::vector at(double x, double y) { return Sp::vector(x * 2 * r0, y * 2 * r0); }
}  // namespace

TEST_CASE("quasi_static_fracture: a chain in tension breaks at exactly sigma_f", "[scenes][quasi_static_fracture]") {
  const int nb = GENERATE(1, 6);  // 1: two prescribed particles, no free dof; 6: five free particles
  std::vector<Sp::vector> sites;
  std::vector<bond_pair> pairs;
  for (int i = 0; i <= nb; ++i) sites.push_back(at(i, 0));
  for (int i = 0; i < nb; ++i) pairs.push_back({i, i + 1});
  lattice l(sites, pairs, {nb}, {0});  // a at the right end: moving +x, it stretches the chain
  quasi_static_fracture_options o;
  o.sigma_f = sigma_f;
  const auto r = l.run(o);
  // group a (x = nb L0) moves +x, b (x = 0) moves -x: the chain stretches by delta, each
  // bond by delta / nb, and carries N = k_n delta / nb = E_mu S delta / (nb L0)
  const double L0 = 2 * r0, F = sigma_f * S_area, delta = nb * L0 * sigma_f / E_mu;
  REQUIRE(!r.events.empty());
  INFO(nb << " bonds: " << r.events.size() << " events, F " << r.events[0].F << " N (closed form " << F
          << "), delta " << r.events[0].delta << " m (" << delta << ")");
  CHECK(r.steps == 1);
  CHECK(r.split);
  CHECK(r.events[0].F == Approx(F).epsilon(1e-9));
  CHECK(r.events[0].delta == Approx(delta).epsilon(1e-9));
  CHECK(r.events[0].mode == failure_mode::tension);
  CHECK(r.F_max == Approx(F).epsilon(1e-9));
  CHECK(r.worst_residual <= 1e-9);
  CHECK(r.worst_energy <= 1e-9);
}

TEST_CASE("quasi_static_fracture: a clamped beam offset sideways breaks in bending or in shear, as Euler-Bernoulli says",
          "[scenes][quasi_static_fracture]") {
  // One bond along y, both ends prescribed (clamped), offset by delta along x: V = 12 E I delta / L^3
  // and |M| = 6 E I delta / L^2 at both ends, N = 0. Bending: sigma = |M| a / I reaches
  // sigma_f at F = V = pi a^3 sigma_f / (2 L); shear: tau = V / S reaches tau_f at F = S tau_f,
  // first when tau_f < a sigma_f / (2 L).
  lattice l({at(0, 0), at(0, 1)}, {{0, 1}}, {1}, {0});
  const double a = r_mu * r0, L = 2 * r0;
  quasi_static_fracture_options o;
  o.sigma_f = sigma_f;
  const auto rb = l.run(o);
  REQUIRE(rb.events.size() == 1);
  CHECK(rb.events[0].mode == failure_mode::tension);
  CHECK(rb.events[0].F == Approx(std::numbers::pi * a * a * a * sigma_f / (2 * L)).epsilon(1e-9));
  CHECK(rb.events[0].delta == Approx(sigma_f * L * L / (6 * E_mu * a)).epsilon(1e-9));

  lattice l2({at(0, 0), at(0, 1)}, {{0, 1}}, {1}, {0});
  o.criterion = "tensile_shear";
  o.tau_f = 0.4 * a * sigma_f / (2 * L);
  const auto rs = l2.run(o);
  REQUIRE(rs.events.size() == 1);
  CHECK(rs.events[0].mode == failure_mode::shear);
  CHECK(rs.events[0].F == Approx(S_area * o.tau_f).epsilon(1e-9));
}

TEST_CASE("quasi_static_fracture: parallel chains of graded strengths give the closed-form sawtooth",
          "[scenes][quasi_static_fracture]") {
  // k chains prescribed - free - prescribed, stacked in y; chain m has strength factor c_m
  // (its second bond 1 % stronger, so one bond per step breaks). Each intact chain carries
  // N = k_n delta / 2; the weakest breaks at N = c sigma_f S, so step m (c sorted) is at
  // F_m = (k - m) c_(m) sigma_f S and delta_m = 2 L0 c_(m) sigma_f / E_mu.
  const std::vector<double> c = {1.6, 1.0, 2.4, 1.5};
  const int k = static_cast<int>(c.size());
  std::vector<Sp::vector> sites;
  std::vector<bond_pair> pairs;
  std::vector<beamdem::index_t> a, b;
  quasi_static_fracture_options o;
  for (int m = 0; m < k; ++m) {
    const beamdem::index_t i = 3 * m;
    for (int s = 0; s < 3; ++s) sites.push_back(at(s, 3 * m));
    pairs.push_back({i, i + 1});
    pairs.push_back({i + 1, i + 2});
    o.factor.push_back(c[static_cast<std::size_t>(m)]);
    o.factor.push_back(1.01 * c[static_cast<std::size_t>(m)]);
    a.push_back(i + 2);
    b.push_back(i);
  }
  lattice l(sites, pairs, a, b);
  o.sigma_f = sigma_f;
  o.stop_fraction = 0.3;  // the last tooth, 2.4 / 4.5 of the peak, is above it: the run ends by splitting
  const auto r = l.run(o);
  std::vector<double> sorted = c;
  std::sort(sorted.begin(), sorted.end());
  REQUIRE(r.events.size() == c.size());
  double F_max = 0;
  for (int m = 0; m < k; ++m) {
    const double cm = sorted[static_cast<std::size_t>(m)], F = (k - m) * cm * sigma_f * S_area;
    F_max = std::max(F_max, F);
    INFO("step " << m << ": F " << r.events[m].F << " N, closed form " << F);
    CHECK(r.events[m].step == m);
    CHECK(r.events[m].F == Approx(F).epsilon(1e-9));
    CHECK(r.events[m].delta == Approx(2 * 2 * r0 * cm * sigma_f / E_mu).epsilon(1e-9));
    CHECK(r.events[m].bond % 2 == 0);  // the weaker bond of its chain
  }
  CHECK(r.F_max == Approx(F_max).epsilon(1e-9));
  CHECK(r.F_max == Approx(4.5 * sigma_f * S_area).epsilon(1e-9));  // 3 chains at c = 1.5
  CHECK(r.split);
  CHECK(!r.dropped);
  CHECK(r.floating == 0);  // each broken chain's middle particle hangs from its other bond
  CHECK(r.worst_residual <= 1e-9);

  // stop_fraction 0.75: the third tooth (2 x 1.6 = 3.2 < 0.75 x 4.5) ends the run, recorded;
  // the progress hook sees every step once, with the events so far
  o.stop_fraction = 0.75;
  std::vector<std::pair<long, std::size_t>> seen;
  o.progress = [&](const quasi_static_fracture_result& so_far) { seen.emplace_back(so_far.steps, so_far.events.size()); };
  lattice l2(sites, pairs, a, b);
  const auto r2 = l2.run(o);
  REQUIRE(seen.size() == 3);
  for (std::size_t m = 0; m < seen.size(); ++m) {
    CHECK(seen[m].first == long(m) + 1);
    CHECK(seen[m].second == m + 1);
  }
  CHECK(r2.dropped);
  CHECK(!r2.split);
  CHECK(r2.steps == 3);
  CHECK(r2.events.back().F < 0.75 * r2.F_max);
}

TEST_CASE("quasi_static_fracture: a fragment that breaks loose is tied, and the run goes on without NaN",
          "[scenes][quasi_static_fracture]") {
  // two paths of three bonds from b (x = 0) to a (x = 3 L0): the upper path's end bonds are
  // the weakest (c = 1 and 1.001, broken in one step by tolerance = 0.01), which leaves its
  // two middle particles floating; the lower path (c = 3, 3.3, 3.6) then carries the load
  // alone and breaks at N = 3 sigma_f S.
  std::vector<Sp::vector> sites;
  for (int row : {0, 4})
    for (int s = 0; s < 4; ++s) sites.push_back(at(s, row));
  const std::vector<bond_pair> pairs = {{0, 1}, {1, 2}, {2, 3}, {4, 5}, {5, 6}, {6, 7}};
  lattice l(sites, pairs, {3, 7}, {0, 4});
  quasi_static_fracture_options o;
  o.sigma_f = sigma_f;
  o.tolerance = 0.01;
  o.factor = {1.0, 10.0, 1.001, 3.0, 3.3, 3.6};
  const auto r = l.run(o);
  REQUIRE(r.events.size() == 3);
  CHECK(r.events[0].step == 0);
  CHECK(r.events[1].step == 0);
  CHECK(r.events[0].F == Approx(2 * sigma_f * S_area).epsilon(1e-9));  // both paths carry N = sigma_f S
  CHECK(r.events[2].step == 1);
  CHECK(r.events[2].bond == 3);
  CHECK(r.events[2].F == Approx(3 * sigma_f * S_area).epsilon(1e-9));
  CHECK(r.events[2].delta == Approx(3 * 2 * r0 * 3 * sigma_f / E_mu).epsilon(1e-9));
  CHECK(r.floating == 2);
  CHECK(r.split);
  for (const auto& e : r.events) CHECK((std::isfinite(e.F) && std::isfinite(e.delta)));
  CHECK(r.worst_residual <= 1e-9);
  CHECK(r.worst_energy <= 1e-9);
}

TEST_CASE("quasi_static_fracture: 3D, the linearised beams are bond_tangent's at rest and a chain breaks at sigma_f",
          "[scenes][quasi_static_fracture][3d]") {
  using Sp3 = space<3, double>;
  using law3 = cohesive_beam<Sp3>;
  // a jittered 4 x 3 x 2 lattice (bonds in general directions: bending, twist and the
  // chord rotation all enter), the x = 0 layer in group b, the last one in group a
  particles<Sp3> p;
  const int nx = 4, ny = 3, nz = 2;
  p.resize(nx * ny * nz);
  std::uint64_t state = 12345;
  const auto jitter = [&] {  // a small deterministic offset in [-0.1, 0.1] spacings
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return 0.2 * (double(state >> 11) * 0x1.0p-53 - 0.5);
  };
  const auto id = [&](int x, int y, int z) { return beamdem::index_t((z * ny + y) * nx + x); };
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const Sp3::vector at3(2 * r0 * (x + jitter()), 2 * r0 * (y + jitter()), 2 * r0 * (z + jitter()));
        p.set(id(x, y, z), at3, r0 * (1 + jitter()), 1000.0);
        if (x == 0) p.group[static_cast<std::size_t>(id(x, y, z))] = group_b, p.prescribe(id(x, y, z));
        if (x == nx - 1) p.group[static_cast<std::size_t>(id(x, y, z))] = group_a, p.prescribe(id(x, y, z));
      }
  std::vector<bond_pair> pairs;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        if (x + 1 < nx) pairs.push_back({id(x, y, z), id(x + 1, y, z)});
        if (y + 1 < ny) pairs.push_back({id(x, y, z), id(x, y + 1, z)});
        if (z + 1 < nz) pairs.push_back({id(x, y, z), id(x, y, z + 1)});
        if (x + 1 < nx && y + 1 < ny) pairs.push_back({id(x, y, z), id(x + 1, y + 1, z)});
      }
  bond_forces<law3> bf{law3(E_mu, r_mu)};
  bf.connect(p, pairs);
  bf.b.build_adjacency(p.size());
  std::int64_t n = 0;
  const auto dof = free_dofs(p, n);
  const double diff = (Eigen::MatrixXd(linear_bond_tangent(p, bf.b, dof, n)) - Eigen::MatrixXd(bond_tangent(p, bf.b, dof, n))).norm() /
                      Eigen::MatrixXd(linear_bond_tangent(p, bf.b, dof, n)).norm();
  INFO(n << " dofs: ||K - K_fd|| / ||K|| = " << diff);
  CHECK(diff < 1e-9);
  quasi_static_fracture_options o;
  o.sigma_f = sigma_f;
  o.criterion = "tensile_shear";
  o.tau_f = sigma_f;
  o.stop_fraction = 0.01;
  reused_factor<eigen_ldlt> solver;
  const auto r = quasi_static_fracture(p, bf.b, group_a, group_b, 1e-6, o, solver);
  INFO(r.steps << " steps, split " << r.split << ", residual " << r.worst_residual << ", energy " << r.worst_energy);
  CHECK(r.steps >= 2);
  CHECK(r.worst_residual <= 1e-9);
  CHECK(r.worst_energy <= 1e-9);

  // a straight chain of 4 bonds along x: N = sigma_f S at the stretch 4 L0 sigma_f / E_mu
  particles<Sp3> c;
  c.resize(5);
  for (int i = 0; i < 5; ++i) c.set(i, Sp3::vector(2 * r0 * i, 0, 0), r0, 1000.0);
  c.group[0] = group_b, c.prescribe(0);
  c.group[4] = group_a, c.prescribe(4);
  bond_forces<law3> cb{law3(E_mu, r_mu)};
  cb.connect(c, {{0, 1}, {1, 2}, {2, 3}, {3, 4}});
  cb.b.build_adjacency(c.size());
  quasi_static_fracture_options oc;
  oc.sigma_f = sigma_f;
  reused_factor<eigen_ldlt> sc;
  const auto rc = quasi_static_fracture(c, cb.b, group_a, group_b, 1e-6, oc, sc);
  REQUIRE(!rc.events.empty());
  CHECK(rc.events[0].F == Approx(sigma_f * S_area).epsilon(1e-9));
  CHECK(rc.events[0].delta == Approx(4 * 2 * r0 * sigma_f / E_mu).epsilon(1e-9));
  CHECK(rc.split);
}

namespace {
/// The default 2D preset on about n discs.
std::unique_ptr<diametral_compression<Sp>> preset_disc(long n) {
  auto pr = presets::plane_disc();
  pr.options.particles = n;
  return presets::build<Sp>(presets::calibrate(pr));
}
}  // namespace

TEST_CASE("quasi_static_fracture: the linearised tangent is bond_tangent's at rest", "[scenes][quasi_static_fracture]") {
  const auto t = preset_disc(600);  // small already (a much smaller disc jams)
  const auto p = t->reference_particles();
  const auto& b = t->get_scene().get<bond_forces<law>>().b;
  std::int64_t n = 0;
  const auto dof = free_dofs(p, n);
  const sparse_matrix K = linear_bond_tangent(p, b, dof, n), Kfd = bond_tangent(p, b, dof, n);
  const double diff = (Eigen::MatrixXd(K) - Eigen::MatrixXd(Kfd)).norm() / Eigen::MatrixXd(K).norm();
  INFO(n << " dofs: ||K - K_fd|| / ||K|| = " << diff);
  CHECK(diff < 1e-9);  // central differences with h = cbrt(eps) L: truncation and round-off ~ eps^(2/3)
}

TEST_CASE("quasi_static_fracture: a 2D disc of the default preset splits along its loaded diameter",
          "[scenes][quasi_static_fracture]") {
  // The local tensile stress (a halo of 3 bond rings) starts the crack where Hondros puts
  // the largest tension, on the loaded diameter; the beams' own shear (tau_f = 250 sigma_f:
  // a beam's stress is about 100 times the continuum stress of the same force here, so
  // about 2.5 times the local tensile strength) fails the compressed wedges under the
  // rigid platens once the crack has run, and the disc splits. (With the beam-fibre
  // criterion max_tensile_stress the first beams break at |x| > 0.9 R, next to the
  // platens, as on the dynamic path: docs/strength.md.) A smaller disc starts elsewhere
  // (at 1,000 discs, in shear under a platen), so the sanitizer build keeps the disc and
  // runs only the first steps of the path.
  const bool whole = test::scale() == 1;
  const auto t = preset_disc(2000);
  const double R = t->options().R;
  quasi_static_fracture_options o;
  o.criterion = "local_tensile_shear";
  o.sigma_f = 2e4;
  o.tau_f = 250 * o.sigma_f;
  o.stop_fraction = 0.05;  // run on to the split
  if (!whole) o.max_events = 8;
  reused_factor<eigen_ldlt> solver;
  const auto r = quasi_static_fracture(*t, o, solver);
  REQUIRE(!r.events.empty());
  const auto& first = r.events.front();
  double after_peak = r.F_max;  // the lowest load after the peak (the steps after it may snap back in delta)
  bool past = false;
  for (const auto& e : r.events) {
    if (past) after_peak = std::min(after_peak, e.F);
    past = past || (e.F == r.F_max && e.delta == r.delta_at_peak);
  }
  INFO(t->get_scene().p.size() << " discs, " << t->bond_count() << " bonds: " << r.steps << " steps, "
       << r.events.size() << " broken; F_max " << r.F_max << " N, sigma_BTS " << r.sigma_BTS << " Pa; first at ("
       << first.x / R << ", " << first.y / R << ") R, F " << first.F << " N; lowest after the peak " << after_peak
       << " N; split " << r.split << ", dropped " << r.dropped << "; crack " << r.crack_length << "; residual "
       << r.worst_residual << ", energy " << r.worst_energy << "; " << r.refactorizations << " factorisations, "
       << r.reused_solves << " reused, " << r.cg_iterations << " CG iterations; " << r.seconds << " s");
  CHECK(std::abs(first.x) <= 0.5 * R);
  CHECK(std::abs(first.y) <= 0.1 * R);
  CHECK(first.mode == failure_mode::tension);
  if (whole) {
    CHECK(r.split);
    CHECK(after_peak < 0.5 * r.F_max);
    CHECK(r.crack_length >= 0.4);
    CHECK(r.reused_solves > 0);
  }
  CHECK(r.worst_residual <= 1e-6);
  CHECK(r.worst_energy <= 1e-6);
  CHECK(r.worst_balance <= 1e-6);
  CHECK(r.sigma_BTS == Approx(r.F_max / (std::numbers::pi * R * t->options().h)));

  // factorising anew at every step, or only when CG gives up, gives the same sequence of breaks
  for (const auto policy : {refactor_policy::every_event, refactor_policy::on_cg_limit}) {
    quasi_static_fracture_options other = o;
    other.refactor = policy;
    other.max_events = whole ? 40 : 4;
    quasi_static_fracture_result e;
    if (policy == refactor_policy::every_event) {
      eigen_ldlt direct;
      e = quasi_static_fracture(*t, other, direct);
      CHECK(e.refactorizations == e.steps);
    } else {
      reused_factor<eigen_ldlt> reused;
      e = quasi_static_fracture(*t, other, reused);
      CHECK(e.reused_solves > 0);
    }
    REQUIRE(e.events.size() <= r.events.size());
    for (std::size_t k = 0; k < e.events.size(); ++k) {
      CHECK(e.events[k].bond == r.events[k].bond);
      CHECK(e.events[k].F == Approx(r.events[k].F).epsilon(1e-8));
    }
  }
}

TEST_CASE("quasi_static_fracture: bad options are errors naming the value and the limit", "[scenes][quasi_static_fracture]") {
  lattice l({at(0, 0), at(1, 0)}, {{0, 1}}, {1}, {0});
  const auto fails = [&](quasi_static_fracture_options o, const char* what) {
    CHECK_THROWS_WITH(l.run(o), Catch::Contains(what));
  };
  quasi_static_fracture_options o;
  o.sigma_f = sigma_f;
  fails([&] { auto q = o; q.sigma_f = 0; return q; }(), "sigma_f (Pa) = 0 must be finite and > 0");
  fails([&] { auto q = o; q.sigma_f = -1; return q; }(), "sigma_f (Pa) = -1 must be finite and > 0");
  fails([&] { auto q = o; q.sigma_f = std::nan(""); return q; }(), "sigma_f (Pa) = nan must be finite and > 0");
  fails([&] { auto q = o; q.criterion = "mohr_coulomb"; return q; }(),
        "criterion = \"mohr_coulomb\" is not known: it must be max_tensile_stress, tensile_shear");
  fails([&] { auto q = o; q.criterion = "local_tensile_stress"; return q; }(), "solid fraction phi = 0 must lie in (0, 1]");
  fails([&] { auto q = o; q.criterion = "local_tensile_stress"; q.phi = 0.8; q.smoothing = 9; return q; }(),
        "smoothing = 9 bond rings must lie in [0, 8]");
  fails([&] { auto q = o; q.criterion = "tensile_shear"; return q; }(), "tau_f (Pa) = 0 must be finite and > 0");
  fails([&] { auto q = o; q.tolerance = 1; return q; }(), "tolerance = 1 must lie in [0, 1)");
  fails([&] { auto q = o; q.tolerance = -0.1; return q; }(), "tolerance = -0.1 must lie in [0, 1)");
  fails([&] { auto q = o; q.tolerance = std::nan(""); return q; }(), "tolerance = nan must lie in [0, 1)");
  fails([&] { auto q = o; q.stop_fraction = 1; return q; }(), "stop_fraction = 1 must lie in (0, 1)");
  fails([&] { auto q = o; q.factor = {1, 2}; return q; }(), "factor has 2 strength factors for 1 bonds");
  fails([&] { auto q = o; q.factor = {0}; return q; }(), "strength factor[0] = 0 must be finite and > 0");
  fails([&] { auto q = o; q.max_events = 0; return q; }(), "max_events = 0 must be >= 1");
}
