// restore_cut_stiffness(): the energy-based surface correction of a cut (Le and Bobaru
// 2018). Checked on hand-made chains against its closed form (a particle that lost a
// collinear twin doubles its energy along the bond; a perpendicular loss adds none along
// it), on a drilled disc for what it must leave alone (beams away from the cut, bit for
// bit; no factor below 1), and mechanically: under a homogeneous affine strain the halo
// at the drilled edge reads the bulk's stress, which the soft skin of the uncorrected cut
// does not. The stiffer skin stays inside the critical step estimate (an undamped run at
// 0.95 of it stays bounded).
#include "beam_fixtures.hpp"
#include "test_support.hpp"

#include <beamdem/packing/carve.hpp>
#include <beamdem/integrate/velocity_verlet.hpp>
#include <beamdem/packing/surface_correction.hpp>
#include <beamdem/scenes/diametral_compression.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

using namespace beamdem;

namespace {
using test::vec;

/// Particle 0 at the origin, 1 at (1, 0), 2 at `third` (equal radii 0.4).
template <class Sp>
particles<Sp> chain(const typename Sp::vector& third) {
  particles<Sp> p;
  p.add(vec<Sp>(0, 0), 0.4, 1000);
  p.add(vec<Sp>(1, 0), 0.4, 1000);
  p.add(third, 0.4, 1000);
  return p;
}

/// The chain bonded (0,1), (1,2), with 2 cut away: the corrected beam (0,1) and the report.
template <class Sp>
std::pair<typename cohesive_beam<Sp>::state, surface_correction_report> cut_chain(const typename Sp::vector& third) {
  using law = cohesive_beam<Sp>;
  const particles<Sp> full = chain<Sp>(third);
  const std::vector<bond_pair> full_pairs{{0, 1}, {1, 2}};
  const std::vector<beamdem::index_t> kept{0, 1};
  const particles<Sp> cut = subset(full, kept);
  const law l(1e9, 0.5);
  bonds<Sp, law> b;
  b.add_all(l, cut, std::vector<bond_pair>{bond_pair{0, 1}});
  const auto rep = restore_cut_stiffness(l, full, full_pairs, kept, cut, b);
  return {b.state[0], rep};
}

template <class Sp>
void check_chain() {
  using law = cohesive_beam<Sp>;
  const auto s0 = law(1e9, 0.5).make_state(chain<Sp>(vec<Sp>(2, 0)), 0, 1);  // the uncorrected beam
  // collinear: c_1(x) = (W + W) / W = 2, c_0 = 1 (lost nothing): factor (2 + 1) / 2
  const auto [s, rep] = cut_chain<Sp>(vec<Sp>(2, 0));
  CHECK(rep.lost_bonds == 1);
  CHECK(rep.skin_particles == 1);
  CHECK(rep.beams_scaled == 1);
  CHECK(s.k_n == Approx(1.5 * s0.k_n).epsilon(1e-14));
  CHECK(s.k_b == Approx(1.5 * s0.k_b).epsilon(1e-14));
  if constexpr (Sp::dim == 3) CHECK(s.k_t == Approx(1.5 * s0.k_t).epsilon(1e-14));
  CHECK(s.L0 == s0.L0);
  CHECK(s.a == s0.a);
  CHECK(rep.mean_factor == Approx(1.5));
  // perpendicular: the lost beam (along y) stores nothing under a strain along x with the
  // rotations held (c = 0), so the remaining beam along x is not scaled
  const auto [sp, repp] = cut_chain<Sp>(vec<Sp>(1, 1));
  CHECK(repp.lost_bonds == 1);
  CHECK(repp.beams_scaled == 0);
  CHECK(sp.k_n == s0.k_n);
  CHECK(sp.k_b == s0.k_b);
}
}  // namespace

TEST_CASE("surface correction: closed form on a cut chain", "[pack][surface_correction]") {
  check_chain<space<2, double>>();
  check_chain<space<3, double>>();
}

