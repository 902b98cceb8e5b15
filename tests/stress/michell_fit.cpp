// Michell fit (stress/michell_fit.hpp): its basis is an elastic field that is traction-free
// on the hole (checked by finite differences, not by its own algebra); it recovers the
// Kirsch solution exactly, the ring's K0, K1 and the Hondros centre stresses to its
// truncation, from closed-form bin integrals and from Zhou-like tensors on a lattice in 2D
// and in a 3D slab; bad input fails with the value and the limit.
#include "test_support.hpp"

#include <beamdem/analytic/brazilian_disc.hpp>
#include <beamdem/analytic/ring.hpp>
#include <beamdem/packing/domain.hpp>
#include <beamdem/stress/michell_fit.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

using namespace beamdem;

namespace {

const double pi = std::numbers::pi;

/// Kirsch: infinite plate, hole of radius a, uniaxial far-field tension s along x.
analytic::plane_stress<double> kirsch(double s, double a, double x, double y) {
  const double r = std::hypot(x, y), th = std::atan2(y, x), t2 = a * a / (r * r), t4 = t2 * t2;
  const double c = std::cos(2 * th), sn = std::sin(2 * th);
  const double rr = s / 2 * (1 - t2) + s / 2 * (1 - 4 * t2 + 3 * t4) * c;
  const double tt = s / 2 * (1 + t2) - s / 2 * (1 + 3 * t4) * c;
  const double rt = -s / 2 * (1 + 2 * t2 - 3 * t4) * sn;
  return analytic::from_polar(rr, tt, rt, th);
}

/// A lattice of "particles" with spacing d over the annulus a <= r < r_max, each with the
/// tensor of its cell: M = sigma(x) d^2 t (2D) or d^3 (3D, layers z = (k + 1/2) d).
template <int D>
void lattice(double a, double r_max, double d, double zmax, const std::function<analytic::plane_stress<double>(double, double)>& f,
             particles<space<D, double>>& p, std::vector<stress_tensor<D>>& M, double t = 1) {
  using V = typename space<D, double>::vector;
  const int n = static_cast<int>(std::ceil(r_max / d));
  const int nz = D == 3 ? std::max(1, static_cast<int>(std::lround(2 * zmax / d))) : 1;
  std::vector<V> pos;
  for (int kz = 0; kz < nz; ++kz)
    for (int i = -n; i <= n; ++i)
      for (int j = -n; j <= n; ++j) {
        const double x = (i + 0.5) * d, y = (j + 0.5) * d, r = std::hypot(x, y);
        if (r < a || r >= r_max) continue;
        V c = V::Zero();
        c(0) = x, c(1) = y;
        if constexpr (D == 3) c(2) = -zmax + (kz + 0.5) * d;
        pos.push_back(c);
      }
  // resize once, then set (add() re-allocates every column per call: O(N^2))
  const auto first = p.size();
  p.resize(first + static_cast<beamdem::index_t>(pos.size()));
  for (std::size_t k = 0; k < pos.size(); ++k) {
    p.set(first + static_cast<beamdem::index_t>(k), pos[k], 0.4 * d, 1000);
    const auto s = f(pos[k](0), pos[k](1));
    stress_tensor<D> m = stress_tensor<D>::Zero();
    m(0, 0) = s.xx, m(1, 1) = s.yy, m(0, 1) = m(1, 0) = s.xy;
    M.push_back(m * (D == 3 ? d * d * d : d * d * t));
  }
}

}  // namespace

TEST_CASE("michell_fit: every basis field is plane elastic and traction-free on the hole", "[stress][michell_fit]") {
  const double a = 0.3, r_out = 0.6;
  const michell_field f(a, r_out, 6);
  const double e = 1e-5;
  for (int k = 0; k < f.unknowns(); ++k) {
    // traction-free on r = a
    for (double th : {0.0, 0.3, 1.1, 2.0, 4.0}) {
      const auto b = f.basis(k, a, th);
      CHECK(std::abs(b[0]) < 1e-12);
      CHECK(std::abs(b[2]) < 1e-12);
    }
    // equilibrium in polar form and compatibility (trace harmonic), by central differences
    auto cart = [&](double x, double y) {
      const double r = std::hypot(x, y), th = std::atan2(y, x);
      const auto b = f.basis(k, r, th);
      return analytic::from_polar(b[0], b[1], b[2], th);
    };
    for (const auto& [x, y] : {std::pair{0.35, 0.1}, std::pair{-0.2, 0.4}, std::pair{0.1, -0.5}}) {
      const auto px = cart(x + e, y), mx = cart(x - e, y), py = cart(x, y + e), my = cart(x, y - e);
      const double xx_x = (px.xx - mx.xx) / (2 * e), xy_y = (py.xy - my.xy) / (2 * e);
      const double xy_x = (px.xy - mx.xy) / (2 * e), yy_y = (py.yy - my.yy) / (2 * e);
      CHECK(std::abs(xx_x + xy_y) < 1e-6 * (std::abs(xx_x) + std::abs(xy_y) + 1));
      CHECK(std::abs(xy_x + yy_y) < 1e-6 * (std::abs(xy_x) + std::abs(yy_y) + 1));
      const double e2 = 1e-4;
      auto tr = [&](double u, double v) {
        const auto s = cart(u, v);
        return s.xx + s.yy;
      };
      const double dxx = (tr(x + e2, y) + tr(x - e2, y) - 2 * tr(x, y)) / (e2 * e2);
      const double dyy = (tr(x, y + e2) + tr(x, y - e2) - 2 * tr(x, y)) / (e2 * e2);
      CHECK(std::abs(dxx + dyy) < 1e-4 * (std::abs(dxx) + std::abs(dyy) + 1));
    }
  }
}

