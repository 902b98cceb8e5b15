// The local tensile stress criterion (local_tensile_stress) on a homogeneously strained
// square (cubic) lattice of beams, whose stress is known exactly: in the interior, a beam
// breaks exactly when the tension across it, n . sigma . n, reaches its strength, for any
// smoothing; a compressed lattice never breaks; per-bond factors; bad parameters.
#include "beam_fixtures.hpp"
#include "lattice_fixtures.hpp"
#include "test_support.hpp"

#include <beamdem/effects/bond_forces.hpp>
#include <beamdem/laws/failure.hpp>
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

using namespace beamdem;

namespace {

template <class Sp>
struct lattice_block {
  using S = typename Sp::scalar;
  using crit = local_tensile_stress<S>;
  using law = cohesive_beam<Sp, crit>;
  static constexpr int D = Sp::dim;
  static constexpr double s = 1e-3, h = 1e-3, E = 2.469e9, r_mu = 0.5;
  static constexpr int n = D == 2 ? 16 : 12;
  particles<Sp> p;
  std::vector<bond_pair> pairs;
  std::vector<std::array<int, 3>> site;

  lattice_block() {
    for (int k = 0; k < (D == 3 ? n : 1); ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          p.add(test::vec<Sp>(i * s, j * s, k * s), S(0.45 * s), S(1500));
          site.push_back({i, j, k});
        }
    for (beamdem::index_t a = 0; a < p.size(); ++a)
      for (beamdem::index_t b = a + 1; b < p.size(); ++b)
        if ((p.x.col(b) - p.x.col(a)).norm() < S(1.5 * s)) pairs.push_back({a, b});
  }
  /// solid fraction at which v_i / phi is the lattice cell s^D (2D: times h)
  static double phi() {
    const double r = 0.45 * s;
    return D == 2 ? std::numbers::pi * r * r / (s * s) : 4.0 / 3.0 * std::numbers::pi * r * r * r / (s * s * s);
  }
  /// the site nearest the centre
  beamdem::index_t centre() const {
    const int c = n / 2;
    return static_cast<beamdem::index_t>((D == 3 ? c * n * n : 0) + c * n + c);
  }
  /// depth of a site below the block's faces, in spacings
  int depth(beamdem::index_t a) const {
    const auto& c = site[static_cast<std::size_t>(a)];
    int d = std::min({c[0], n - 1 - c[0], c[1], n - 1 - c[1]});
    if (D == 3) d = std::min({d, c[2], n - 1 - c[2]});
    return d;
  }
  /// The exact stress of the infinite lattice under eps (2D: per thickness h).
  static stress_tensor<D> exact(const Eigen::Matrix<double, D, D>& eps) {
    const cohesive_beam<Sp> plain{S(E), S(r_mu)};
    return test::lattice_stress<Sp>(plain, s, eps) / (D == 2 ? h : 1.0);
  }
  /// Bonds the block, strains it by eps and runs one evaluation with the criterion.
  bond_forces<law> evaluate(const crit& c, const Eigen::Matrix<double, D, D>& eps) {
    bond_forces<law> bf(law(S(E), S(r_mu), S(0.3), c));
    bf.connect(p, pairs);
    bf.b.build_adjacency(p.size());
    particles<Sp> q = p;
    test::strain(q, eps);
    bf.template compute_bond_loads<false>(q);
    bf.check_local_stress(q);
    return bf;
  }
};

}  // namespace

TEMPLATE_TEST_CASE_SIG("local_tensile_stress: inside a strained lattice, a beam breaks where n . sigma . n >= sigma_f",
                       "[laws][failure][local]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  using block = lattice_block<Sp>;
  block t;
  Eigen::Matrix<double, D, D> eps = Eigen::Matrix<double, D, D>::Zero();
  eps(0, 0) = 1e-3;  // uniaxial strain along x
  const stress_tensor<D> sigma = block::exact(eps);
  // tension across axis-x, diagonal and axis-y (-z) beams, in decreasing order
  const double s_x = sigma(0, 0), s_diag = (sigma(0, 0) + sigma(1, 1)) / 2, s_y = sigma(1, 1);
  REQUIRE(s_x > s_diag);
  REQUIRE(s_diag > s_y);
  for (const double sigma_f : {(s_x + s_diag) / 2, 0.6 * s_diag}) {
    for (const int smoothing : {0, 1, 3}) {
      const auto bf = t.evaluate(local_tensile_stress<S>(S(sigma_f), block::phi(), block::h, smoothing), eps);
      int interior = 0, wrong = 0, broken = 0;
      for (beamdem::index_t k = 0; k < bf.b.size(); ++k) {
        const auto& e = bf.b.ends[static_cast<std::size_t>(k)];
        if (std::min(t.depth(e[0]), t.depth(e[1])) < smoothing + 2) continue;  // the halo reaches a face
        ++interior;
        Eigen::Matrix<double, D, 1> u = (t.p.x.col(e[1]) - t.p.x.col(e[0])).template cast<double>();
        u.normalize();
        const bool expect = u.dot(sigma * u) >= sigma_f;
        const bool is = bf.b.state[static_cast<std::size_t>(k)].broken != 0;
        broken += is;
        wrong += is != expect;
      }
      INFO(D << "D, sigma_f " << sigma_f << " (tension across x / diagonal / y beams " << s_x << " / " << s_diag << " / "
             << s_y << "), smoothing " << smoothing << ": " << broken << " of " << interior << " interior beams broken");
      CHECK(interior > 0);
      CHECK(broken > 0);
      CHECK(wrong == 0);
      // the local stress of a deep particle is the lattice's
      const beamdem::index_t mid = t.centre();
      REQUIRE(t.depth(mid) >= smoothing + 1);
      CHECK((bf.local_stress(mid) - sigma).norm() / sigma.norm() < 20 * test::tight<S>());
    }
  }
}

