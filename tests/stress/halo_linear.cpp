// The boundary-corrected (local linear) halo estimate, halo_estimator::at_linear and
// analytic::halo_linear: the clipped halo's area moments against the exact lens area and
// a brute-force grid; exact recovery of a linear stress field next to the hole, the rim
// and the faces, where the plain mean reads the field at the clipped halo's centroid;
// second-order convergence on the ring's K0 and K1 as R_h -> 0; errors.
#include "beam_fixtures.hpp"

#include <beamdem/analytic/brazilian_disc.hpp>
#include <beamdem/analytic/ring.hpp>
#include <beamdem/stress/halo.hpp>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace beamdem;

namespace {

/// Moments of (disc(c, R_h) /\ annulus(a, R)) about c by the midpoint rule on an n x n grid.
clipped_moments grid_moments(double cx, double cy, double Rh, double R, double a, int n) {
  clipped_moments m;
  const double h = 2 * Rh / n, dA = h * h;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double ex = -Rh + (i + 0.5) * h, ey = -Rh + (j + 0.5) * h;
      if (ex * ex + ey * ey > Rh * Rh) continue;
      const double r = std::hypot(cx + ex, cy + ey);
      if (r > R || r < a) continue;
      m.area += dA;
      m.first += dA * Eigen::Vector2d(ex, ey);
      m.second += dA * (Eigen::Matrix2d() << ex * ex, ex * ey, ex * ey, ey * ey).finished();
    }
  return m;
}

}  // namespace

TEST_CASE("halo_linear: clipped area moments are right", "[stress][halo][linear]") {
  const double R = 1.0, a = 0.3;
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int t = 0; t < 40; ++t) {
    // halo centres anywhere in the annulus, many of them within R_h of a boundary
    const double Rh = 0.02 + 0.25 * u(g);
    const double r = t % 3 == 0 ? a + Rh * u(g) : (t % 3 == 1 ? R - Rh * u(g) : a + (R - a) * u(g));
    const double th = 2 * std::numbers::pi * u(g);
    const double cx = r * std::cos(th), cy = r * std::sin(th);
    const clipped_moments m = halo_clipped_moments(cx, cy, Rh, R, a);
    INFO("c = (" << cx << ", " << cy << "), R_h = " << Rh);
    CHECK(m.area == Approx(halo_clipped_area(cx, cy, Rh, R, a)).epsilon(3e-6));
    const clipped_moments b = grid_moments(cx, cy, Rh, R, a, 1000);
    const double s1 = std::pow(Rh, 3), s2 = std::pow(Rh, 4);
    CHECK((m.first - b.first).norm() / s1 < 3e-3);
    CHECK((m.second - b.second).norm() / s2 < 3e-3);
    CHECK((m.second - m.second.transpose()).norm() == 0.0);
  }
  // a halo inside the body: the disc's own moments, exactly
  const clipped_moments in = halo_clipped_moments(0.5, 0.1, 0.1, R, a);
  CHECK(in.first.norm() == 0.0);
  CHECK(in.second(0, 0) == Approx(std::numbers::pi * 1e-4 / 4).epsilon(1e-15));
  // a halo centred on the hole's edge on the x axis: symmetric about the x axis, centroid outward
  const clipped_moments e = halo_clipped_moments(a, 0, 0.05, R, a);
  CHECK(std::abs(e.first(1)) < 1e-12 * std::pow(0.05, 3));
  CHECK(e.first(0) > 0);
  CHECK(std::abs(e.second(0, 1)) < 1e-12 * std::pow(0.05, 4));
}