TEST_CASE("michell_fit: the Kirsch field is recovered exactly from its bin integrals", "[stress][michell_fit]") {
  const double a = 0.2, s = 3.0;
  michell_fit_options o;
  o.outer_radius = 0.5, o.modes = 3;
  const auto f = fit_michell_field([&](double x, double y) { return kirsch(s, a, x, y); }, 1.0, a, o, 6, 64);
  CHECK(f.edge_hoop(pi / 2) == Approx(3 * s).epsilon(1e-10));  // the classic factor 3
  CHECK(f.edge_hoop(0) == Approx(-s).epsilon(1e-10));
  CHECK(f.misfit < 1e-10);
  const auto k = kirsch(s, a, 0.3, 0.25), g = f.stress(0.3, 0.25);
  CHECK(g.xx == Approx(k.xx).epsilon(1e-10));
  CHECK(g.yy == Approx(k.yy).epsilon(1e-10));
  CHECK(g.xy == Approx(k.xy).epsilon(1e-10));
}

TEST_CASE("michell_fit: the ring's K0, K1 to the fit's truncation", "[stress][michell_fit]") {
  for (const double lambda : {0.2, 0.3, 0.4, 0.5}) {
    const analytic::ring<double> ring(1.0, 1.0, pi, lambda);
    const auto scf = ring.scf();
    const auto f = fit_michell_field(ring, 1.0, lambda, michell_fit_options{});  // the defaults: 8 modes
    CHECK(f.edge_hoop(0) == Approx(scf.K0).epsilon(1e-3));
    CHECK(-f.edge_hoop(pi / 2) == Approx(scf.K1).epsilon(1e-3));
    // too few modes leave a visible bias: the test can fail
    michell_fit_options two;
    two.modes = 1;
    const auto g = fit_michell_field(ring, 1.0, lambda, two);
    CHECK(std::abs(g.edge_hoop(0) / scf.K0 - 1) > 1e-3);
  }
}

TEST_CASE("michell_fit: the Hondros centre stresses of a solid disc", "[stress][michell_fit]") {
  // point loads and a loaded arc: the fit over r <= R / 2 reads the centre's -3 and +1
  // (arc: the closed form at the centre) to its truncation, 0.6^(2 modes) off the centre
  for (const double alpha : {0.0, 0.1}) {
    const analytic::brazilian_disc<double> disc(1.0, 1.0, pi, alpha);
    const auto c = disc.normalised_stress(0, 0);
    const auto f = fit_michell_field(disc, 1.0, 0.0, michell_fit_options{});
    CHECK(f.outer_radius() == Approx(0.6));
    CHECK(f.stress(0, 0).xx == Approx(c.xx).epsilon(1e-4));
    CHECK(f.stress(0, 0).yy == Approx(c.yy).epsilon(1e-4));
    CHECK(std::abs(f.stress(0, 0).xy) < 1e-8);
    // the centre holds only the n = 0 and n = 2 modes, which the bins separate from the
    // others exactly, so even one mode reads it; off the centre the modes above 2 N count
    michell_fit_options one;
    one.modes = 1;
    CHECK(fit_michell_field(disc, 1.0, 0.0, one).stress(0, 0).xx == Approx(c.xx).epsilon(1e-4));
    const auto q = disc.normalised_stress(0.3, 0.2);
    CHECK(f.stress(0.3, 0.2).xx == Approx(q.xx).epsilon(1e-4));
    CHECK(std::abs(fit_michell_field(disc, 1.0, 0.0, one).stress(0.3, 0.2).xx / q.xx - 1) > 1e-3);
  }
  // Zhou-like tensors of the point-load field on a lattice over r < 0.7 (bins to 0.6)
  using Sp = space<2, double>;
  const analytic::brazilian_disc<double> disc(1.0, 1.0, pi);
  const cylinder<Sp> body(1.0);
  particles<Sp> p;
  std::vector<stress_tensor<2>> M;
  lattice<2>(0.0, 0.7, 0.004, 0, [&](double x, double y) { return disc.normalised_stress(x, y); }, p, M);
  const auto f = fit_michell_field(body, p, M, michell_fit_options{});
  CHECK(f.stress(0, 0).xx == Approx(-3).epsilon(0.005));
  CHECK(f.stress(0, 0).yy == Approx(1).epsilon(0.01));
}

