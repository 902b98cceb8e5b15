// The cohesive beam against the closed-form Euler-Bernoulli beam: each generalised
// force of a single beam under a small perturbation of one degree of freedom.
#include "beam_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

using namespace beamdem;
using beamdem::test::section;
using beamdem::test::vec;

namespace {

template <class Sp>
struct single_beam {
  using S = typename Sp::scalar;
  using law_t = cohesive_beam<Sp>;
  static constexpr double R = 1e-3, E = 2e9, r_mu = 0.5, nu = 0.3;
  static constexpr double L = 2 * R;
  scene<Sp, bond_forces<law_t>> s{particles<Sp>{}, bond_forces<law_t>(law_t(S(E), S(r_mu), S(nu)))};
  section sec{r_mu * R};
  double G = E / (2 * (1 + nu));

  single_beam() {
    s.p.add(vec<Sp>(0.3 * R, -0.2 * R, 0.1 * R), S(R), S(1500));
    s.p.add(vec<Sp>(0.3 * R + L, -0.2 * R, 0.1 * R), S(R), S(1500));
    s.template get<bond_forces<law_t>>().connect(s.p, {{0, 1}});
    s.compute_forces();
  }
  /// Relative difference of a computed value from its closed form.
  static double rel(double got, double expected) { return std::abs(got - expected) / std::abs(expected); }
  double eps() const { return sizeof(S) == 4 ? 1e-3 : 1e-6; }
};

}  // namespace

TEMPLATE_TEST_CASE_SIG("cohesive_beam: unloaded beam carries no load", "[laws]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  single_beam<Sp> b;
  CHECK(b.s.p.f.norm() == 0);
  CHECK(b.s.p.t.norm() == 0);
}

TEMPLATE_TEST_CASE_SIG("cohesive_beam: axial stretch gives E S / L", "[laws]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  single_beam<Sp> b;
  const double d = b.eps() * b.L;
  b.s.p.x(0, 1) += S(d);
  b.s.compute_forces();
  const double k = b.E * b.sec.S / b.L;
  CHECK(b.rel(-b.s.p.f(0, 1), k * d) < test::tight<S>());
  CHECK(b.rel(b.s.p.f(0, 0), k * d) < test::tight<S>());
  CHECK(std::abs(b.s.p.f(1, 1)) < test::tight<S>() * k * d);
  CHECK(b.s.p.t.norm() < test::tight<S>() * k * d * b.L);
}

TEMPLATE_TEST_CASE_SIG("cohesive_beam: end rotation gives 4EI/L, 2EI/L and 6EI/L^2", "[laws]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  const double EI = single_beam<Sp>::E * section(single_beam<Sp>::r_mu * single_beam<Sp>::R).I;
  const double L = single_beam<Sp>::L;
  // rotation of end i about z (in-plane bending), and in 3D about y (out-of-plane)
  for (int axis = 2; axis >= (D == 3 ? 1 : 2); --axis) {
    single_beam<Sp> b;
    const double th = b.eps();
    Eigen::Vector3d ax = Eigen::Vector3d::Zero();
    ax(axis) = 1;
    b.s.p.set_orientation(0, test::turned<Sp>(th, ax));
    b.s.compute_forces();
    const int mcomp = D == 2 ? 0 : axis;
    const int fcomp = axis == 2 ? 1 : 2;  // shear direction: y for bending about z, z for y
    const double sign = axis == 2 ? 1.0 : -1.0;
    CHECK(b.rel(b.s.p.t(mcomp, 0), -4 * EI / L * th) < test::tight<S>());
    CHECK(b.rel(b.s.p.t(mcomp, 1), -2 * EI / L * th) < test::tight<S>());
    // shear force on j: (m_i + m_j) / L = 6 EI theta / L^2, pushing j along +y for a +z turn
    CHECK(b.rel(b.s.p.f(fcomp, 1), sign * 6 * EI / (L * L) * th) < test::tight<S>());
    CHECK(b.rel(b.s.p.f(fcomp, 0), -sign * 6 * EI / (L * L) * th) < test::tight<S>());
  }
}

