// The critical step estimate against the highest frequency measured by power iteration,
// for both bond laws: the estimate must be safe (below the measured critical step) and
// not so pessimistic that 1.5x (parallel bond: 1.6x) the estimate would still be stable.
#include "beam_fixtures.hpp"
#include "test_support.hpp"

#include <beamdem/integrate/time_step.hpp>
#include <catch2/catch.hpp>

using namespace beamdem;

TEMPLATE_TEST_CASE_SIG("critical_dt: the estimate is safe and within 1.5x (beam), 1.6x (parallel bond) of the measured step", "[integrate]",
                       BEAMDEM_DIMS_AND_LAWS) {
  using Sp = space<D, double>;
  using law = typename Lw::template law<Sp>;
  // the bond radius: r_mu of the beam, lambda of the parallel bond (k_n / k_s = 2.5)
  for (double jitter : {0.05, 0.2}) {
    for (double r : {0.3, 0.5, 1.0}) {
      test::lattice_cluster<Sp> c(D == 2 ? 20 : 8, D == 2 ? 20 : 8, 8, 2e-3, 1500, 3, jitter);
      law l = [&] {
        if constexpr (std::is_same_v<Lw, test::beam_law>) return law(2e9, r);
        else return law(2e9, r, 2.5);
      }();
      scene<Sp, bond_forces<law>> s{c.p, bond_forces<law>(l)};
      s.template get<bond_forces<law>>().connect(s.p, c.pairs);
      s.prepare();
      const double est = s.critical_dt();
      const auto m = measure_highest_frequency(s, 300);
      INFO("jitter " << jitter << " radius " << r << ": estimate " << est << ", measured " << m.critical_dt
                     << ", ratio " << m.critical_dt / est);
      CHECK(est <= m.critical_dt);
      // the parallel bond's shear spring (k_s A, 0.4 of the normal one here) makes the
      // per-particle bound looser: measured 1.36 to 1.52 (2D, 3D), against 1.27 to 1.40 for the beam
      CHECK(m.critical_dt < (std::is_same_v<Lw, test::beam_law> ? 1.45 : 1.6) * est);
    }
  }
}
