// Tests of beamdem/analytic/brazilian_disc.hpp against mechanics: the Hondros/Flamant
// centre values, free rim, equilibrium of cut bodies, Hondros' published diameter
// formulas, the point-load limit of the arc load, and the halo average.
#include <beamdem/analytic/brazilian_disc.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "analytic/quadrature.hpp"
#include "test_support.hpp"

namespace {

using beamdem::analytic::brazilian_disc;
using beamdem::analytic::plane_stress;
constexpr double pi = std::numbers::pi;

using beamdem::test::gauss_legendre;

// Paper eq. (7), written out independently: sigma_xx, sigma_yy of the point-load disc [Pa].
double paper_sxx(double R, double h, double F, double x, double y) {
  const double b1 = (R - x) * (R - x) + y * y, b2 = (R + x) * (R + x) + y * y;
  return -2 * F / (pi * h) * (std::pow(R - x, 3) / (b1 * b1) + std::pow(R + x, 3) / (b2 * b2) - 1 / (2 * R));
}
double paper_syy(double R, double h, double F, double x, double y) {
  const double b1 = (R - x) * (R - x) + y * y, b2 = (R + x) * (R + x) + y * y;
  return -2 * F / (pi * h) * (y * y * (R - x) / (b1 * b1) + y * y * (R + x) / (b2 * b2) - 1 / (2 * R));
}

}  // namespace

TEST_CASE("Hondros centre values: sigma_xx* = -3, sigma_yy* = +1, loading axis x", "[analytic][disc]") {
  // The paper's tablet: R = 2 cm, h = 1.6 cm, a 1 kN load.
  const double R = 0.02, h = 0.016, F = 1000;
  const brazilian_disc<double> disc(R, h, F);
  const auto s = disc.stress(0, 0);
  const double p = F / (pi * R * h);
  CHECK(s.xx == Approx(-3 * p).epsilon(1e-14));
  CHECK(s.yy == Approx(p).epsilon(1e-14));
  CHECK(std::abs(s.xy) < 1e-12 * p);
  CHECK(disc.stress_unit() == Approx(p));
  // Along the loaded diameter sigma_yy is the uniform splitting tension p (Flamant pairs add
  // no sigma_yy on y = 0): the reason the test measures tensile strength.
  for (double x : {-0.9, -0.5, 0.3, 0.7, 0.99}) CHECK(disc.normalised_stress(x * R, 0).yy == Approx(1).epsilon(1e-12));
}

TEST_CASE("point-load disc agrees with the paper's eq. (7) and is symmetric", "[analytic][disc]") {
  const double R = 0.02, h = 0.016, F = 1000;
  const brazilian_disc<double> disc(R, h, F);
  const double p = disc.stress_unit();
  for (double x : {-0.8, -0.3, 0.0, 0.45, 0.9})
    for (double y : {-0.4, -0.1, 0.2, 0.4}) {
      const auto s = disc.stress(x * R, y * R);
      CHECK(s.xx == Approx(paper_sxx(R, h, F, x * R, y * R)).epsilon(1e-12).margin(1e-12 * p));
      CHECK(s.yy == Approx(paper_syy(R, h, F, x * R, y * R)).epsilon(1e-12).margin(1e-12 * p));
      // mirror symmetries about both axes: sigma_xy odd in x and in y
      const auto m = disc.stress(-x * R, y * R);
      CHECK(m.xx == Approx(s.xx).epsilon(1e-12));
      CHECK(m.xy == Approx(-s.xy).margin(1e-9 * disc.stress_unit()));
    }
}

