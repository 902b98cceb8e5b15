// The parallel bond against its closed forms (Potyondy and Cundall 2004): each spring of
// a single bond under a small perturbation of one degree of freedom, the energy, the
// stresses a failure criterion reads, bad parameters, and the exact rest tangent against
// the finite-difference one.
#include "beam_fixtures.hpp"
#include "test_support.hpp"

#include <beamdem/integrate/direct_static.hpp>
#include <beamdem/integrate/linear_tangent.hpp>
#include <catch2/catch.hpp>

using namespace beamdem;
using beamdem::test::vec;

namespace {

/// Two touching particles of radii Ri, Rj on the x axis, one parallel bond.
template <class Sp, class F = no_failure>
struct single_bond {
  using S = typename Sp::scalar;
  using law_t = parallel_bond<Sp, F>;
  static constexpr double E_c = 2e9, lambda = 0.5, ratio = 2.5;
  double Ri, Rj, L, Rb, A, I, J, k_n, k_s;
  scene<Sp, bond_forces<law_t>> s;

  explicit single_bond(double Ri_ = 1e-3, double Rj_ = 1e-3, F f = {})
      : Ri(Ri_), Rj(Rj_), L(Ri_ + Rj_), Rb(lambda * std::min(Ri_, Rj_)), A(std::numbers::pi * Rb * Rb),
        I(std::numbers::pi * std::pow(Rb, 4) / 4), J(2 * I), k_n(E_c / L), k_s(E_c / L / ratio),
        s{particles<Sp>{}, bond_forces<law_t>(law_t(S(E_c), S(lambda), S(ratio), std::move(f)))} {
    s.p.add(vec<Sp>(0.3e-3, -0.2e-3, 0.1e-3), S(Ri), S(1500));
    s.p.add(vec<Sp>(0.3e-3 + L, -0.2e-3, 0.1e-3), S(Rj), S(1500));
    bf().connect(s.p, {{0, 1}});
    s.compute_forces();
  }
  bond_forces<law_t>& bf() { return s.template get<bond_forces<law_t>>(); }
  static double rel(double got, double expected) { return std::abs(got - expected) / std::abs(expected); }
  double eps() const { return sizeof(S) == 4 ? 1e-3 : 1e-6; }
  /// Turns particle k by th about the axis (3D) or about z (2D).
  void turn(int k, double th, Eigen::Vector3d axis = Eigen::Vector3d::UnitZ()) {
    s.p.set_orientation(k, test::turned<Sp>(th, axis));
  }
};

}  // namespace

TEMPLATE_TEST_CASE_SIG("parallel_bond: normal spring k_n A, and its energy", "[laws][bpm]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  single_bond<Sp> b;
  CHECK(b.s.p.f.norm() == 0);
  CHECK(b.s.p.t.norm() == 0);
  const double d = b.eps() * b.L;
  b.s.p.x(0, 1) += S(d);
  b.s.compute_forces();
  const double K = b.k_n * b.A;
  CHECK(b.rel(-b.s.p.f(0, 1), K * d) < test::tight<S>());
  CHECK(b.rel(b.s.p.f(0, 0), K * d) < test::tight<S>());
  CHECK(b.s.p.t.norm() < test::tight<S>() * K * d * b.L);
  CHECK(b.rel(b.s.stored_energy(), 0.5 * K * d * d) < 10 * test::tight<S>());
}

