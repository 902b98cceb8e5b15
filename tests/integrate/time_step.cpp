// The critical step estimate against the highest frequency measured by power iteration:
// the estimate must be safe (below the measured critical step) and not so pessimistic
// that 1.5x the estimate would still be stable.
#include "beam_fixtures.hpp"
#include "test_support.hpp"

#include <beamdem/integrate/time_step.hpp>
#include <catch2/catch.hpp>

using namespace beamdem;

TEMPLATE_TEST_CASE_SIG("critical_dt: the estimate is safe and within 1.5x of the measured step", "[integrate]",
                       ((int D), D), 2, 3) {
  using Sp = space<D, double>;
  using law = cohesive_beam<Sp>;
  for (double jitter : {0.05, 0.2}) {
    for (double r_mu : {0.3, 0.5, 1.0}) {
      test::lattice_cluster<Sp> c(D == 2 ? 20 : 8, D == 2 ? 20 : 8, 8, 2e-3, 1500, 3, jitter);
      scene<Sp, bond_forces<law>> s{c.p, bond_forces<law>(law(2e9, r_mu))};
      s.template get<bond_forces<law>>().connect(s.p, c.pairs);
      s.prepare();
      const double est = s.critical_dt();
      const auto m = measure_highest_frequency(s, 300);
      INFO("jitter " << jitter << " r_mu " << r_mu << ": estimate " << est << ", measured " << m.critical_dt
                     << ", ratio " << m.critical_dt / est);
      CHECK(est <= m.critical_dt);
      CHECK(m.critical_dt < 1.45 * est);
    }
  }
}
