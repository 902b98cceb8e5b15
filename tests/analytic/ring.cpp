// Tests of beamdem/analytic/ring.hpp (disc with a central hole under diametral point loads)
// against mechanics: free hole and rim, equilibrium of cut bodies and of the continuum
// (div sigma = 0, harmonic trace), convergence of the Michell series, the Kirsch limit of
// a small hole, the average-stress theorem, and the paper's lambda = 0.4 value.
#include <beamdem/analytic/ring.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analytic/quadrature.hpp"
#include "test_support.hpp"

namespace {

using beamdem::analytic::ring;
using beamdem::analytic::ring_scf;
constexpr double pi = std::numbers::pi;

using beamdem::test::gauss_legendre;

/// Kirsch: hoop stress at the edge of a small hole in the uniform field (sxx, syy, 0),
/// theta from the x axis: s_tt = (sxx + syy) - 2 (sxx - syy) cos 2 theta.
double kirsch_hoop(double sxx, double syy, double theta) {
  return (sxx + syy) - 2 * (sxx - syy) * std::cos(2 * theta);
}

}  // namespace

TEST_CASE("hole edge is traction-free to round-off", "[analytic][ring]") {
  for (double lambda : {0.02, 0.1, 0.3, 0.5, 0.7, 0.85}) {
    const ring<double> rg(1, 1, pi, lambda);
    double worst = 0;
    for (int i = 0; i < 720; ++i) {
      const double t = 2 * pi * (i + 0.37) / 720;
      const auto s = rg.normalised_stress(lambda * std::cos(t), lambda * std::sin(t));
      worst = std::max({worst, std::abs(s.normal(t)), std::abs(s.shear(t))});
    }
    INFO("lambda = " << lambda << ", modes = " << rg.n_modes() << ", residual = " << worst);
    // relative to the hoop stress there, which is O(K0) >= 6
    CHECK(worst < 1e-12 * std::max(1.0, rg.scf().K0));
  }
}

TEST_CASE("outer rim is traction-free away from the load points", "[analytic][ring]") {
  for (double lambda : {0.1, 0.4, 0.7}) {
    const ring<double> rg(0.02, 0.016, 1000, lambda);
    const double R = rg.R();
    double worst = 0;
    for (int i = 0; i < 720; ++i) {
      const double t = 2 * pi * (i + 0.5) / 720;
      if (std::abs(std::sin(t)) < 0.02) continue;
      const auto s = rg.normalised_stress(R * std::cos(t), R * std::sin(t));
      worst = std::max({worst, std::abs(s.normal(t)), std::abs(s.shear(t))});
    }
    CHECK(worst < 1e-11);
  }
}

TEST_CASE("continuum equilibrium: div sigma = 0 and sigma_xx + sigma_yy harmonic", "[analytic][ring]") {
  const ring<double> rg(1, 1, pi, 0.4);
  const double d = 2e-3;  // fourth-order central differences: truncation ~ d^4
  for (auto [x, y] : {std::pair{0.5, 0.1}, std::pair{0.0, 0.6}, std::pair{-0.3, -0.45}, std::pair{0.7, 0.5}}) {
    auto s = [&](double u, double v) { return rg.normalised_stress(u, v); };
    // derivative of component c along (ux, uy) at (x, y)
    auto der = [&](auto c, double ux, double uy) {
      return (-c(s(x + 2 * d * ux, y + 2 * d * uy)) + 8 * c(s(x + d * ux, y + d * uy)) -
              8 * c(s(x - d * ux, y - d * uy)) + c(s(x - 2 * d * ux, y - 2 * d * uy))) /
             (12 * d);
    };
    auto xx = [](const auto& t) { return t.xx; };
    auto yy = [](const auto& t) { return t.yy; };
    auto xy = [](const auto& t) { return t.xy; };
    const double div_x = der(xx, 1, 0) + der(xy, 0, 1);
    const double div_y = der(xy, 1, 0) + der(yy, 0, 1);
    auto tr = [&](double u, double v) { return s(u, v).xx + s(u, v).yy; };
    auto second = [&](double ux, double uy) {
      return (-tr(x + 2 * d * ux, y + 2 * d * uy) + 16 * tr(x + d * ux, y + d * uy) - 30 * tr(x, y) +
              16 * tr(x - d * ux, y - d * uy) - tr(x - 2 * d * ux, y - 2 * d * uy)) /
             (12 * d * d);
    };
    const double lap = second(1, 0) + second(0, 1);
    const double scale = s(x, y).max_abs();
    INFO("at (" << x << ", " << y << "): div = (" << div_x << ", " << div_y << "), lap tr = " << lap);
    CHECK(std::abs(div_x) < 1e-6 * scale);
    CHECK(std::abs(div_y) < 1e-6 * scale);
    CHECK(std::abs(lap) < 1e-4 * scale);
  }
}