TEMPLATE_TEST_CASE_SIG("cohesive_beam: transverse offset gives 12EI/L^3 and 6EI/L^2", "[laws]", BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  for (int comp = 1; comp < D; ++comp) {
    single_beam<Sp> b;
    const double EI = b.E * b.sec.I, L = b.L;
    const double d = b.eps() * L;
    b.s.p.x(comp, 1) += S(d);
    b.s.compute_forces();
    CHECK(b.rel(b.s.p.f(comp, 1), -12 * EI / (L * L * L) * d) < test::tight<S>());
    // both end moments 6 EI d / L^2 about the axis normal to the bending plane
    const int mcomp = D == 2 ? 0 : (comp == 1 ? 2 : 1);
    const double sign = comp == 1 ? 1.0 : -1.0;
    CHECK(b.rel(b.s.p.t(mcomp, 0), sign * 6 * EI / (L * L) * d) < test::tight<S>());
    CHECK(b.rel(b.s.p.t(mcomp, 1), sign * 6 * EI / (L * L) * d) < test::tight<S>());
  }
}

TEMPLATE_TEST_CASE("cohesive_beam: torsion gives G J / L", "[laws]", float, double) {
  using S = TestType;
  using Sp = space<3, S>;
  single_beam<Sp> b;
  const double th = b.eps();
  b.s.p.set_orientation(1, test::turned<Sp>(th, Eigen::Vector3d::UnitX()));
  b.s.compute_forces();
  const double kt = b.G * b.sec.J / b.L;
  CHECK(b.rel(b.s.p.t(0, 1), -kt * th) < test::tight<S>());
  CHECK(b.rel(b.s.p.t(0, 0), kt * th) < test::tight<S>());
  CHECK(b.s.p.f.norm() < test::tight<S>() * kt * th / b.L);
}

TEST_CASE("cohesive_beam: bad parameters name the value and the limit", "[laws][errors]") {
  using Sp = space<3, double>;
  CHECK_THROWS_WITH(cohesive_beam<Sp>(2e9, 0.0), Catch::Contains("r_mu = 0") && Catch::Contains("> 0"));
  CHECK_THROWS_WITH(cohesive_beam<Sp>(2e9, -0.5), Catch::Contains("r_mu = -0.5"));
  CHECK_THROWS_WITH(cohesive_beam<Sp>(0.0, 0.5), Catch::Contains("E_mu (Pa) = 0"));
  CHECK_THROWS_WITH(cohesive_beam<Sp>(-1.0, 0.5), Catch::Contains("E_mu (Pa) = -1"));
  CHECK_THROWS_WITH(cohesive_beam<Sp>(2e9, 0.5, 0.7), Catch::Contains("nu_mu = 0.7") && Catch::Contains("(-1, 0.5]"));
}

TEST_CASE("bonds: a bond to itself or to a missing particle is an error", "[core][errors]") {
  using Sp = space<2, double>;
  particles<Sp> p;
  p.add(vec<Sp>(0, 0), 1e-3, 1500);
  p.add(vec<Sp>(2e-3, 0), 1e-3, 1500);
  cohesive_beam<Sp> law(2e9, 0.5);
  bonds<Sp, cohesive_beam<Sp>> b;
  CHECK_THROWS_WITH(b.add(law, p, 1, 1), Catch::Contains("to itself") && Catch::Contains("i = j = 1"));
  CHECK_THROWS_WITH(b.add(law, p, 0, 2), Catch::Contains("bond end j = 2") && Catch::Contains("[0, 2)"));
  CHECK_THROWS_WITH(b.add(law, p, -1, 0), Catch::Contains("bond end i = -1"));
  CHECK(b.size() == 0);  // nothing half-added
}

TEST_CASE("particles: non-positive radius, density or mass is an error", "[core][errors]") {
  using Sp = space<3, double>;
  particles<Sp> p;
  CHECK_THROWS_WITH(p.add(vec<Sp>(0, 0, 0), -1e-3, 1500), Catch::Contains("radius R = -0.001") && Catch::Contains("> 0"));
  CHECK_THROWS_WITH(p.add(vec<Sp>(0, 0, 0), 0.0, 1500), Catch::Contains("radius R = 0"));
  CHECK_THROWS_WITH(p.add(vec<Sp>(0, 0, 0), 1e-3, -5), Catch::Contains("density rho = -5"));
  CHECK(p.size() == 0);
  p.add(vec<Sp>(0, 0, 0), 1e-3, 1500);
  CHECK_THROWS_WITH(p.set_mass(0, 0.0, 1.0), Catch::Contains("mass m (kg) = 0"));
  CHECK_THROWS_WITH(p.set_mass(0, 1.0, -2.0), Catch::Contains("inertia I (kg m^2) = -2"));
  CHECK_THROWS_WITH(p.set_mass(3, 1.0, 1.0), Catch::Contains("particle index i = 3"));
}