TEST_CASE("michell_fit: particles on a lattice, 2D and a 3D slab", "[stress][michell_fit]") {
  const double a = 0.25, s = 2.0, d = 0.004, t = 0.016;
  auto field = [&](double x, double y) { return kirsch(s, a, x, y); };
  michell_fit_options o;
  o.outer_radius = 0.5, o.modes = 3, o.thickness = t;
  {
    using Sp = space<2, double>;
    const cylinder<Sp> body(1.0, a);
    particles<Sp> p;
    std::vector<stress_tensor<2>> M;
    lattice<2>(a, 0.6, d, 0, field, p, M, t);
    const auto f = fit_michell_field(body, p, M, o);
    CHECK(f.particles > 10000);
    // bin membership of lattice cells is the only error: O(d / bin) at the bin edges
    CHECK(f.edge_hoop(pi / 2) == Approx(3 * s).epsilon(0.01));
    CHECK(f.edge_hoop(0) == Approx(-s).epsilon(0.02));
  }
  {
    using Sp = space<3, double>;
    const double h = 0.096;  // 12 layers of 0.008 at z = +-0.004, +-0.012, ...
    const cylinder<Sp> body(1.0, h, a);
    particles<Sp> p;
    std::vector<stress_tensor<3>> M;
    lattice<3>(a, 0.6, d * 2, 0.5 * h, field, p, M);
    // the slab |z| <= 0.016 holds the layers z = +-0.004, +-0.012; poison the rest with NaN
    o.height = 0.032;
    for (beamdem::index_t i = 0; i < p.size(); ++i)
      if (std::abs(p.x(2, i)) > 0.016) M[static_cast<std::size_t>(i)](0, 0) = std::numeric_limits<double>::quiet_NaN();
    const auto f = fit_michell_field(body, p, M, o);
    // 4 layers of d^3 cells over a 0.032 slab: the volume matches
    CHECK(f.edge_hoop(pi / 2) == Approx(3 * s).epsilon(0.02));
    CHECK(f.edge_hoop(0) == Approx(-s).epsilon(0.04));
    o.height = h;  // the whole height now takes in the poisoned layers
    CHECK_THROWS_WITH(fit_michell_field(body, p, M, o), Catch::Contains("not finite"));
  }
  {  // a region holding fewer particles than bins (here none) is refused, not fitted to zero
    using Sp = space<2, double>;
    const cylinder<Sp> body(1.0, a);
    particles<Sp> p;
    std::vector<stress_tensor<2>> M;
    lattice<2>(0.55, 0.6, d, 0, field, p, M, t);  // all outside r_out = 0.5
    CHECK_THROWS_WITH(fit_michell_field(body, p, M, o), Catch::Contains("0 particles in the fitted annulus") &&
                                                            Catch::Contains("too few for a fit"));
  }
}

TEST_CASE("michell_fit: bad input names the value and the limit", "[stress][michell_fit]") {
  using Sp2 = space<2, double>;
  using Sp3 = space<3, double>;
  particles<Sp2> p;
  std::vector<stress_tensor<2>> M;
  p.add(Sp2::vector(0.5, 0), 0.01, 1000);
  M.push_back(stress_tensor<2>::Zero());
  michell_fit_options o;
  // one particle for the 80 bins of the default region: refused (a fit would read its zeros)
  CHECK_THROWS_WITH(fit_michell_field(cylinder<Sp2>(1.0), p, M, o), Catch::Contains("1 particles in the fitted annulus"));
  const cylinder<Sp2> body(1.0, 0.3);
  o.outer_radius = 0.2;
  CHECK_THROWS_WITH(fit_michell_field(body, p, M, o), Catch::Contains("r_out = 0.2") && Catch::Contains("(0.3, 1)"));
  o.outer_radius = 1.2;
  CHECK_THROWS_WITH(fit_michell_field(body, p, M, o), Catch::Contains("r_out = 1.2"));
  o.outer_radius = 0, o.modes = 65;
  CHECK_THROWS_WITH(fit_michell_field(body, p, M, o), Catch::Contains("modes = 65") && Catch::Contains("[1, 64]"));
  o.modes = 0;
  std::vector<stress_tensor<2>> none;
  CHECK_THROWS_WITH(fit_michell_field(body, p, none, o), Catch::Contains("0 Zhou tensors for 1 particles"));
  particles<Sp3> p3;
  std::vector<stress_tensor<3>> M3{stress_tensor<3>::Zero()};
  p3.add(Sp3::vector(0.5, 0, 0), 0.01, 1000);
  const cylinder<Sp3> tab(1.0, 0.5, 0.3);
  CHECK_THROWS_WITH(fit_michell_field(tab, p3, M3, o), Catch::Contains("slab height h_h"));
  o.height = 0.6;
  CHECK_THROWS_WITH(fit_michell_field(tab, p3, M3, o), Catch::Contains("exceeds the body height"));
}