TEST_CASE("surface correction: bad input names the mismatch", "[pack][surface_correction][errors]") {
  using Sp = space<2, double>;
  using law = cohesive_beam<Sp>;
  const particles<Sp> full = chain<Sp>(vec<Sp>(2, 0));
  const law l(1e9, 0.5);
  const particles<Sp> cut = subset(full, std::vector<beamdem::index_t>{0, 1});
  bonds<Sp, law> b;
  b.add_all(l, cut, std::vector<bond_pair>{bond_pair{0, 1}});
  CHECK_THROWS_WITH(restore_cut_stiffness(l, full, {{0, 1}, {1, 2}}, {0}, cut, b),
                    Catch::Contains("kept lists 1 particles, the cut body has 2"));
  CHECK_THROWS_WITH(restore_cut_stiffness(l, full, {{0, 1}, {1, 2}}, {1, 0}, cut, b),
                    Catch::Contains("must be increasing"));
  CHECK_THROWS_WITH(restore_cut_stiffness(l, full, {{0, 1}, {1, 2}}, {0, 2}, cut, b),
                    Catch::Contains("is not at full particle 2"));
  auto st = b.state[0];
  CHECK_THROWS_WITH(law::scale_stiffness(st, 0.0), Catch::Contains("stiffness factor f = 0 must be finite and > 0"));
}

namespace {
using S2 = space<2, double>;

diametral_compression_options drilled(bool corrected, std::uint64_t seed = 1) {
  diametral_compression_options o;
  o.seed = seed;
  o.particles = static_cast<long>(6000 * std::max(0.5, test::scale()));
  o.lambda = 0.4;
  o.compress_phi = 0.835;  // no packer voids: the edge, not a cavity, decides
  o.surface_correction = corrected;
  return o;
}
}  // namespace

TEST_CASE("surface correction in the scene: only beams at the cut change, none softens", "[pack][surface_correction][scenes]") {
  diametral_compression<S2> plain(drilled(false)), corr(drilled(true));
  const auto& bp = plain.get_scene().template get<bond_forces<cohesive_beam<S2>>>().b;
  const auto& bc = corr.get_scene().template get<bond_forces<cohesive_beam<S2>>>().b;
  REQUIRE(bp.size() == bc.size());
  CHECK(plain.surface_correction().beams_scaled == 0);
  const auto& rep = corr.surface_correction();
  INFO(rep.lost_bonds << " lost bonds, " << rep.skin_particles << " skin particles, " << rep.beams_scaled
                      << " beams scaled, mean " << rep.mean_factor << ", max " << rep.max_factor);
  CHECK(rep.lost_bonds > 0);
  CHECK(rep.skin_particles > 0);
  CHECK(rep.beams_scaled > 0);
  CHECK(rep.beams_scaled < bc.size() / 10);
  // the skin is a layer one or two particles deep at the hole: every scaled beam has an end
  // within a bond reach (about 2 mean diameters) of the cut
  const double a = 0.4 * corr.options().R, d = corr.mean_diameter();
  const auto& x = corr.get_scene().p.x;
  beamdem::index_t scaled = 0, far = 0, softer = 0;
  for (beamdem::index_t k = 0; k < bc.size(); ++k) {
    REQUIRE(bc.ends[k] == bp.ends[k]);
    const double f = bc.state[k].k_n / bp.state[k].k_n;
    softer += f < 1;
    if (bc.state[k].k_n == bp.state[k].k_n && bc.state[k].k_b == bp.state[k].k_b) continue;
    ++scaled;
    CHECK(bc.state[k].k_b / bp.state[k].k_b == Approx(f).epsilon(1e-12));
    const double r = std::min(x.col(bc.ends[k][0]).norm(), x.col(bc.ends[k][1]).norm());
    far += r > a + 2.5 * d;
  }
  CHECK(scaled == rep.beams_scaled);
  CHECK(far == 0);
  CHECK(softer == 0);
  CHECK(std::isfinite(rep.max_factor));

  diametral_compression_options packed = drilled(true);
  packed.carve_hole = false;
  CHECK_THROWS_WITH(diametral_compression<S2>(packed), Catch::Contains("surface_correction needs a drilled hole"));
  diametral_compression_options solid = drilled(true);
  solid.lambda = 0;
  CHECK(diametral_compression<S2>(solid).surface_correction().lost_bonds == 0);  // nothing cut, nothing restored
}