TEST_CASE("rim is traction-free away from the loads; arcs carry the contact pressure", "[analytic][disc]") {
  const double R = 1.5, h = 0.3, F = 7;
  const brazilian_disc<double> point(R, h, F);
  double worst = 0;
  for (int i = 1; i < 360; ++i) {
    const double t = pi * i / 360.0;
    if (std::abs(std::sin(t)) < 0.02) continue;
    for (double th : {t, -t}) {
      const auto s = point.normalised_stress(R * std::cos(th), R * std::sin(th));
      worst = std::max({worst, std::abs(s.normal(th)), std::abs(s.shear(th))});
    }
  }
  CHECK(worst < 1e-10);

  const double alpha = 0.2;
  const brazilian_disc<double> arc(R, h, F, alpha);
  const double q_star = arc.contact_pressure() / arc.stress_unit();  // q / p = pi / (2 sin alpha)
  CHECK(q_star == Approx(pi / (2 * std::sin(alpha))));
  for (double th : {0.0, 0.1, -0.15, 0.19, pi - 0.1, pi + 0.05, 0.3, 1.0, pi / 2, 2.5, -2.0}) {
    const auto s = arc.normalised_stress(R * std::cos(th), R * std::sin(th));
    const bool loaded = std::abs(std::sin(th)) < std::sin(alpha);
    CHECK(s.normal(th) == Approx(loaded ? -q_star : 0.0).margin(1e-9));
    CHECK(s.shear(th) == Approx(0.0).margin(1e-9));
  }
}

TEST_CASE("cut bodies are in equilibrium: vertical sections carry F, horizontal ones nothing", "[analytic][disc]") {
  const double R = 0.02, h = 0.016, F = 1000;
  for (double alpha : {0.0, 0.25}) {
    const brazilian_disc<double> disc(R, h, F, alpha);
    for (double c : {0.0, 0.5, -0.8}) {  // section x = c R, normal x: resultant -F (compression)
      const double yl = R * std::sqrt(1 - c * c);
      const double fx = h * gauss_legendre([&](double y) { return disc.stress(c * R, y).xx; }, -yl, yl, 64);
      const double fy = h * gauss_legendre([&](double y) { return disc.stress(c * R, y).xy; }, -yl, yl, 64);
      CHECK(fx == Approx(-F).epsilon(1e-9));
      CHECK(std::abs(fy) < 1e-9 * F);
    }
    for (double c : {0.3, 0.7}) {  // section y = c R bounds a load-free cap: zero resultant
      const double xl = R * std::sqrt(1 - c * c);
      const double fy = h * gauss_legendre([&](double x) { return disc.stress(x, c * R).yy; }, -xl, xl, 64);
      const double fx = h * gauss_legendre([&](double x) { return disc.stress(x, c * R).xy; }, -xl, xl, 64);
      CHECK(std::abs(fy) < 1e-9 * F);
      CHECK(std::abs(fx) < 1e-9 * F);
    }
  }
}

TEST_CASE("Hondros arc load matches Hondros' published diameter formulas", "[analytic][disc]") {
  // Hondros (1959), radial pressure q over arcs 2 alpha; along the loaded diameter (our x axis)
  // and the perpendicular one (our y axis), with rho = r / R.
  const double R = 1, h = 1, F = 2.5;
  for (double alpha : {0.05, 0.2, 0.5}) {
    const brazilian_disc<double> disc(R, h, F, alpha);
    const double q = disc.contact_pressure(), k = 2 * q / pi;
    for (double rho : {0.0, 0.2, 0.5, 0.8, 0.95}) {
      const double r2 = rho * rho;
      const double a_load = (1 - r2) * std::sin(2 * alpha) / (1 - 2 * r2 * std::cos(2 * alpha) + r2 * r2);
      const double t_load = std::atan((1 + r2) / (1 - r2) * std::tan(alpha));
      const auto sl = disc.stress(rho * R, 0);
      CHECK(sl.xx == Approx(-k * (a_load + t_load)).epsilon(1e-11));  // sigma_r
      CHECK(sl.yy == Approx(k * (a_load - t_load)).epsilon(1e-11));   // sigma_theta
      const double a_perp = (1 - r2) * std::sin(2 * alpha) / (1 + 2 * r2 * std::cos(2 * alpha) + r2 * r2);
      const double t_perp = std::atan((1 - r2) / (1 + r2) * std::tan(alpha));
      const auto sp = disc.stress(0, rho * R);
      CHECK(sp.yy == Approx(k * (a_perp - t_perp)).margin(1e-11 * k));   // sigma_r
      CHECK(sp.xx == Approx(-k * (a_perp + t_perp)).epsilon(1e-11));     // sigma_theta
    }
  }
}