namespace {

/// Particles on a square (cubic) grid of spacing s, kept only near the probes (within
/// 1.2 R_h in the plane), each carrying the Zhou tensor M_i = sigma(x_i) v_i of a linear
/// stress field sigma(x) = S0 + sum_k x_k B_k. A cell cut by the rim or the hole is
/// clipped to the body (by 24 x 24 sub-cells): v_i is its clipped volume and x_i its
/// centroid, so that sum_i M_i is the integral of sigma over the cells (exact for a
/// linear field) and the only discretisation left is the halo circle's own staircase.
/// v_i = s^D inside (2D: times the thickness t). Cells offset by s/2 from the axes;
/// h a multiple of s tiles the faces exactly.
template <int D>
struct linear_field_body {
  using Sp = space<D, double>;
  using vector = typename Sp::vector;
  particles<Sp> p;
  std::vector<stress_tensor<D>> M;
  stress_tensor<D> S0;
  std::array<stress_tensor<D>, D> B;
  stress_tensor<D> at(const vector& x) const {
    stress_tensor<D> s = S0;
    for (int k = 0; k < D; ++k) s += double(x(k)) * B[static_cast<std::size_t>(k)];
    return s;
  }
  linear_field_body(double R, double h, double a, double s, double t, const std::vector<vector>& probes, double Rh) {
    S0.setZero();
    S0(0, 0) = -3, S0(1, 1) = 1, S0(0, 1) = S0(1, 0) = 0.4;
    if constexpr (D == 3) S0(2, 2) = 0.2, S0(0, 2) = S0(2, 0) = 0.1;
    for (int k = 0; k < D; ++k) {  // gradients of order |S0| / R
      B[static_cast<std::size_t>(k)] = stress_tensor<D>::Identity() * (0.7 - 0.9 * k) / R;
      B[static_cast<std::size_t>(k)](0, 1) = B[static_cast<std::size_t>(k)](1, 0) = (1.3 + k) / R;
    }
    const int n = static_cast<int>(std::ceil(R / s)) + 1;
    const int nz = D == 3 ? static_cast<int>(std::ceil(h / (2 * s))) : 0;
    std::vector<vector> xs;
    std::vector<double> vs;
    for (int j = -n; j <= n; ++j)
      for (int i = -n; i <= n; ++i) {
        const double x = (i + 0.5) * s, y = (j + 0.5) * s, r = std::hypot(x, y);
        if (r > R + s || r < a - s) continue;
        bool near = false;
        for (const auto& c : probes) near = near || std::hypot(x - double(c(0)), y - double(c(1))) < 1.2 * Rh;
        if (!near) continue;
        double area = 0, mx = 0, my = 0;  // the cell clipped to the annulus
        if (r + s < R && r - s > a) {
          area = s * s, mx = x * area, my = y * area;
        } else {
          const int m = 24;
          const double da = s * s / (m * m);
          for (int q = 0; q < m; ++q)
            for (int o = 0; o < m; ++o) {
              const double u = x - s / 2 + (o + 0.5) * s / m, w = y - s / 2 + (q + 0.5) * s / m, ru = std::hypot(u, w);
              if (ru <= R && ru >= a) area += da, mx += u * da, my += w * da;
            }
        }
        if (!(area > 0)) continue;
        for (int k = D == 3 ? -nz : 0; k < (D == 3 ? nz : 1); ++k) {
          xs.push_back(test::vec<Sp>(mx / area, my / area, (k + 0.5) * s));
          vs.push_back(D == 3 ? area * s : area * t);
        }
      }
    p.resize(static_cast<beamdem::index_t>(xs.size()));
    for (beamdem::index_t q = 0; q < p.size(); ++q) {
      p.set(q, xs[static_cast<std::size_t>(q)], 0.45 * s, 1500);
      M.push_back(vs[static_cast<std::size_t>(q)] * at(xs[static_cast<std::size_t>(q)]));
    }
  }
};

template <int D>
void check_linear_field(double Rh, double s, double h, double hh, double tol) {
  using Sp = space<D, double>;
  const double R = 1.0, a = 0.4, t = 0.01;
  std::vector<typename Sp::vector> probes;
  for (const double th : {0.0, 0.5, 1.5707963267948966, 2.5, 4.0}) {
    probes.push_back(test::vec<Sp>(a * std::cos(th), a * std::sin(th), 0.0));  // on the hole's edge
    probes.push_back(test::vec<Sp>((a + 0.5 * Rh) * std::cos(th), (a + 0.5 * Rh) * std::sin(th), 0.0));
    probes.push_back(test::vec<Sp>(R * std::cos(th), R * std::sin(th), 0.0));  // on the rim
    if constexpr (D == 3) probes.push_back(test::vec<Sp>(0.7 * std::cos(th), 0.7 * std::sin(th), h / 2 - 0.2 * hh));
  }
  probes.push_back(test::vec<Sp>(0.7, 0.0, 0.0));  // interior: linear == mean
  linear_field_body<D> f(R, h, a, s, t, probes, Rh);
  const cylinder<Sp> body = [&] {
    if constexpr (D == 3) return cylinder<Sp>(R, h, a / R);
    else return cylinder<Sp>(R, a / R);
  }();
  const halo_estimator<Sp> est(body, {Rh, hh}, f.p, f.M, t);
  const double scale = f.S0.norm();
  const auto lin = est.at_points_linear(probes);
  const auto mean = est.at_points(probes);
  for (std::size_t k = 0; k < probes.size(); ++k) {
    const stress_tensor<D> exact = f.at(probes[k]);
    const double e_lin = (lin[k].stress - exact).norm() / scale, e_mean = (mean[k].stress - exact).norm() / scale;
    INFO(D << "D probe " << probes[k].transpose() << ": linear error " << e_lin << ", mean error " << e_mean << ", "
           << lin[k].count << " particles");
    CHECK(lin[k].count == mean[k].count);
    CHECK(lin[k].volume == Approx(mean[k].volume).epsilon(1e-9));
    // tol: the staircase of the halo circle through the grid (which the interior probe
    // shows too), amplified by the extrapolation to c
    CHECK(e_lin < tol);
    if (k + 1 == probes.size()) CHECK((lin[k].stress - mean[k].stress).norm() / scale < 1e-12);
    else if (k % (D == 3 ? 4 : 3) != 1) CHECK(e_mean > 2.5 * e_lin);  // on a boundary: the mean reads the centroid
  }
}

}  // namespace