TEMPLATE_TEST_CASE_SIG("parallel_bond: relative rotation gives the bending spring k_n I, no shear", "[laws][bpm]",
                       BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  for (int axis = 2; axis >= (D == 3 ? 1 : 2); --axis) {
    single_bond<Sp> b;
    const double th = b.eps();
    Eigen::Vector3d ax = Eigen::Vector3d::Zero();
    ax(axis) = 1;
    // equal lever arms: turning the ends by -th and +th moves the contact point not at all
    b.turn(0, -th, ax);
    b.turn(1, th, ax);
    b.s.compute_forces();
    const int m = D == 2 ? 0 : axis;
    const double Mb = b.k_n * b.I * 2 * th;
    CHECK(b.rel(b.s.p.t(m, 1), -Mb) < test::tight<S>());
    CHECK(b.rel(b.s.p.t(m, 0), Mb) < test::tight<S>());
    CHECK(b.s.p.f.norm() < test::tight<S>() * Mb / b.L);
    CHECK(b.rel(b.s.stored_energy(), 0.5 * b.k_n * b.I * 4 * th * th) < 10 * test::tight<S>());
    // sigma = N/A + |M_b| R_b / I
    const auto& st = b.bf().b.state[0];
    const auto dfm = parallel_bond<Sp>::deform_chord(st, b.s.p.chord(0, 1), b.s.p.q.col(0), b.s.p.q.col(1));
    CHECK(b.rel(parallel_bond<Sp>::stresses(st, dfm, {}).sigma, Mb * b.Rb / b.I) < test::tight<S>());
  }
}

TEMPLATE_TEST_CASE_SIG("parallel_bond: transverse offset gives the shear spring k_s A at the contact point",
                       "[laws][bpm]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  for (int comp = 1; comp < D; ++comp) {
    single_bond<Sp> b;
    const double d = b.eps() * b.L, Ks = b.k_s * b.A;
    b.s.p.x(comp, 1) += S(d);
    b.s.compute_forces();
    CHECK(b.rel(b.s.p.f(comp, 1), -Ks * d) < test::tight<S>());
    // the shear force acts at the contact point, R from either centre: moments Ks d R
    const int m = D == 2 ? 0 : (comp == 1 ? 2 : 1);
    const double sign = comp == 1 ? 1.0 : -1.0;
    CHECK(b.rel(b.s.p.t(m, 0), sign * Ks * d * b.Ri) < test::tight<S>());
    CHECK(b.rel(b.s.p.t(m, 1), sign * Ks * d * b.Rj) < test::tight<S>());
    const auto& st = b.bf().b.state[0];
    const auto dfm = parallel_bond<Sp>::deform_chord(st, b.s.p.chord(0, 1), b.s.p.q.col(0), b.s.p.q.col(1));
    CHECK(b.rel(parallel_bond<Sp>::stresses(st, dfm, {}).tau, Ks * d / b.A) < test::tight<S>());
  }
}

TEMPLATE_TEST_CASE_SIG("parallel_bond: unequal radii put the contact point at R_i, the moments in proportion",
                       "[laws][bpm]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  single_bond<Sp> b(1.2e-3, 0.8e-3);
  const double th = b.eps(), Ks = b.k_s * b.A, Kb = b.k_n * b.I, li = b.Ri, lj = b.Rj;
  b.turn(0, th);
  b.s.compute_forces();
  const int m = D == 2 ? 0 : 2;
  // u_s = l_i th: m_i = -(K_s l_i^2 + K_b) th, m_j = -(K_s l_i l_j - K_b) th
  CHECK(b.rel(b.s.p.t(m, 0), -(Ks * li * li + Kb) * th) < test::tight<S>());
  CHECK(b.rel(b.s.p.t(m, 1), -(Ks * li * lj - Kb) * th) < test::tight<S>());
  CHECK(b.rel(b.s.p.f(1, 1), Ks * li * th) < test::tight<S>());
}

TEMPLATE_TEST_CASE("parallel_bond: twist gives the twisting spring k_s J", "[laws][bpm]", float, double) {
  using S = TestType;
  using Sp = space<3, S>;
  single_bond<Sp> b;
  const double th = b.eps(), Mt = b.k_s * b.J * th;
  b.turn(1, th, Eigen::Vector3d::UnitX());
  b.s.compute_forces();
  CHECK(b.rel(b.s.p.t(0, 1), -Mt) < test::tight<S>());
  CHECK(b.rel(b.s.p.t(0, 0), Mt) < test::tight<S>());
  CHECK(b.s.p.f.norm() < test::tight<S>() * Mt / b.L);
  const auto& st = b.bf().b.state[0];
  const auto dfm = parallel_bond<Sp>::deform_chord(st, b.s.p.chord(0, 1), b.s.p.q.col(0), b.s.p.q.col(1));
  CHECK(b.rel(parallel_bond<Sp>::stresses(st, dfm, {}).tau, Mt * b.Rb / b.J) < test::tight<S>());
}