TEST_CASE("distributed load converges to the point load as alpha -> 0, like alpha^2", "[analytic][disc]") {
  const double R = 1, h = 1, F = pi;
  const brazilian_disc<double> point(R, h, F);
  auto gap = [&](double alpha) {
    const brazilian_disc<double> arc(R, h, F, alpha);
    double worst = 0;
    for (double x : {-0.7, -0.2, 0.0, 0.4, 0.8})
      for (double y : {-0.5, 0.0, 0.3, 0.6})
        worst = std::max(worst, (arc.normalised_stress(x, y) - point.normalised_stress(x, y)).max_abs());
    return worst;
  };
  const double g1 = gap(0.1), g2 = gap(0.01), g3 = gap(0.001);
  // the closest sample point is d = 0.2 R from a load: gap ~ (alpha R / d)^2 * (2 R / d) p
  CHECK(g1 < 2.0);
  CHECK(g2 < 2e-2);
  CHECK(g3 < 2e-4);
  CHECK(g2 / g1 == Approx(0.01).epsilon(0.2));  // second order in alpha
  CHECK(g3 / g2 == Approx(0.01).epsilon(0.05));
  // Hondros' centre values: sigma_yy = (2q/pi)(sin 2a - a), sigma_xx = -(2q/pi)(sin 2a + a) -> -3, +1
  const brazilian_disc<double> arc(R, h, F, 0.3);
  const double k = 2 * arc.contact_pressure() / pi;
  CHECK(arc.stress(0, 0).yy == Approx(k * (std::sin(0.6) - 0.3)).epsilon(1e-13));
  CHECK(arc.stress(0, 0).xx == Approx(-k * (std::sin(0.6) + 0.3)).epsilon(1e-13));
}

TEST_CASE("halo average: mean-value property, average-stress theorem, clipped area", "[analytic][disc][halo]") {
  const double R = 0.02, h = 0.016, F = 1000;
  const brazilian_disc<double> disc(R, h, F);
  const double p = disc.stress_unit();

  // sigma_xx + sigma_yy is harmonic: its mean over an unclipped disc is its centre value.
  for (auto [cx, cy, rh] : {std::array{0.0, 0.0, 0.08}, std::array{0.3, 0.2, 0.25}, std::array{-0.5, 0.4, 0.2}}) {
    const auto m = disc.halo(cx * R, cy * R, rh * R);
    const auto c = disc.stress(cx * R, cy * R);
    CHECK((m.stress.xx + m.stress.yy) / p == Approx((c.xx + c.yy) / p).epsilon(1e-9));
    CHECK(m.area == Approx(pi * rh * rh * R * R).epsilon(1e-10));
    // sigma_xx alone is not harmonic: the halo bias is real, and shrinks with the halo
    CHECK(std::abs(m.stress.xx - c.xx) > 1e-6 * p);
  }
  // A halo shrinking to a point reads the point value (bias ~ R_h^2).
  const auto c = disc.stress(0.4 * R, 0.3 * R);
  const double b1 = (disc.halo(0.4 * R, 0.3 * R, 0.02 * R).stress - c).max_abs();
  const double b2 = (disc.halo(0.4 * R, 0.3 * R, 0.01 * R).stress - c).max_abs();
  CHECK(b2 < 1e-3 * p);
  CHECK(b1 / b2 == Approx(4).epsilon(0.02));

  // Average-stress theorem: integral of sigma over the body = sum x (x) f of the boundary loads,
  // so over the whole disc mean sigma* = (-2, 0, 0); the halo swallows the disc and both loads.
  const auto all = disc.halo(0.3 * R, -0.1 * R, 2.5 * R, 1e-8);
  CHECK(all.area == Approx(pi * R * R).epsilon(1e-9));
  CHECK(all.stress.xx / p == Approx(-2).epsilon(1e-6));
  CHECK(std::abs(all.stress.yy / p) < 1e-6);
  CHECK(std::abs(all.stress.xy / p) < 1e-6);
  // Arc loads: traction -q n on |theta| <= alpha (and the opposite arc), so the integral of
  // sigma is -q R^2 h-free (2 alpha +- sin 2 alpha) and, with q / p = pi / (2 sin alpha),
  // mean sigma_xx* = -(2 alpha + sin 2 alpha) / (2 sin alpha), mean sigma_yy* = -(2 alpha - sin 2 alpha) / (2 sin alpha).
  const double alpha = 0.3;
  const brazilian_disc<double> arc(R, h, F, alpha);
  const auto all_arc = arc.halo(0.0, 0.2 * R, 2.5 * R, 1e-8);
  CHECK(all_arc.stress.xx / p == Approx(-(2 * alpha + std::sin(2 * alpha)) / (2 * std::sin(alpha))).epsilon(1e-6));
  CHECK(all_arc.stress.yy / p == Approx(-(2 * alpha - std::sin(2 * alpha)) / (2 * std::sin(alpha))).epsilon(1e-5));
  CHECK(std::abs(all_arc.stress.xy / p) < 1e-6);

  // Halo clipped by the rim: area of the lens between two circles.
  const double d = 0.95 * R, rh = 0.1 * R;
  const auto clip = disc.halo(0, d, rh);
  const double lens = rh * rh * std::acos((d * d + rh * rh - R * R) / (2 * d * rh)) +
                      R * R * std::acos((d * d + R * R - rh * rh) / (2 * d * R)) -
                      0.5 * std::sqrt((-d + rh + R) * (d + rh - R) * (d - rh + R) * (d + rh + R));
  CHECK(clip.area == Approx(lens).epsilon(1e-10));
}