TEST_CASE("halo_linear: a linear stress field is recovered at the hole, the rim and the faces (2D)", "[stress][halo][linear]") {
  check_linear_field<2>(0.06, 0.06 / 60, 0.0, 0.0, 6e-3);
}

TEST_CASE("halo_linear: a linear stress field is recovered at the hole, the rim and the faces (3D)", "[stress][halo][linear]") {
  check_linear_field<3>(0.2, 0.2 / 16, 0.5, 0.3, 2.5e-2);
}

TEST_CASE("analytic::halo_linear: exact for linear fields, the mean where unclipped", "[analytic][halo][linear]") {
  const double R = 0.02, a = 0.008, Rh = 0.002;
  const analytic::disc_body<double> body{R, a};
  auto lin = [&](double x, double y) {
    return analytic::plane_stress<double>{-3 + 40 * x - 25 * y, 1 + 10 * x + 60 * y, 0.5 - 30 * x};
  };
  for (const auto& c : std::vector<std::array<double, 2>>{{a, 0}, {0, a}, {0.006, 0.0053}, {R, 0}, {0.012, 0.0155}}) {
    const auto m = analytic::halo_linear(lin, body, c[0], c[1], Rh, 1.0, 1e-11);
    const auto e = lin(c[0], c[1]);
    INFO("c = (" << c[0] << ", " << c[1] << ")");
    CHECK(m.stress.xx == Approx(e.xx).margin(1e-8));
    CHECK(m.stress.yy == Approx(e.yy).margin(1e-8));
    CHECK(m.stress.xy == Approx(e.xy).margin(1e-8));
    CHECK(m.area == Approx(halo_clipped_area(c[0], c[1], Rh, R, a)).epsilon(1e-8));
  }
  // unclipped: the plain mean of any field (the ring's)
  const analytic::ring<double> ring(R, 0.016, 1000.0, 0.4);
  const auto m1 = ring.halo_linear(0.011, 0.004, Rh, 1e-11), m0 = ring.halo(0.011, 0.004, Rh, 1e-11);
  const double p = ring.stress_unit();
  CHECK(m1.stress.xx / p == Approx(m0.stress.xx / p).margin(1e-8));
  CHECK(m1.stress.yy / p == Approx(m0.stress.yy / p).margin(1e-8));
}

TEST_CASE("analytic::halo_linear: K0 and K1 of the ring converge as R_h^2, the mean as R_h", "[analytic][halo][linear]") {
  // The halo mean at the edge errs to first order (it reads the centroid, 4 R_h / 3 pi
  // inside the body), the linear estimate to second order (the field's curvature).
  const double R = 0.02, lambda = 0.4, a = lambda * R;
  const analytic::ring<double> ring(R, 0.016, 1000.0, lambda);
  const auto scf = ring.scf();
  const double p = ring.stress_unit();
  auto K = [&](double Rh, bool linear) {
    const auto m0 = linear ? ring.halo_linear(a, 0, Rh, 1e-11) : ring.halo(a, 0, Rh, 1e-11);
    const auto m1 = linear ? ring.halo_linear(0, a, Rh, 1e-11) : ring.halo(0, a, Rh, 1e-11);
    return std::array<double, 2>{m0.stress.yy / p - scf.K0, -m1.stress.xx / p - scf.K1};
  };
  for (int k = 0; k < 2; ++k) {
    const double e1 = K(0.04 * a, true)[k], e2 = K(0.02 * a, true)[k];
    const double m1 = K(0.04 * a, false)[k], m2 = K(0.02 * a, false)[k];
    INFO((k ? "K1" : "K0") << ": linear errors " << e1 << ", " << e2 << "; mean errors " << m1 << ", " << m2);
    CHECK(std::abs(e1 / e2) > 3.2);
    CHECK(std::abs(e1 / e2) < 4.8);
    CHECK(std::abs(m1 / m2) > 1.6);
    CHECK(std::abs(m1 / m2) < 2.4);
    CHECK(std::abs(e1) < 0.5 * std::abs(m1));
  }
}

TEST_CASE("halo_linear: probes outside the body are errors", "[stress][halo][linear][errors]") {
  using Sp = space<2, double>;
  linear_field_body<2> f(1.0, 0.0, 0.4, 0.02, 0.01, {test::vec<Sp>(0.5, 0.0)}, 0.1);
  const halo_estimator<Sp> est(cylinder<Sp>(1.0, 0.4), {0.1, 0}, f.p, f.M, 0.01);
  CHECK_THROWS_WITH(est.at_linear(test::vec<Sp>(0.2, 0.0)), Catch::Contains("lies outside the body"));
  CHECK_THROWS_WITH(est.at_points_linear({test::vec<Sp>(1.2, 0.0)}), Catch::Contains("r = 1.2"));
  CHECK_THROWS_WITH(analytic::halo_linear([](double, double) { return analytic::plane_stress<double>{}; },
                                          analytic::disc_body<double>{1.0, 0.4}, 0.1, 0.0, -0.1, 1.0),
                    Catch::Contains("R_h = -0.1"));
}