TEMPLATE_TEST_CASE_SIG("parallel_bond: breaks in tension at sigma = sigma_f", "[laws][bpm][failure]",
                       ((int D), D), 2, 3) {
  using Sp = space<D, double>;
  const double sigma_f = 5e6;
  for (double r : {0.98, 1.02}) {
    single_bond<Sp, max_tensile_stress<double>> probe(1e-3, 1e-3, max_tensile_stress<double>(sigma_f));
    const double d = r * sigma_f / probe.k_n;  // sigma = k_n delta
    probe.s.p.x(0, 1) += d;
    probe.s.compute_forces();
    CHECK(probe.bf().broken_count() == (r < 1 ? 0 : 1));
  }
}

TEST_CASE("parallel_bond: bad parameters name the value and the limit", "[laws][bpm][errors]") {
  using Sp = space<3, double>;
  CHECK_THROWS_WITH(parallel_bond<Sp>(0.0, 0.5, 2.5), Catch::Contains("E_c (Pa) = 0") && Catch::Contains("> 0"));
  CHECK_THROWS_WITH(parallel_bond<Sp>(-1.0, 0.5, 2.5), Catch::Contains("E_c (Pa) = -1"));
  CHECK_THROWS_WITH(parallel_bond<Sp>(2e9, 0.0, 2.5), Catch::Contains("lambda = 0"));
  CHECK_THROWS_WITH(parallel_bond<Sp>(2e9, -0.5, 2.5), Catch::Contains("lambda = -0.5"));
  CHECK_THROWS_WITH(parallel_bond<Sp>(2e9, 0.5, 0.0), Catch::Contains("k_n / k_s = 0"));
  particles<Sp> p;
  p.add(vec<Sp>(0, 0, 0), 0.3e-3, 1500);
  p.add(vec<Sp>(0.5e-3, 0, 0), 1e-3, 1500);  // the small one inside the large one
  p.add(vec<Sp>(0.5e-3, 0, 0), 1e-3, 1500);  // coincident with 1
  bonds<Sp, parallel_bond<Sp>> b;
  const parallel_bond<Sp> law(2e9, 0.5, 2.5);
  CHECK_THROWS_WITH(b.add(law, p, 0, 1), Catch::Contains("at l_i = -") && Catch::Contains("(0, L0 = 5e-04)"));
  CHECK_THROWS_WITH(b.add(law, p, 1, 2), Catch::Contains("rest length L0 = 0"));
}

TEMPLATE_TEST_CASE_SIG("parallel_bond: the rest tangent from linear_deformation is the finite-difference tangent",
                       "[laws][bpm]", ((int D), D), 2, 3) {
  using Sp = space<D, double>;
  test::lattice_cluster<Sp> c(4, 3, 3, 2e-3, 1500, 21, 0.15);
  if constexpr (D == 3)  // reference orientations that are not the identity: the frames r_i matter
    for (beamdem::index_t i = 0; i < c.p.size(); ++i)
      c.p.set_orientation(i, test::turned<Sp>(0.4 + 0.3 * i, Eigen::Vector3d(1, -0.5 * i, 2)));
  bond_forces<parallel_bond<Sp>> bf(parallel_bond<Sp>(2e9, 0.8, 2.5));
  bf.connect(c.p, c.pairs);
  std::int64_t n = 0;
  const auto dof = free_dofs(c.p, n);
  const Eigen::MatrixXd K = Eigen::MatrixXd(linear_bond_tangent(c.p, bf.b, dof, n));
  const Eigen::MatrixXd Kfd = Eigen::MatrixXd(bond_tangent(c.p, bf.b, dof, n));
  const double diff = (K - Kfd).norm() / K.norm();
  INFO(n << " dofs: ||K - K_fd|| / ||K|| = " << diff);
  CHECK(diff < 1e-8);
}
