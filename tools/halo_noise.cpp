// tools/halo_noise.cpp: intrinsic discreteness noise of the halo estimator under a
// HOMOGENEOUS strain, on the same 2D disc of discs as the main job (same packer, bond
// network and calibrated beams as examples/05_diametral_compression).
//
// For each basis strain (e_xx, e_yy) the affine displacement u = eps x is imposed on all
// particles. Two fields:
//   * unrelaxed: bond loads of the affine field (only counting / geometric noise);
//   * relaxed:   the rim (r > R - rim*d) is held affine, the interior relaxed with FIRE.
// The fields are linear in eps, so the stress of the combination a e_xx + b e_yy that
// gives the global mean (-3, +1) (Brazilian centre state) is a linear combination.
// At many random interior probe points the halo stress is evaluated for several R_h
// (in mean diameters) with
//   * the library estimator (centre counting, stress/halo.hpp) and
//   * a bond-clipped estimator: each bond dipole weighted by the fraction of its length
//     inside the halo disc.
// Output: mean count, mean and sd of sigma_xx, sigma_yy (normalised to the global mean
// -3, +1) per R_h.
//
// A diagnostic, not built by CMake (docs/diametral-compression.md, "Where the seed scatter
// comes from"). From the repository root:
//   g++ -std=c++20 -O2 -fopenmp -Iinclude -I/usr/include/eigen3 tools/halo_noise.cpp -o build/halo_noise
//   [DIAG=1] [PROBE_RMAX=0.5] [PHI=0.835] [COMPRESS_PHI=0.84] [CENTRE_ONLY=1] OMP_NUM_THREADS=1 build/halo_noise N SEED NPROBE TOL [RIM]
#include <beamdem/calibration/reference_table.hpp>
#include <beamdem/scenes/diametral_compression.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace bd = beamdem;
using Sp = bd::space<2, double>;
using vec = Sp::vector;
using T2 = bd::stress_tensor<2>;
using law_t = bd::cohesive_beam<Sp>;

struct field {
  std::vector<T2> M;         // per-particle Zhou tensors
  std::vector<T2> dip;       // per-bond dipoles sym(f (x) l)
  std::vector<vec> a, b;     // bond ends (current)
  bd::particles<Sp> p;       // current state
};

static double seg_fraction_in_disc(const vec& a, const vec& b, const vec& c, double R) {
  const vec d = b - a, m = a - c;
  const double A = d.squaredNorm(), B = 2 * m.dot(d), C = m.squaredNorm() - R * R;
  const double disc = B * B - 4 * A * C;
  if (disc <= 0) return 0;
  const double s = std::sqrt(disc);
  const double t1 = (-B - s) / (2 * A), t2 = (-B + s) / (2 * A);
  return std::max(0.0, std::min(t2, 1.0) - std::max(t1, 0.0));
}

// bond-midpoint grid for the clipped estimator
struct bond_grid {
  double cell, org;
  long nc;
  std::vector<long> start;
  std::vector<int> ids;
  void build(const field& f, double R, double cell_) {
    cell = cell_;
    org = -R * 1.01;
    nc = long(std::floor(2 * R * 1.01 / cell)) + 1;
    start.assign(nc * nc + 1, 0);
    std::vector<long> col(f.a.size());
    for (std::size_t k = 0; k < f.a.size(); ++k) {
      const vec m = 0.5 * (f.a[k] + f.b[k]);
      long ix = std::clamp(long((m(0) - org) / cell), 0L, nc - 1), iy = std::clamp(long((m(1) - org) / cell), 0L, nc - 1);
      col[k] = iy * nc + ix;
      ++start[col[k] + 1];
    }
    for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
    ids.resize(f.a.size());
    std::vector<long> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < f.a.size(); ++k) ids[fill[col[k]]++] = int(k);
  }
  T2 clipped(const field& f, const vec& c, double Rh, double Lmax) const {
    T2 s = T2::Zero();
    const double reach = Rh + Lmax;
    const long x0 = std::max(0L, long((c(0) - reach - org) / cell)), x1 = std::min(nc - 1, long((c(0) + reach - org) / cell));
    const long y0 = std::max(0L, long((c(1) - reach - org) / cell)), y1 = std::min(nc - 1, long((c(1) + reach - org) / cell));
    for (long iy = y0; iy <= y1; ++iy)
      for (long ix = x0; ix <= x1; ++ix)
        for (long e = start[iy * nc + ix]; e < start[iy * nc + ix + 1]; ++e) {
          const int k = ids[e];
          const double w = seg_fraction_in_disc(f.a[k], f.b[k], c, Rh);
          if (w > 0) s += w * f.dip[k];
        }
    return s;
  }
};

