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

// Sprung platens (options.platens = sprung): the zones are free, pulled through springs
// that spread their force as a uniform traction. Nothing is prescribed; the direct path
// takes the springs' stiffness into its tangent (2D; in 3D it refuses, and FIRE is checked). Both paths must reach one equilibrium,
// the conservation laws must hold with the springs' energy counted (U = F d_p, d_p the
// platens' displacement), and the zones must move by less than the platens (the springs
// stretch).
TEST_CASE("diametral_compression: sprung platens reach one equilibrium on both paths, Clapeyron with the springs",
          "[scenes][diametral][direct]") {
  using Sp = space<2, double>;
  auto o = small(3000, 0);
  o.platens = diametral_compression_options::platen_kind::sprung;
  o.tolerance = 1e-8;
  o.solver = diametral_compression_options::solver_kind::direct;
  diametral_compression<Sp> direct(o);
  const auto rd = direct.solve();
  INFO("direct F " << rd.F << ", balance " << rd.balance << ", residual " << rd.residual << ", U / work "
                   << rd.elastic_energy / rd.work << ", " << rd.steps << " iterations, floating "
                   << direct.direct_report().floating);
  CHECK(direct.sprung());
  CHECK(direct.platen_displacement() == Approx(2 * o.strain * o.R));
  CHECK(rd.residual <= 1e-8);
  CHECK(rd.balance <= 1e-7);
  CHECK(std::abs(rd.elastic_energy / rd.work - 1) < 1e-4);
  CHECK(rd.steps <= 6);
  // the springs hold the body: only the odd unbonded particle floats, not the tablet
  CHECK(direct.direct_report().floating < direct.get_scene().p.size() / 100);
  // the zone particles are free and moved towards the centre, by less than the platen
  const auto& s = direct.get_scene();
  const auto p0 = direct.reference_particles();
  double moved = 0;
  for (beamdem::index_t i = 0; i < s.p.size(); ++i) {
    if (s.p.group[static_cast<std::size_t>(i)] != direct.right_group) continue;
    CHECK_FALSE(s.p.is_prescribed(i));
    moved += double(p0.x(0, i) - s.p.x(0, i)) / double(direct.driven(direct.right_group));
  }
  CHECK(moved > 0.1 * direct.platen_displacement());
  CHECK(moved < direct.platen_displacement());

  o.tolerance = 1e-6;
  o.solver = diametral_compression_options::solver_kind::fire;
  diametral_compression<Sp> fire(o);
  const auto rf = fire.solve();  // several relax() chunks: the springs' rest must stay put
  INFO("FIRE F " << rf.F << ", residual " << rf.residual << ", " << rf.steps << " steps");
  CHECK(rf.F == Approx(rd.F).epsilon(1e-3));
  const halo_shape shape{0.2 * o.R, 0.8 * o.h};
  const auto sd = direct.halo(shape).at(Sp::vector::Zero()), sf = fire.halo(shape).at(Sp::vector::Zero());
  for (int c = 0; c < 2; ++c) {
    INFO("component " << c << ": direct " << sd.stress(c, c) / direct.stress_unit(rd.F) << ", FIRE "
                      << sf.stress(c, c) / fire.stress_unit(rf.F));
    CHECK(sd.stress(c, c) / direct.stress_unit(rd.F) == Approx(sf.stress(c, c) / fire.stress_unit(rf.F)).epsilon(5e-3));
  }
  // 3D: the springs leave the turn about the line through the zones free; the direct
  // path refuses it, naming the dimension
  auto o3 = small(500, 0);
  o3.phi = 0.6;
  o3.platens = diametral_compression_options::platen_kind::sprung;
  o3.solver = diametral_compression_options::solver_kind::direct;
  using tablet3 = diametral_compression<space<3, double>>;
  CHECK_THROWS_WITH(tablet3(o3), Catch::Contains("need dimension 2, not 3"));
  // ... and FIRE relaxes the 3D tablet under sprung platens to a checked equilibrium
  o3 = small(2000, 0);  // as the 3D direct test: smaller tablets jam before 0.6 at the sanitizer's scale
  o3.phi = 0.6;
  o3.platens = diametral_compression_options::platen_kind::sprung;
  o3.tolerance = 1e-6;
  tablet3 t3(o3);
  const auto r3 = t3.solve();
  INFO("3D FIRE F " << r3.F << ", balance " << r3.balance << ", residual " << r3.residual << ", U / work "
                    << r3.elastic_energy / r3.work << ", " << r3.steps << " steps");
  CHECK(r3.residual <= 1e-6);
  CHECK(r3.balance <= 5e-3);
  CHECK(std::abs(r3.elastic_energy / r3.work - 1) < 1e-3);
}