TEST_CASE("surface correction: under affine strain the drilled edge reads the bulk's stress", "[pack][surface_correction][scenes]") {
  // Homogeneous strain eps_xx = e (rotations held): every point of the body carries the same
  // stress. The halo (R_h = 3 mean diameters, clipped to the body) at 24 points on the hole's
  // edge is compared with the same halo at 24 points on the circle r = 0.7 R, 10 diameters
  // from both boundaries. The uncorrected skin misses the bonds into the hole and reads low.
  // One packing's 24 edge halos scatter by a few per cent, so the errors are means over
  // four seeds.
  const double e = 1e-6;
  double edge_error[2] = {0, 0};
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    double bulk[2];
    for (int c = 0; c < 2; ++c) {
      diametral_compression<S2> t(drilled(c == 1, seed));
      auto& s = t.get_scene();
      const auto ref = t.reference_particles();
      s.p.x = ref.x;
      s.p.x.row(0) *= 1 + e;
      s.compute_forces();
      const double R = t.options().R, a = 0.4 * R, Rh = 3 * t.mean_diameter();
      const auto h = t.halo({Rh, 0});
      std::vector<S2::vector> edge, mid;
      for (int k = 0; k < 24; ++k) {
        const double th = 2 * std::numbers::pi * (k + 0.5) / 24;
        edge.push_back(vec<S2>(a * std::cos(th), a * std::sin(th)));
        mid.push_back(vec<S2>(0.7 * R * std::cos(th), 0.7 * R * std::sin(th)));
      }
      double se = 0, sm = 0;
      for (const auto& v : h.at_points(edge)) se += v.stress(0, 0) / 24;
      for (const auto& v : h.at_points(mid)) sm += v.stress(0, 0) / 24;
      REQUIRE(std::isfinite(se));
      REQUIRE(sm > 0);
      bulk[c] = sm;
      edge_error[c] += (se / sm - 1) / 4;
      INFO("seed " << seed << (c ? " corrected" : " as drilled") << ": edge / bulk - 1 = " << se / sm - 1);
      CHECK(std::abs(se / sm - 1) < 0.4);
    }
    CHECK(bulk[1] == Approx(bulk[0]).epsilon(1e-12));  // the bulk is untouched
  }
  INFO("mean edge / bulk - 1: as drilled " << edge_error[0] << ", corrected " << edge_error[1]);
  CHECK(edge_error[0] < -0.08);                                     // the soft skin the correction is for
  CHECK(std::abs(edge_error[1]) < 0.5 * std::abs(edge_error[0]));  // it gives back most of it
  CHECK(std::abs(edge_error[1]) < 0.08);
}

TEST_CASE("surface correction: the stiffer skin is inside the critical step, and an undamped run at 0.95 of it stays bounded", "[pack][surface_correction][scenes][stability]") {
  diametral_compression<S2> plain(drilled(false)), corr(drilled(true));
  auto& s = corr.get_scene();
  const double dt_p = plain.get_scene().critical_dt(), dt_c = s.critical_dt(), fmax = corr.surface_correction().max_factor;
  INFO("dt_crit as drilled " << dt_p << " s, corrected " << dt_c << " s, largest factor " << fmax);
  // the per-particle estimate is computed from the states: no beam grows stiffer than
  // fmax, so no particle's step shrinks by more than sqrt(fmax)
  CHECK(dt_c <= dt_p);
  CHECK(dt_c >= dt_p / std::sqrt(fmax) * (1 - 1e-12));
  // free particles displaced at random by 1e-3 mean diameters, at rest; the platens hold
  // still, so the total energy is conserved up to the Verlet step's own oscillation
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const double d = corr.mean_diameter();
  for (beamdem::index_t i = 0; i < s.p.size(); ++i)
    if (s.p.group[std::size_t(i)] == 0)
      for (int k = 0; k < 2; ++k) s.p.x(k, i) += 1e-3 * d * u(gen);
  velocity_verlet vv(s, 0.95 * dt_c);
  const double E0 = s.total_energy();
  REQUIRE(E0 > 0);
  double Emax = E0;
  const int steps = test::scale() < 1 ? 400 : 1500;
  for (int n = 0; n < steps; ++n) {
    vv.step();
    Emax = std::max(Emax, double(s.total_energy()));
  }
  INFO("E0 " << E0 << " J, largest " << Emax << " J, end " << s.total_energy() << " J");
  CHECK(std::isfinite(Emax));
  CHECK(Emax < 1.5 * E0);  // an unstable mode would grow by orders of magnitude
  CHECK(s.total_energy() > 0.5 * E0);
}