int main(int argc, char** argv) {
  long N = argc > 1 ? std::atol(argv[1]) : 20000;
  long seed = argc > 2 ? std::atol(argv[2]) : 1;
  int nprobe = argc > 3 ? std::atoi(argv[3]) : 1500;
  double tol = argc > 4 ? std::atof(argv[4]) : 1e-4;  // relative to the initial residual
  double rim = argc > 5 ? std::atof(argv[5]) : 2.0;   // rim held affine, mean diameters
  const std::vector<double> rh_d = {2, 3, 4.5, 6.5, 9, 13, 18, 26, 36};

  const auto bp = bd::calibration::calibrate(5.1e9, 0.24, bd::calibration::reference_table(2));
  bd::diametral_compression_options o;
  o.particles = N;
  o.seed = std::uint64_t(seed);
  o.E_mu = bp.E_mu;
  o.r_mu = bp.r_mu;
  if (const char* e = std::getenv("PHI")) o.phi = std::atof(e);
  if (const char* e = std::getenv("COMPRESS_PHI")) o.compress_phi = std::atof(e);
  const auto t0 = std::chrono::steady_clock::now();
  bd::diametral_compression<Sp> test(o);
  const double R = o.R, h = o.h, d = test.mean_diameter();
  bd::particles<Sp> p0 = test.reference_particles();
  const auto& pairs = test.network().pairs;
  const long n = p0.size();
  std::printf("# N %ld seed %ld bonds %zu d %.4g m R/d %.1f Z %.3f  rim %.1f d  tol %.0e\n", n, seed, pairs.size(), d, R / d,
              double(test.network().Z), rim, tol);
  for (long i = 0; i < n; ++i) p0.group[i] = std::hypot(p0.x(0, i), p0.x(1, i)) > R - rim * d ? 3 : 0;
  law_t law(o.E_mu, o.r_mu, o.nu_mu);
  const double eps = 1e-5;

  auto make_field = [&](const bd::particles<Sp>& p, const bd::bonds<Sp, law_t>& b) {
    field f;
    f.p = p;
    f.M = bd::zhou_tensors(p, b);
    f.dip.resize(b.size());
    f.a.resize(b.size());
    f.b.resize(b.size());
    for (long k = 0; k < b.size(); ++k) {
      const auto i = b.ends[k][0], j = b.ends[k][1];
      const auto l = law_t::evaluate(b.state[k], p.x.col(i), p.x.col(j), p.q.col(i), p.q.col(j));
      f.dip[k] = bd::bond_dipole(vec(-l.f), vec(p.x.col(j) - p.x.col(i)));
      f.a[k] = p.x.col(i);
      f.b[k] = p.x.col(j);
    }
    return f;
  };

  // fields[relaxed][basis]
  std::vector<std::vector<field>> F(2, std::vector<field>(2));
  for (int basis = 0; basis < 2; ++basis) {
    bd::particles<Sp> p = p0;
    bd::bond_forces<law_t> bf(law);
    bf.connect(p0, pairs);
    for (long i = 0; i < n; ++i) p.x(basis, i) += eps * p0.x(basis, i);
    bf.b.build_adjacency(n);
    F[0][basis] = make_field(p, bf.b);
    bd::driven_groups<Sp> dg;
    dg.add(3, vec::Zero());
    bd::scene<Sp, bd::bond_forces<law_t>, bd::driven_groups<Sp>> s(std::move(p), std::move(bf), std::move(dg));
    s.prepare();
    s.compute_forces();
    const double r0 = bd::residual_force(s);
    bd::relax_options<double> ro;
    ro.force_scale = r0;
    ro.tolerance = tol;
    ro.max_steps = 400000;
    const auto t1 = std::chrono::steady_clock::now();
    const auto rr = bd::relax(s, ro);
    std::printf("# basis %d: relaxed in %ld steps, %.1f s, residual %.2e of initial\n", basis, long(rr.steps),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count(), double(rr.residual));
    F[1][basis] = make_field(s.p, s.get<bd::bond_forces<law_t>>().b);
  }

  // global interior mean stress per field: particles with centres in r < 0.6 R
  const double Rg = 0.6 * R;
  auto global = [&](const field& f) {
    T2 s = T2::Zero();
    for (long i = 0; i < n; ++i)
      if (std::hypot(p0.x(0, i), p0.x(1, i)) < Rg) s += f.M[i];
    return T2(s / (M_PI * Rg * Rg * h));
  };
  double Lmax = 0;
  for (const auto& pr : pairs) Lmax = std::max(Lmax, (p0.x.col(pr[1]) - p0.x.col(pr[0])).norm());
  Lmax *= 1.01;

  const bd::cylinder<Sp> body(R);
  // per-particle bond count, as a tensor-free "M" for the halo (xx = bonds, yy = 1)
  std::vector<T2> Zt(n, T2::Zero());
  for (const auto& pr : pairs) Zt[pr[0]](0, 0) += 1, Zt[pr[1]](0, 0) += 1;
  for (long i = 0; i < n; ++i) Zt[i](1, 1) = 1, Zt[i](0, 1) = Zt[i](1, 0) = M_PI * p0.radius(i) * p0.radius(i);
  const bool diag = std::getenv("DIAG") != nullptr;
  if (diag) {  // radial profile of the packing: phi, Z (bonds per particle) in rings
    const int nb = 10;
    std::vector<double> ar(nb, 0), zb(nb, 0), cnt(nb, 0);
    for (long i = 0; i < n; ++i) {
      const double r = std::hypot(p0.x(0, i), p0.x(1, i)) / R;
      const int b = std::min(nb - 1, int(r * r * nb));
      ar[b] += M_PI * p0.radius(i) * p0.radius(i), zb[b] += Zt[i](0, 0), cnt[b] += 1;
    }
    std::printf("# radial profile (equal-area rings, r/R outer): phi, Z, mean d/d_mean\n#  ");
    for (int b = 0; b < nb; ++b)
      std::printf(" [%.2f: %.4f %.3f %.3f]", std::sqrt((b + 1.0) / nb), ar[b] / (M_PI * R * R / nb), zb[b] / cnt[b],
                  std::sqrt(ar[b] / cnt[b] / M_PI) * 2 / d);
    std::printf("\n");
  }
  std::printf("# columns: relaxed R_h/d mean_count sd_count | centre-counting: mean_xx sd_xx/3 mean_yy sd_yy/1 | "
              "bond-clipped: mean_xx sd_xx/3 mean_yy sd_yy/1 | per-particle CV xx yy (phi-scaled)\n");
  for (int rel = 0; rel < 2; ++rel) {
    const T2 gx = global(F[rel][0]), gy = global(F[rel][1]);
    Eigen::Matrix2d A;
    A << gx(0, 0), gy(0, 0), gx(1, 1), gy(1, 1);
    const Eigen::Vector2d ab = A.colPivHouseholderQr().solve(Eigen::Vector2d(-3, 1));
    // combined field per particle / per bond
    field C;
    C.M.resize(n);
    for (long i = 0; i < n; ++i) C.M[i] = ab(0) * F[rel][0].M[i] + ab(1) * F[rel][1].M[i];
    const std::size_t nb = F[rel][0].dip.size();
    C.dip.resize(nb);
    C.a = F[rel][0].a;  // positions differ by O(eps): irrelevant for the weights
    C.b = F[rel][0].b;
    for (std::size_t k = 0; k < nb; ++k) C.dip[k] = ab(0) * F[rel][0].dip[k] + ab(1) * F[rel][1].dip[k];
    const T2 gc = global(C);
    // per-particle CV: M_i phi / v_i over interior particles
    {
      double s1x = 0, s2x = 0, s1y = 0, s2y = 0;
      long m = 0;
      for (long i = 0; i < n; ++i) {
        if (std::hypot(p0.x(0, i), p0.x(1, i)) > Rg) continue;
        const double r = p0.radius(i), v = M_PI * r * r * h / 0.82;
        const double sx = C.M[i](0, 0) / v, sy = C.M[i](1, 1) / v;
        s1x += sx, s2x += sx * sx, s1y += sy, s2y += sy * sy, ++m;
      }
      const double mx = s1x / m, my = s1y / m;
      std::printf("# %s: combination a=%.4g b=%.4g, global interior mean (%.4f, %.4f, %.4f); per-particle stress "
                  "mean (%.3f, %.3f) sd (%.3f, %.3f)\n",
                  rel ? "relaxed" : "affine", ab(0), ab(1), gc(0, 0), gc(1, 1), gc(0, 1), mx, my,
                  std::sqrt(s2x / m - mx * mx), std::sqrt(s2y / m - my * my));
    }
    bd::halo_estimator<Sp>* dummy = nullptr;
    (void)dummy;
    bond_grid g;
    g.build(C, R, d);
    {  // the main job's centre halo R_h = 0.08 R
      const double Rh = 0.08 * R;
      const bd::halo_estimator<Sp> H(body, {Rh, 0}, p0, C.M, h);
      const bd::halo_estimator<Sp> HZ(body, {Rh, 0}, p0, Zt, 1.0);
      const auto v = H.at(vec::Zero());
      const auto z = HZ.at(vec::Zero());
      const T2 cl = g.clipped(C, vec::Zero(), Rh, Lmax) / (M_PI * Rh * Rh * h);
      std::printf("# CENTRE %s seed %ld N %ld: halo 0.08R (%ld particles, %.1f d): xx %.4f yy %.4f (bond-clipped %.4f %.4f); "
                  "local Z %.3f phi %.4f\n",
                  rel ? "relaxed" : "affine", seed, n, long(v.count), Rh / d, v.stress(0, 0), v.stress(1, 1), cl(0, 0), cl(1, 1),
                  z.stress(0, 0) / z.stress(1, 1), z.stress(0, 1));
    }
    if (std::getenv("CENTRE_ONLY")) continue;
    if (diag) {
      const double Rh = 2 * d, rlim = R - rim * d - Rh - 2 * d;
      const bd::halo_estimator<Sp> H(body, {Rh, 0}, p0, C.M, h);
      const int ng = int(2 * rlim / d);
      std::vector<vec> gp;
      for (int iy = 0; iy < ng; ++iy)
        for (int ix = 0; ix < ng; ++ix) gp.push_back(vec(-rlim + (ix + 0.5) * d, -rlim + (iy + 0.5) * d));
      std::vector<char> ok(gp.size());
      std::vector<vec> in;
      for (std::size_t k = 0; k < gp.size(); ++k) ok[k] = gp[k].norm() < rlim;
      for (std::size_t k = 0; k < gp.size(); ++k) if (ok[k]) in.push_back(gp[k]);
      const auto hv = H.at_points(in);
      std::vector<double> sx(gp.size(), 0), sy(gp.size(), 0);
      double mx = 0, my = 0;
      {
        std::size_t q = 0;
        for (std::size_t k = 0; k < gp.size(); ++k)
          if (ok[k]) sx[k] = hv[q].stress(0, 0), sy[k] = hv[q].stress(1, 1), mx += sx[k], my += sy[k], ++q;
        mx /= double(q), my /= double(q);
      }
      std::printf("#   correlation of R_h=2d halo stress vs shift (d), C(s)/C(0), shifts along x and y averaged:\n#  ");
      for (int s : {0, 1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48}) {
        double cxx = 0, cyy = 0;
        long cnt = 0;
        for (int iy = 0; iy < ng; ++iy)
          for (int ix = 0; ix < ng; ++ix) {
            const std::size_t k = std::size_t(iy) * ng + ix;
            if (!ok[k]) continue;
            if (ix + s < ng && ok[k + s]) cxx += (sx[k] - mx) * (sx[k + s] - mx), cyy += (sy[k] - my) * (sy[k + s] - my), ++cnt;
            if (iy + s < ng && ok[k + std::size_t(s) * ng])
              cxx += (sx[k] - mx) * (sx[k + std::size_t(s) * ng] - mx), cyy += (sy[k] - my) * (sy[k + std::size_t(s) * ng] - my), ++cnt;
          }
        static double c0x, c0y;
        if (s == 0) c0x = cxx / cnt, c0y = cyy / cnt;
        std::printf(" %d:%.3f/%.3f", s, cxx / cnt / c0x, cyy / cnt / c0y);
      }
      std::printf("\n");
    }
    for (double rhd : rh_d) {
      const double Rh = rhd * d;
      double rmax = R - rim * d - Rh - 2 * d;
      if (const char* e = std::getenv("PROBE_RMAX")) rmax = std::min(rmax, std::atof(e) * R);
      if (rmax < 2 * Rh) continue;
      const bd::halo_estimator<Sp> H(body, {Rh, 0}, p0, C.M, h);
      std::mt19937_64 rng(12345 + long(rhd * 10));
      std::uniform_real_distribution<double> U(-1, 1);
      std::vector<vec> pts;
      while (int(pts.size()) < nprobe) {
        vec c(U(rng) * rmax, U(rng) * rmax);
        if (c.norm() < rmax) pts.push_back(c);
      }
      const auto hv = H.at_points(pts);
      std::vector<double> zloc, philoc;
      if (diag) {
        const bd::halo_estimator<Sp> HZ(body, {Rh, 0}, p0, Zt, 1.0);
        const auto hz = HZ.at_points(pts);
        for (const auto& v : hz) zloc.push_back(v.stress(0, 0) / v.stress(1, 1)), philoc.push_back(v.stress(0, 1));
      }
      double c1 = 0, c2 = 0, a1 = 0, a2 = 0, b1 = 0, b2 = 0, e1 = 0, e2 = 0, f1 = 0, f2 = 0;
      const double area = M_PI * Rh * Rh * h;
      for (std::size_t k = 0; k < pts.size(); ++k) {
        const double cnt = double(hv[k].count);
        c1 += cnt, c2 += cnt * cnt;
        const double x = hv[k].stress(0, 0), y = hv[k].stress(1, 1);
        a1 += x, a2 += x * x, b1 += y, b2 += y * y;
        const T2 s = g.clipped(C, pts[k], Rh, Lmax) / area;
        e1 += s(0, 0), e2 += s(0, 0) * s(0, 0), f1 += s(1, 1), f2 += s(1, 1) * s(1, 1);
      }
      const double m = double(pts.size());
      if (diag) {  // correlations of sigma_xx, sigma_yy with local Z and local phi; radial bins
        auto corr = [&](auto fa, auto fb) {
          double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
          for (std::size_t k = 0; k < pts.size(); ++k) {
            const double x = fa(k), y = fb(k);
            sa += x, sb += y, saa += x * x, sbb += y * y, sab += x * y;
          }
          const double ca = saa / m - sa * sa / m / m, cb = sbb / m - sb * sb / m / m;
          return (sab / m - sa * sb / m / m) / std::sqrt(ca * cb);
        };
        auto XX = [&](std::size_t k) { return hv[k].stress(0, 0); };
        auto YY = [&](std::size_t k) { return hv[k].stress(1, 1); };
        auto ZL = [&](std::size_t k) { return zloc[k]; };
        auto PL = [&](std::size_t k) { return philoc[k]; };
        double z1 = 0, z2 = 0, q1 = 0, q2 = 0;
        for (std::size_t k = 0; k < pts.size(); ++k) z1 += zloc[k], z2 += zloc[k] * zloc[k], q1 += philoc[k], q2 += philoc[k] * philoc[k];
        std::printf("#   diag R_h %.1f d: local Z %.3f sd %.3f, local phi %.4f sd %.4f; corr(xx,Z) %.2f corr(yy,Z) %.2f "
                    "corr(xx,phi) %.2f corr(yy,phi) %.2f corr(xx,yy) %.2f\n",
                    rhd, z1 / m, std::sqrt(z2 / m - z1 * z1 / m / m), q1 / m, std::sqrt(q2 / m - q1 * q1 / m / m),
                    corr(XX, ZL), corr(YY, ZL), corr(XX, PL), corr(YY, PL), corr(XX, YY));
        const int nbin = 4;
        std::printf("#   radial bins (r / rmax: mean xx, mean yy, n):");
        for (int bi = 0; bi < nbin; ++bi) {
          double sx = 0, sy = 0;
          long cnt = 0;
          for (std::size_t k = 0; k < pts.size(); ++k) {
            const double rr = pts[k].norm() / rmax;
            if (rr * rr * nbin >= bi && rr * rr * nbin < bi + 1) sx += XX(k), sy += YY(k), ++cnt;
          }
          std::printf("  [%.2f: %.3f %.3f %ld]", std::sqrt(double(bi) / nbin), sx / cnt, sy / cnt, cnt);
        }
        std::printf("\n");
      }
      auto sd = [&](double s1, double s2) { return std::sqrt(std::max(0.0, s2 / m - (s1 / m) * (s1 / m))); };
      std::printf("%d %5.1f %7.1f %5.1f | %8.4f %7.4f %8.4f %7.4f | %8.4f %7.4f %8.4f %7.4f\n", rel, rhd, c1 / m, sd(c1, c2),
                  a1 / m, sd(a1, a2) / 3, b1 / m, sd(b1, b2), e1 / m, sd(e1, e2) / 3, f1 / m, sd(f1, f2));
    }
  }
  std::printf("# total %.1f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}
