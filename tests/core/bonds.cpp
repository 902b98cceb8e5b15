// Bond lists: a pair bonded twice (in either order) is refused with both bonds named,
// since it would add the beam's stiffness again (core/bonds.hpp); the index type lives beside POSIX index().
#include "beam_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <strings.h>  // POSIX index(): beamdem's index type must not collide with it

using namespace beamdem;

TEMPLATE_TEST_CASE_SIG("bonds: a repeated or reversed pair is refused, naming both bonds", "[core][bonds][errors]",
                       BEAMDEM_ALL_SPACES) {
  using Sp = space<D, S>;
  using law = cohesive_beam<Sp>;
  particles<Sp> p;
  for (int i = 0; i < 4; ++i) p.add(test::vec<Sp>(2e-3 * i, 0.3e-3 * (i % 2), 0), S(1e-3), 1500);
  const law l(S(2e9), S(0.5));
  {
    bonds<Sp, law> b;
    CHECK_THROWS_WITH(b.add_all(l, p, {{0, 1}, {1, 2}, {0, 1}}),
                      Catch::Contains("bond 2 (0, 1) duplicates bond 0 (0, 1)") && Catch::Contains("bonded once"));
  }
  {
    bonds<Sp, law> b;
    CHECK_THROWS_WITH(b.add_all(l, p, {{2, 3}, {0, 1}, {3, 2}}), Catch::Contains("bond 2 (3, 2) duplicates bond 0 (2, 3)"));
  }
  {
    // added one by one: refused when the adjacency is built (scene::prepare builds it too)
    bonds<Sp, law> b;
    b.add(l, p, 1, 2);
    b.add(l, p, 2, 3);
    b.add(l, p, 2, 1);
    CHECK_THROWS_WITH(b.build_adjacency(p.size()), Catch::Contains("bond 2 (2, 1) duplicates bond 0 (1, 2)"));
    bond_forces<law> bf(l, b);
    scene<Sp, bond_forces<law>> s{p, bf};
    CHECK_THROWS_WITH(s.compute_forces(), Catch::Contains("duplicates bond 0 (1, 2)"));
  }
  {
    // a clean list: one beam per pair, so the axial force of a stretch delta is k_n delta
    // with k_n = E_mu pi a^2 / L0 (a = r_mu (R_i + R_j) / 2), not two or three times it
    bond_forces<law> bf(l);
    CHECK_NOTHROW(bf.connect(p, {{0, 1}, {1, 2}, {2, 3}}));
    scene<Sp, bond_forces<law>> s{p, bf};
    const double L0 = double((p.x.col(1) - p.x.col(0)).norm());
    const typename Sp::vector n = (p.x.col(1) - p.x.col(0)).normalized();
    const double delta = 1e-3 * L0;
    s.p.x.col(0) -= S(delta) * n;  // stretches bond (0, 1) only, along its axis
    s.compute_forces();
    const test::section sec(0.5 * 1e-3);
    const double kn = 2e9 * sec.S / L0;
    CHECK(std::abs(double(s.p.f.col(0).dot(n)) - kn * delta) < 1e-3 * kn * delta);
  }
}

TEST_CASE("bonds: the index type does not collide with POSIX index() under using namespace beamdem", "[core][bonds]") {
  // were the type still beamdem::index, this call would be ambiguous and not compile
  const char* s = "beamdem";
  CHECK(index(s, 'm') == s + 3);
  const index_t i = 2;
  CHECK(i == 2);
}