TEST_CASE("float instantiation gives the centre values", "[analytic][disc]") {
  const brazilian_disc<float> disc(1.0f, 1.0f, float(pi));
  CHECK(disc.normalised_stress(0.0f, 0.0f).xx == Approx(-3.0).epsilon(1e-5));
  CHECK(disc.normalised_stress(0.0f, 0.0f).yy == Approx(1.0).epsilon(1e-5));
  CHECK(brazilian_disc<float>(1.0f, 1.0f, 1.0f, 0.2f).normalised_stress(0.3f, 0.2f).xx < 0.0f);
}

TEST_CASE("bad input throws beamdem::error naming value and limit", "[analytic][disc][error]") {
  using Catch::Matchers::Contains;
  using beamdem::analytic::hondros_arc_load;
  CHECK_THROWS_AS(brazilian_disc<double>(0.0, 1, 1), beamdem::error);
  CHECK_THROWS_WITH(brazilian_disc<double>(-2.0, 1, 1), Contains("R = -2") && Contains("> 0"));
  CHECK_THROWS_WITH(brazilian_disc<double>(1, 0.0, 1), Contains("h = 0"));
  CHECK_THROWS_WITH(brazilian_disc<double>(1, 1, INFINITY), Contains("F = inf") && Contains("finite"));
  CHECK_THROWS_WITH(brazilian_disc<double>(1, 1, NAN), Contains("finite"));
  CHECK_THROWS_WITH(brazilian_disc<double>(1, 1, 1, -0.1), Contains("alpha = -0.1") && Contains("(0, pi/2)"));
  CHECK_THROWS_WITH(brazilian_disc<double>(1, 1, 1, pi / 2), Contains("(0, pi/2)"));
  CHECK_THROWS_WITH(hondros_arc_load(1.0, 1.0, 1.0, 0.0, 0.0, 0.0), Contains("alpha = 0") && Contains("(0, pi/2)"));
  const brazilian_disc<double> disc(2, 1, 1);
  CHECK_THROWS_WITH(disc.stress(1.5, 1.5), Contains("outside the disc") && Contains("R = 2"));
  CHECK_THROWS_WITH(disc.stress(2, 0), Contains("load point"));
  CHECK_THROWS_AS(disc.stress(NAN, 0), beamdem::error);
  CHECK_THROWS_WITH(disc.halo(0, 0, -1), Contains("R_h = -1"));
  CHECK_THROWS_WITH(disc.halo(3, 0, 1), Contains("outside the body"));
  CHECK_NOTHROW(disc.stress(0, 2));  // on the rim is inside
}
