// Bit-identical results for 1 and 2 OpenMP threads: the bond loop writes per-bond loads
// and the particle loop gathers them in a fixed order, so no sum depends on the schedule.
#include "beam_fixtures.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>
#include <cstring>
#if defined(_OPENMP)
#include <omp.h>
#endif

using namespace beamdem;

TEMPLATE_TEST_CASE_SIG("scene: 1 and 2 threads give bit-identical states", "[scene][openmp]", BEAMDEM_ALL_SPACES) {
#if !defined(_OPENMP)
  SKIP("built without OpenMP");
#else
  using Sp = space<D, S>;
  using law = cohesive_beam<Sp>;
  using sc = scene<Sp, bond_forces<law>, rayleigh_damping<Sp>, gravity<Sp>>;
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    // above detail::parallel_threshold particles, so both loops really run on 2 threads
    test::lattice_cluster<Sp> c(D == 2 ? 80 : 18, D == 2 ? 70 : 18, 14, 2e-3, 1500, 4, 0.15);
    typename Sp::vector g = Sp::vector::Zero();
    g(1) = S(-9.81);
    sc s{c.p, bond_forces<law>(law(S(2e9), S(0.5))), rayleigh_damping<Sp>(S(50), S(1e-8)), gravity<Sp>(g)};
    s.template get<bond_forces<law>>().connect(s.p, c.pairs);
    for (beamdem::index_t i = 0; i < s.p.size(); ++i) s.p.v(0, i) = S(0.01 * std::sin(double(i)));
    velocity_verlet vv(s, S(0.5) * s.critical_dt());
    vv.run(200);
    return std::pair{s.p, s.total_energy()};
  };
  const auto [a, ea] = run(1);
  const auto [b, eb] = run(2);
  omp_set_num_threads(2);
  REQUIRE(a.size() == b.size());
  CHECK(std::memcmp(a.x.data(), b.x.data(), sizeof(S) * a.x.size()) == 0);
  CHECK(std::memcmp(a.v.data(), b.v.data(), sizeof(S) * a.v.size()) == 0);
  CHECK(std::memcmp(a.q.data(), b.q.data(), sizeof(S) * a.q.size()) == 0);
  CHECK(std::memcmp(a.w.data(), b.w.data(), sizeof(S) * a.w.size()) == 0);
  CHECK(std::memcmp(&ea, &eb, sizeof(S)) == 0);
#endif
}
