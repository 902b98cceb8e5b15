// tools/surface_correction.cpp: does restoring the stiffness the drill took from the
// particles at a hole's edge lift K0, K1 (docs/diametral-compression.md, "The skin")?
//
// A drilled hole removes the particles whose centres lie in it, and with them the bonds
// the surviving particles at the cut had into the hole. Those particles keep neighbours on
// one side only: a skin softer than the bulk. This diagnostic builds the test twice on the
// same packing:
//   - as the scene does (drilled, bonded on the holed body);
//   - the same with the energy-based surface correction of peridynamics (Le and Bobaru,
//     Comput. Mech. 61, 2018), which gives the beams at the cut the stiffness of the bonds
//     the drill took (method: packing/surface_correction.hpp, docs/model.md).
// The correction is the scene option diametral_compression_options::surface_correction
// (packing/surface_correction.hpp); this tool runs both builds on one packing and prints
// K0, K1 through the halo mean and the boundary-corrected halo for each, beside the ring
// (point values and through the same estimator). Not built by CMake:
//
//   g++ -std=c++20 -O3 -march=native -DNDEBUG -fopenmp -Iinclude -I/usr/include/eigen3 tools/surface_correction.cpp -o /tmp/surface_correction
// (the flags of the Release build: -O2 packs differently in the last bits, e.g. 19,935
// discs instead of the main job's 19,934 at 20,000 seed 1 with --compress-phi 0.835)
//   /tmp/surface_correction DIM PARTICLES SEED LAMBDA [COMPRESS_PHI=0] [HALOS=0.1,0.2,0.3] [ONLY=both]
//
// ONLY = drilled or corrected runs one of the two. PARTICLES = 0: the reference tablet's
// 240 um spheres (the main job's --full).
#include <beamdem/analytic/ring.hpp>
#include <beamdem/calibration/reference_table.hpp>
#include <beamdem/scenes/diametral_compression.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace bd = beamdem;

template <int D>
int run(long N, unsigned seed, double lambda, double compress_phi, const std::vector<double>& halos, int only) {
  using Sp = bd::space<D, double>;
  using vector = typename Sp::vector;
  const auto bp = bd::calibration::calibrate(5.1e9, 0.24, bd::calibration::reference_table(D));
  bd::diametral_compression_options o;
  o.particles = N;
  o.seed = seed;
  o.lambda = lambda;
  o.compress_phi = compress_phi;
  o.E_mu = bp.E_mu;
  o.r_mu = bp.r_mu;
  o.tolerance = 1e-4;
  const double R = o.R, h = o.h, a = lambda * R;

  for (int corrected = 0; corrected < 2; ++corrected) {
    if (only >= 0 && corrected != only) continue;
    o.surface_correction = corrected;
    bd::diametral_compression<Sp> test(o);
    const auto pref = test.reference_particles();
    const auto& sc = test.surface_correction();
    const long ncorr = long(sc.beams_scaled);
    const double cmean = sc.mean_factor, cmax = sc.max_factor;
    const auto res = test.solve();
    const double pu = test.stress_unit(res.F);
    const auto M = test.zhou();
    const bd::analytic::ring<double> ring(R, h, res.F, lambda);
    std::printf("%dD N=%d seed=%u lambda=%g %s: %ld beams scaled (mean %.3f, max %.3f), %ld FIRE steps, balance %.1e\n",
                D, test.get_scene().p.size(), seed, lambda, corrected ? "corrected" : "as drilled", ncorr, cmean, cmax,
                res.steps, res.balance);
    // K0 at (+-a, 0), K1 at (0, +-a), each the mean of its two symmetric points (as the main job)
    auto pt = [](double x, double y) {
      vector c = vector::Zero();
      c(0) = x, c(1) = y;
      return c;
    };
    const std::vector<vector> kp{pt(a, 0), pt(-a, 0), pt(0, a), pt(0, -a)};
    auto kpair = [&](const std::vector<bd::halo_value<D>>& v) {
      return std::array<double, 2>{0.5 * (v[0].stress(1, 1) + v[1].stress(1, 1)) / pu,
                                   -0.5 * (v[2].stress(0, 0) + v[3].stress(0, 0)) / pu};
    };
    const auto scf = bd::analytic::ring_scf(lambda);
    for (double hr : halos) {
      const bd::halo_estimator<Sp> est(test.body(), bd::halo_shape{hr * a, 0.8 * h}, pref, M, h);
      const auto km = kpair(est.at_points(kp)), kl = kpair(est.at_points_linear(kp));
      const auto rh0 = ring.halo(a, 0, hr * a, 1e-7), rh1 = ring.halo(0, a, hr * a, 1e-7);
      const auto rl0 = ring.halo_linear(a, 0, hr * a, 1e-7), rl1 = ring.halo_linear(0, a, hr * a, 1e-7);
      const double K0h = rh0.stress.yy / pu, K1h = -rh1.stress.xx / pu;
      const double K0l = rl0.stress.yy / pu, K1l = -rl1.stress.xx / pu;
      std::printf("  R_h/a %.3f  mean K0 %.3f K1 %.3f (/ring halo %.3f %.3f, /point %.3f %.3f)"
                  "  linear K0 %.3f K1 %.3f (/ring linear %.3f %.3f, /point %.3f %.3f)\n",
                  hr, km[0], km[1], km[0] / K0h, km[1] / K1h, km[0] / scf.K0, km[1] / scf.K1, kl[0], kl[1], kl[0] / K0l,
                  kl[1] / K1l, kl[0] / scf.K0, kl[1] / scf.K1);
    }
    std::fflush(stdout);
  }
  return 0;
}

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s DIM PARTICLES SEED LAMBDA [COMPRESS_PHI=0] [HALOS=0.1,0.2,0.3] [ONLY=both|drilled|corrected]\n", argv[0]);
    return 2;
  }
  const int dim = std::atoi(argv[1]);
  const long N = std::atol(argv[2]);
  const unsigned seed = unsigned(std::atol(argv[3]));
  const double lambda = std::atof(argv[4]);
  const double cphi = argc > 5 ? std::atof(argv[5]) : 0;
  std::vector<double> halos;
  std::stringstream ss(argc > 6 ? argv[6] : "0.1,0.2,0.3");
  for (std::string t; std::getline(ss, t, ',');) halos.push_back(std::atof(t.c_str()));
  const std::string which = argc > 7 ? argv[7] : "both";
  const int only = which == "drilled" ? 0 : which == "corrected" ? 1 : -1;
  try {
    return dim == 3 ? run<3>(N, seed, lambda, cphi, halos, only) : run<2>(N, seed, lambda, cphi, halos, only);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