TEST_CASE("cut bodies are in equilibrium: vertical sections carry F, horizontal ones nothing", "[analytic][ring]") {
  const double R = 0.02, h = 0.016, F = 1000, lambda = 0.4, a = lambda * R;
  const ring<double> rg(R, h, F, lambda);
  for (double c : {0.0, 0.2, -0.3, 0.6}) {  // section x = c R, through or beside the hole
    const double x = c * R, yo = std::sqrt(R * R - x * x);
    auto sxx = [&](double y) { return rg.stress(x, y).xx; };
    auto sxy = [&](double y) { return rg.stress(x, y).xy; };
    double fx, fy;
    if (std::abs(x) < a) {
      const double yi = std::sqrt(a * a - x * x);
      fx = h * (gauss_legendre(sxx, -yo, -yi, 64) + gauss_legendre(sxx, yi, yo, 64));
      fy = h * (gauss_legendre(sxy, -yo, -yi, 64) + gauss_legendre(sxy, yi, yo, 64));
    } else {
      fx = h * gauss_legendre(sxx, -yo, yo, 128);
      fy = h * gauss_legendre(sxy, -yo, yo, 128);
    }
    INFO("section x = " << c << " R");
    CHECK(fx == Approx(-F).epsilon(1e-9));
    CHECK(std::abs(fy) < 1e-9 * F);
  }
  for (double c : {0.2, 0.6}) {  // section y = c R bounds a load-free cap (part of the hole edge)
    const double y = c * R, xo = std::sqrt(R * R - y * y);
    auto syy = [&](double x) { return rg.stress(x, y).yy; };
    auto sxy = [&](double x) { return rg.stress(x, y).xy; };
    double fy, fx;
    if (y < a) {
      const double xi = std::sqrt(a * a - y * y);
      fy = h * (gauss_legendre(syy, -xo, -xi, 64) + gauss_legendre(syy, xi, xo, 64));
      fx = h * (gauss_legendre(sxy, -xo, -xi, 64) + gauss_legendre(sxy, xi, xo, 64));
    } else {
      fy = h * gauss_legendre(syy, -xo, xo, 128);
      fx = h * gauss_legendre(sxy, -xo, xo, 128);
    }
    INFO("section y = " << c << " R");
    CHECK(std::abs(fy) < 1e-9 * F);
    CHECK(std::abs(fx) < 1e-9 * F);
  }
}

TEST_CASE("Michell series converges geometrically in the number of modes", "[analytic][ring]") {
  const double lambda = 0.5;
  const ring<double> ref(1, 1, pi, lambda);
  double previous = 1e300;
  for (int modes : {1, 2, 4, 8, 16, 24}) {
    const ring<double> rg(1, 1, pi, lambda, modes);
    double err = 0;
    for (auto [x, y] : {std::pair{lambda, 0.0}, std::pair{0.0, lambda}, std::pair{0.4, 0.4}, std::pair{0.0, 1.0}})
      err = std::max(err, (rg.normalised_stress(x, y) - ref.normalised_stress(x, y)).max_abs());
    INFO("modes = " << modes << ", error = " << err);
    CHECK(err < previous);
    // mode n = 2N + 2 is the first neglected one: error ~ poly(N) lambda^(2N)
    CHECK(err < 200.0 * modes * modes * std::pow(lambda, 2 * modes));
    previous = err;
  }
  CHECK(previous < 1e-9);
  CHECK(ref.n_modes() > 24);
}

TEST_CASE("small hole: K0 -> 6 and K1 -> 10 (Kirsch on the centre state -3p, +p)", "[analytic][ring]") {
  // Kirsch limits computed here from the disc's centre stress sigma* = (-3, +1):
  const double k0_kirsch = kirsch_hoop(-3, 1, 0);         // hoop at (a, 0) = sigma_yy: +6
  const double k1_kirsch = -kirsch_hoop(-3, 1, pi / 2);   // -hoop at (0, a) = -sigma_xx: +10
  CHECK(k0_kirsch == Approx(6));
  CHECK(k1_kirsch == Approx(10));
  const auto k1 = ring_scf(0.01), k2 = ring_scf(0.02);
  CHECK(k1.K0 == Approx(k0_kirsch).epsilon(1e-3));
  CHECK(k1.K1 == Approx(k1_kirsch).epsilon(1e-3));
  // the approach is O(lambda^2): halving lambda quarters the gap
  CHECK((k2.K0 - 6) / (k1.K0 - 6) == Approx(4).epsilon(0.01));
  CHECK((k2.K1 - 10) / (k1.K1 - 10) == Approx(4).epsilon(0.01));
  // the whole hoop distribution on the hole edge is Kirsch's
  const ring<double> rg(1, 1, pi, 0.01);
  for (double t : {0.0, 0.3, 0.8, pi / 4, 1.2, pi / 2, 2.0}) {
    const auto s = rg.normalised_stress(0.01 * std::cos(t), 0.01 * std::sin(t));
    CHECK(s.hoop(t) == Approx(kirsch_hoop(-3, 1, t)).margin(2e-2));
  }
  // The paper (sec. 4.1, 4.2, citing Batista) states K1 -> 12 for lambda -> 0: not Kirsch's 10.
  CHECK(std::abs(k1.K1 - 12) > 1.9);
  CHECK(k1.K1 < 10.01);
  // Far from a small hole the ring is the disc (Saint-Venant): the hole's disturbance
  // decays like (a / r)^2, so it quarters when lambda halves.
  const beamdem::analytic::brazilian_disc<double> disc(1, 1, pi);
  const ring<double> half(1, 1, pi, 0.005);
  const double g1 = (rg.normalised_stress(0.5, 0.2) - disc.normalised_stress(0.5, 0.2)).max_abs();
  const double g2 = (half.normalised_stress(0.5, 0.2) - disc.normalised_stress(0.5, 0.2)).max_abs();
  const double ar2 = 0.01 * 0.01 / (0.5 * 0.5 + 0.2 * 0.2);  // (a / r)^2 at the sample point
  CHECK(g1 < 10 * ar2);
  CHECK(g1 / g2 == Approx(4).epsilon(0.01));
}

