// The diametral compression scene on its direct quasi-static path (solver_kind::direct,
// integrate/direct_static.hpp), 2D and 3D, with and without a hole: the equilibrium it
// reaches holds the conservation laws to Newton's precision (net force of the platens
// zero, Clapeyron's theorem U = F delta for the linear elastic body), and it is the
// equilibrium FIRE reaches (load, centre stress), to FIRE's residual.
#include "test_support.hpp"

#include <beamdem/scenes/diametral_compression.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace beamdem;

namespace {
diametral_compression_options small(long n, double lambda) {
  diametral_compression_options o;
  o.particles = static_cast<long>(n * std::max(0.5, test::scale())) + 300;
  o.lambda = lambda;
  return o;
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("diametral_compression: the direct solver reaches FIRE's equilibrium, to Newton precision",
                       "[scenes][diametral][direct]", ((int D), D), 2, 3) {
  using Sp = space<D, double>;
  const double lambda = GENERATE(0.0, 0.4);
  auto o = small(D == 2 ? 3000 : 2000, lambda);
  if (D == 3) o.phi = 0.6;  // a small tablet jams before 0.64 (the main job steps down too)
  o.tolerance = 1e-8;  // above the round-off floor of the residual (~1e-9 in 2D)
  o.solver = diametral_compression_options::solver_kind::direct;
  diametral_compression<Sp> direct(o);
  const auto rd = direct.solve();
  INFO("lambda " << lambda << ": direct F " << rd.F << ", balance " << rd.balance << ", residual " << rd.residual
                 << ", U / work " << rd.elastic_energy / rd.work << ", " << rd.steps << " iterations, dofs "
                 << direct.direct_report().dofs << ", floating " << direct.direct_report().floating);
  CHECK(rd.residual <= 1e-8);
  CHECK(rd.balance <= 1e-7);  // the net force on a body at rest
  CHECK(std::abs(rd.elastic_energy / rd.work - 1) < 1e-4);  // Clapeyron; strain 1e-5 sets the nonlinearity
  CHECK(rd.steps <= 6);

  o.tolerance = 1e-6;
  o.solver = diametral_compression_options::solver_kind::fire;
  diametral_compression<Sp> fire(o);
  const auto rf = fire.solve();
  INFO("FIRE F " << rf.F << ", residual " << rf.residual << ", " << rf.steps << " steps");
  CHECK(rf.F == Approx(rd.F).epsilon(1e-3));
  // the same field: the halo stress at the centre (or at P0 with the hole)
  const double R = o.R, a = lambda * R;
  const halo_shape shape{lambda > 0 ? 0.3 * a : 0.2 * R, 0.8 * o.h};
  typename Sp::vector at = Sp::vector::Zero();
  if (lambda > 0) at(0) = typename Sp::scalar(a + 0.15 * a);
  const auto sd = direct.halo(shape).at(at), sf = fire.halo(shape).at(at);
  INFO("sigma_yy direct " << sd.stress(1, 1) / direct.stress_unit(rd.F) << " FIRE " << sf.stress(1, 1) / fire.stress_unit(rf.F));
  CHECK(sd.stress(1, 1) / direct.stress_unit(rd.F) ==
        Approx(sf.stress(1, 1) / fire.stress_unit(rf.F)).epsilon(5e-3));
}

// In float, positions 2 cm from the centre carry 1e-9 m of round-off, a fifth of a bond's
// extension at strain 1e-5: single precision needs strain 1e-2 (docs/accuracy-vs-cost.md,
// "Float against double"), where FIRE reaches 3e-3.
TEST_CASE("diametral_compression: the direct solver in single precision reaches FIRE's float tolerance",
          "[scenes][diametral][direct]") {
  using Sp = space<2, float>;
  auto o = small(3000, 0);
  o.strain = 1e-2;
  o.tolerance = 3e-3;
  o.solver = diametral_compression_options::solver_kind::direct;
  diametral_compression<Sp> t(o);
  const auto r = t.solve();
  INFO("F " << r.F << ", balance " << r.balance << ", residual " << r.residual << ", " << r.steps << " iterations");
  CHECK(r.residual <= 3e-3);
  CHECK(r.balance <= 5e-3);
  CHECK(std::abs(r.elastic_energy / r.work - 1) < 2e-2);  // geometric nonlinearity ~ strain
}
