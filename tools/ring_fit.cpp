// tools/ring_fit.cpp: which hole radius does the DEM field of a holed tablet follow?
//
// Reads profile_x.csv (sigma_yy* along x) and profile_y.csv (sigma_xx* along y) of a
// diametral_compression run with a hole and fits the ring solution of an effective hole
// lambda' = lambda + delta / R to the DEM values away from the hole edge (r >= a + 2 R_h,
// so the halo does not reach the edge) and away from the loads (r <= r_max R). Prints the
// best lambda', delta in mean diameters, and the relative L2 misfits ||DEM - ring|| / ||ring||
// of the nominal and fitted rings.
// Not built by CMake (a diagnostic for docs/diametral-compression.md):
//
//   g++ -std=c++20 -O2 -Iinclude -I/usr/include/eigen3 tools/ring_fit.cpp -o /tmp/ring_fit
//   /tmp/ring_fit OUT_DIR LAMBDA HALO_OVER_R MEAN_DIAMETER_OVER_R [R_MAX=0.75]
#include <beamdem/analytic/ring.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

struct sample {
  double s, dem;
  int axis;  // 0: along x (sigma_yy), 1: along y (sigma_xx)
};

static std::vector<sample> read(const std::string& file, int axis) {
  std::ifstream f(file);
  if (!f) {
    std::fprintf(stderr, "cannot read %s\n", file.c_str());
    std::exit(1);
  }
  std::vector<sample> out;
  std::string line;
  std::getline(f, line);
  while (std::getline(f, line)) {
    std::stringstream ss(line);
    std::string a, b;
    std::getline(ss, a, ',');
    std::getline(ss, b, ',');
    out.push_back({std::stod(a), std::stod(b), axis});
  }
  return out;
}

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: ring_fit OUT_DIR LAMBDA HALO_OVER_R MEAN_DIAMETER_OVER_R [R_MAX]\n");
    return 2;
  }
  const std::string dir = argv[1];
  const double lambda = std::atof(argv[2]), halo = std::atof(argv[3]), d = std::atof(argv[4]);
  const double r_max = argc > 5 ? std::atof(argv[5]) : 0.75;
  auto all = read(dir + "/profile_x.csv", 0);
  for (auto& s : read(dir + "/profile_y.csv", 1)) all.push_back(s);
  std::vector<sample> use;
  for (const auto& s : all)
    if (std::abs(s.s) >= lambda + 2 * halo && std::abs(s.s) <= r_max) use.push_back(s);
  auto misfit = [&](double lam, int axis) {
    const beamdem::analytic::ring<double> r(1, 1, 1, lam);
    double e = 0, n = 0;
    for (const auto& s : use) {
      if (axis >= 0 && s.axis != axis) continue;
      const auto t = s.axis == 0 ? r.normalised_stress(s.s, 0).yy : r.normalised_stress(0, s.s).xx;
      e += std::pow(s.dem - t, 2), n += t * t;
    }
    return std::sqrt(e / n);  // relative L2 misfit: ||dem - ring|| / ||ring||
  };
  double fitted = lambda;
  std::printf("%zu points with %.3f <= |s| <= %.2f (R)\n", use.size(), lambda + 2 * halo, r_max);
  for (int axis = -1; axis <= 1; ++axis) {
    double best = lambda, best_e = misfit(lambda, axis);
    const double e0 = best_e;
    for (double lam = lambda; lam <= std::min(lambda + 0.05, lambda + 2 * halo - 1e-9); lam += 2.5e-4) {
      const double e = misfit(lam, axis);
      if (e < best_e) best_e = e, best = lam;
    }
    if (axis < 0) fitted = best;
    std::printf("%-10s lambda' = %.4f (delta = %.4f R = %.2f d); relative L2 misfit %.2f %% (nominal ring %.2f %%)\n",
                axis < 0 ? "both" : axis == 0 ? "along x" : "along y", best, best - lambda, (best - lambda) / d,
                100 * best_e, 100 * e0);
  }
  // What the fitted ring predicts for the halo readings at P0 = (a, 0), P1 = (0, a): the
  // material between a and a' carries no stress, and the halo divides by its volume clipped
  // at the nominal a (as the estimator does).
  const beamdem::analytic::ring<double> nominal(1, 1, 1, lambda), eff(1, 1, 1, fitted);
  const double pi = 3.141592653589793;
  std::printf("halo reading at the hole edge predicted by the ring of lambda' = %.4f (nominal ring over the same halo):\n", fitted);
  std::printf("  R_h / a      K0 (nominal)      K1 (nominal)\n");
  for (double x : {0.04, 0.06, 0.08, 0.1, 0.15, 0.2, 0.3}) {
    const double rh = x * lambda;
    auto predict = [&](double cx, double cy, int comp) {
      const auto m = eff.halo(cx, cy, rh, 1e-7);
      const auto n = nominal.halo(cx, cy, rh, 1e-7);
      const double se = comp == 1 ? m.stress.yy : -m.stress.xx, sn = comp == 1 ? n.stress.yy : -n.stress.xx;
      return std::pair{pi * se * m.area / n.area, pi * sn};  // stress unit F / (pi R h) = 1 / pi
    };
    if (rh <= fitted - lambda) {  // the halo does not reach the effective body
      std::printf("  %6.3f   (halo inside the skin)\n", x);
      continue;
    }
    const auto [k0, k0n] = predict(lambda, 0, 1);
    const auto [k1, k1n] = predict(0, lambda, 0);
    std::printf("  %6.3f   %7.3f (%7.3f)   %7.3f (%7.3f)\n", x, k0, k0n, k1, k1n);
  }
}