TEST_CASE("K0, K1 grow with the hole and match the paper's lambda = 0.4 value", "[analytic][ring]") {
  const auto k = ring_scf(0.4);
  CHECK(k.K0 == Approx(13.7).margin(0.05));  // paper sec. 4.1: "K0 and K1 are both 13.7"
  CHECK(k.K1 == Approx(13.7).margin(0.05));
  double k0 = 0, k1 = 0;
  for (double lambda : {0.05, 0.1, 0.2, 0.3, 0.5, 0.7}) {
    const auto v = ring_scf(lambda);
    CHECK(v.K0 > k0);
    CHECK(v.K1 > k1);
    k0 = v.K0, k1 = v.K1;
  }
  // Units: K's do not depend on R, h, F.
  const auto u = ring<double>(0.02, 0.016, 1000, 0.3).scf();
  CHECK(u.K0 == Approx(ring_scf(0.3).K0).epsilon(1e-12));
  CHECK(u.K1 == Approx(ring_scf(0.3).K1).epsilon(1e-12));
}

TEST_CASE("ring halo: average-stress theorem and hole clipping", "[analytic][ring][halo]") {
  const double lambda = 0.4;
  const ring<double> rg(1, 1, pi, lambda);
  // whole ring: integral of sigma = sum x (x) f of the loads => mean sigma* = (-2/(1 - lambda^2), 0, 0)
  const auto all = rg.halo(0.3, 0.1, 2.5, 1e-8);
  CHECK(all.area == Approx(pi * (1 - lambda * lambda)).epsilon(1e-9));
  CHECK(all.stress.xx == Approx(-2 / (1 - lambda * lambda)).epsilon(1e-6));
  CHECK(std::abs(all.stress.yy) < 1e-6);
  CHECK(std::abs(all.stress.xy) < 1e-6);
  // halo centred at P0 with R_h = 0.1 a: the hole cuts its inner part off (lens area), and
  // the mean hoop stress is below the peak K0 (smoothing bias, the paper's Fig. 6 effect).
  const double a = lambda, rh = 0.1 * a, d = a;
  const auto h0 = rg.halo(a, 0, rh);
  const double lens = rh * rh * std::acos((d * d + rh * rh - a * a) / (2 * d * rh)) +
                      a * a * std::acos((d * d + a * a - rh * rh) / (2 * d * a)) -
                      0.5 * std::sqrt((-d + rh + a) * (d + rh - a) * (d - rh + a) * (d + rh + a));
  CHECK(h0.area == Approx(pi * rh * rh - lens).epsilon(1e-9));
  CHECK(h0.stress.yy < rg.scf().K0);
  CHECK(h0.stress.yy > 0.8 * rg.scf().K0);
}

TEST_CASE("ring bad input throws beamdem::error naming value and limit", "[analytic][ring][error]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(ring_scf(0.0), Contains("lambda = a / R = 0") && Contains("(0, 1)"));
  CHECK_THROWS_WITH(ring_scf(1.0), Contains("lambda = a / R = 1") && Contains("(0, 1)"));
  CHECK_THROWS_WITH(ring_scf(-0.2), Contains("-0.2"));
  CHECK_THROWS_AS(ring_scf(double(NAN)), beamdem::error);
  CHECK_THROWS_WITH(ring<double>(0, 1, 1, 0.3), Contains("R = 0"));
  CHECK_THROWS_WITH(ring<double>(1, 1, INFINITY, 0.3), Contains("F = inf"));
  CHECK_THROWS_WITH(ring<double>(1, 1, 1, 0.3, -1), Contains("n_modes = -1"));
  const ring<double> rg(2, 1, 1, 0.5);
  CHECK_THROWS_WITH(rg.stress(0.5, 0), Contains("outside the ring") && Contains("a = 1"));
  CHECK_THROWS_WITH(rg.stress(2.5, 0), Contains("outside the ring") && Contains("R = 2"));
  CHECK_THROWS_WITH(rg.stress(-2, 0), Contains("load point"));
  CHECK_NOTHROW(rg.stress(1, 0));
  CHECK_NOTHROW(rg.stress(0, 2));
}