TEMPLATE_TEST_CASE_SIG("local_tensile_stress: a compressed lattice never breaks, boundaries included", "[laws][failure][local]",
                       BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  using block = lattice_block<Sp>;
  block t;
  const Eigen::Matrix<double, D, D> eps = -1e-3 * Eigen::Matrix<double, D, D>::Identity();
  const double tiny = 1e-9 * block::exact(eps).norm();
  for (const int smoothing : {0, 2}) {
    const auto bf = t.evaluate(local_tensile_stress<S>(S(tiny), block::phi(), block::h, smoothing), eps);
    long broken = 0;
    for (const auto& st : bf.b.state) broken += st.broken != 0;
    CHECK(broken == 0);
  }
  // the same beams in tension all break at that strength
  const auto bf = t.evaluate(local_tensile_stress<S>(S(tiny), block::phi(), block::h, 2), Eigen::Matrix<double, D, D>(-eps));
  long broken = 0;
  for (const auto& st : bf.b.state) broken += st.broken != 0;
  CHECK(broken == static_cast<long>(bf.b.size()));
}

TEST_CASE("local_tensile_stress: per-bond strength factors", "[laws][failure][local]") {
  using Sp = space<2, double>;
  using block = lattice_block<Sp>;
  block t;
  Eigen::Matrix2d eps = Eigen::Matrix2d::Zero();
  eps(0, 0) = 1e-3;
  const stress_tensor<2> sigma = block::exact(eps);
  local_tensile_stress<double> c(0.9 * sigma(0, 0), block::phi(), block::h, 1);
  c.factor.assign(t.pairs.size(), 1.0);
  // the interior axis-x beams at even k get a strength above the tension they carry
  std::vector<bool> strong(t.pairs.size(), false);
  for (std::size_t k = 0; k < t.pairs.size(); k += 2) c.factor[k] = 1.2, strong[k] = true;
  const auto bf = t.evaluate(c, eps);
  int checked = 0;
  for (std::size_t k = 0; k < t.pairs.size(); ++k) {
    const auto& e = bf.b.ends[k];
    if (std::min(t.depth(e[0]), t.depth(e[1])) < 3) continue;
    const Eigen::Vector2d u = (t.p.x.col(e[1]) - t.p.x.col(e[0])).normalized();
    if (std::abs(u(0)) < 0.99) continue;  // axis-x beams only
    ++checked;
    CHECK((bf.b.state[k].broken != 0) == !strong[k]);
  }
  CHECK(checked > 10);
}

TEST_CASE("local_tensile_stress: bad parameters are errors naming the value", "[laws][failure][local][errors]") {
  CHECK_THROWS_WITH(local_tensile_stress<double>(-2e4, 0.8), Catch::Contains("sigma_f (Pa) = -20000") && Catch::Contains("> 0"));
  CHECK_THROWS_WITH(local_tensile_stress<double>(2e4, 0.0), Catch::Contains("phi = 0") && Catch::Contains("(0, 1]"));
  CHECK_THROWS_WITH(local_tensile_stress<double>(2e4, 1.5), Catch::Contains("phi = 1.5"));
  CHECK_THROWS_WITH(local_tensile_stress<double>(2e4, 0.8, 0.0), Catch::Contains("thickness (m) = 0"));
  CHECK_THROWS_WITH(local_tensile_stress<double>(2e4, 0.8, 1.0, -1), Catch::Contains("smoothing = -1"));
  CHECK_THROWS_WITH(local_tensile_stress<double>(2e4, 0.8, 1.0, 9), Catch::Contains("smoothing = 9") && Catch::Contains("[0, 8]"));
}
