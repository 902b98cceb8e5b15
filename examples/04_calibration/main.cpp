// examples/04_calibration: from the material's (E_M, nu_M) to the beam parameters
// (E_mu, r_mu), checked on an independent sample; or the other way round; or the sweep
// that regenerates the shipped table (include/beamdem/calibration/reference_table.hpp).
//
//   calibration --E_M 5.1e9 --nu_M 0.24                  calibrate + verify (3D reference)
//   calibration --forward --E_mu 2.469e9 --r_mu 0.5      what the paper's beams give
//   calibration --sweep --dim 3 --particles 5000 --seeds 1,2,3 --csv sweep.csv
//   calibration --strength --sigma_t 1.5e6 --seeds 1,2,3   beam strength sigma_f
//
// The verification packs a new sample (--particles, --seed; the seed must differ from
// the table's seeds for the check to be independent), runs the virtual tension test of
// calibration/elastic.hpp with the calibrated beams and reports the measured E_M, nu_M.
// --strength runs the quasi-static tension test to the peak of calibration/strength.hpp
// on one sample per seed and turns the macroscopic tensile strength into sigma_f.
//
// Translation units (virtual_tests.hpp): this one reads the command line, packs the
// samples, makes the sweep's table and writes the reports; the virtual tests, elastic and
// strength, are explicitly instantiated per dimension in virtual_tests_2.cpp and
// virtual_tests_3.cpp, which keeps each compile under a minute and 1.5 GB
// (docs/build-cost.md).
#include "virtual_tests.hpp"

#include <beamdem/calibration/reference_table.hpp>
#include <beamdem/io/json.hpp>

#include "common/cli.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace cal = beamdem::calibration;

namespace {

const char* usage =
    "usage: calibration [options]\n"
    "  calibrate (default): beam parameters for a target material, verified on a new sample\n"
    "    --E_M E          target Young's modulus in Pa (default 5.1e9, lactose)\n"
    "    --nu_M nu        target Poisson ratio (default 0.24)\n"
    "  --forward          measure E_M, nu_M of given beams instead\n"
    "    --E_mu E         beam Young's modulus in Pa (default 2.469e9)\n"
    "    --r_mu r         dimensionless beam radius (default 0.5)\n"
    "  --sweep            regenerate a calibration table (prints it as C++ for reference_table.hpp)\n"
    "    --seeds a,b,..   one sample per seed (default 1,2,3)\n"
    "    --r_list r,..    r_mu values (default 0.2,0.3,...,1.0)\n"
    "    --E_mu_list E,.. extra E_mu values at r_mu = 0.5 to show E_M proportional to E_mu\n"
    "    --csv FILE       one line per test (for scripts/plot_calibration.py)\n"
    "  --strength         beam strength sigma_f for a macroscopic tensile strength (tension test to the peak)\n"
    "    --sigma_t S      macroscopic tensile strength in Pa (default 1.5e6)\n"
    "    --seeds a,b,..   one sample per seed (default 1,2,3); the scatter over them is reported\n"
    "    --weibull-m M    per-beam strength factors from a unit-mean Weibull law (default 0: equal)\n"
    "    beams: calibrated from --E_M, --nu_M unless --E_mu and --r_mu are given\n"
    "  common:\n"
    "    --dim 2|3        dimension (default 2; 2D is plane stress, thickness one mean diameter)\n"
    "    --particles N    particles per sample (default: the shipped table's sample size)\n"
    "    --seed S         seed of the verification sample (default 1001)\n"
    "    --axes K         tension along the first K axes (default 1; D for the isotropy check)\n"
    "    --min-bonds K    densified bond network: every particle first takes its K nearest candidates\n"
    "    --compress-phi C the deflated packing: pack to C > phi, then shrink the radii to phi\n"
    "    --tolerance t    relax residual / reaction (default 1e-5)\n"
    "    --json FILE      write the result as JSON\n"
    "    --version        print the library version\n"
    "    --help\n"
    "  every number is checked before any work: moduli, strengths, radii, --particles > 0;\n"
    "  --nu_M in (-1, 0.5); --axes in [1, dim]; --tolerance in [1e-9, 1e-2]; seeds in [0, 2^53]";

// Seeds are integers in [0, 2^53]: every one is exact as the double the lists and JSON carry.
constexpr long long max_seed = 9007199254740992LL;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <int D>
int run(const examples::cli& c, std::chrono::steady_clock::time_point t0) {
  auto pd = cal::packing_description::reference(D);
  pd.min_bonds = int(c.get_int("min-bonds", pd.min_bonds, 0, 64));
  // 0: off (the straight packing); else the library requires it above the target phi
  pd.compress_phi = c.get("compress-phi", 0.0, examples::range::half_open(0, 1));
  // the shipped table of this packing (nullptr: none; --sweep makes one)
  const cal::table* shipped = cal::shipped_table(pd);
  auto table_of_packing = [&]() -> const cal::table& {
    if (!shipped)
      c.fail("no shipped calibration table for the packing (" + pd.str() +
             "); make one with --sweep, or give --E_mu and --r_mu");
    return *shipped;
  };
  const long long n = c.get_int("particles", shipped ? shipped->particles : 20000, 1, 100000000);
  const auto seed = static_cast<std::uint64_t>(c.get_int("seed", 1001, 0, max_seed));
  const int axes = int(c.get_int("axes", 1, 1, D));
  // relax residual / reaction: above 1e-2 "verified" means nothing (1 is met after 0 steps)
  const double tol = c.get("tolerance", 1e-5, 1e-9, 1e-2);
  const std::string json = c.get_output_file("json", std::string());
  beamdem::io::json_object out;
  out.set("dim", D).set("particles_requested", n).set("packing", pd.str());

  if (c.flag("sweep")) {
    const auto seed_list = c.get_int_list("seeds", {1, 2, 3}, 0, max_seed);
    const std::vector<double> seeds(seed_list.begin(), seed_list.end());
    const auto rs = c.get_list("r_list", {0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0}, examples::range::above(0));
    const auto Es = c.get_list("E_mu_list", {1e9, 2.469e9, 1e10}, examples::range::above(0));
    const std::string csv = c.get_output_file("csv", std::string());
    c.check_unknown();
    std::ofstream f;
    if (!csv.empty()) {
      f.open(csv);
      f << "dim,particles,seed,r_mu,E_mu,axis,E_M,E_ratio,nu_M,residual,energy_balance,steps,seconds\n";
      if (!f) throw beamdem::error("calibration: cannot write --csv '" + csv + "'");
    }
    std::vector<std::vector<double>> nu(rs.size()), er(rs.size());
    long long n_real = 0;
    for (double sd : seeds) {
      const auto s = cal::make_sample<D>(pd, n, std::uint64_t(sd));
      n_real = s.p.size();
      std::printf("seed %.0f: %d particles, %zu bonds, phi %.4f, Z %.4f, packed in %.1f s\n", sd, int(s.p.size()),
                  s.pairs.size(), s.phi, s.Z, s.seconds);
      for (std::size_t k = 0; k < rs.size(); ++k) {
        std::vector<double> E_list{1e9};
        if (std::abs(rs[k] - 0.5) < 1e-12 && sd == seeds[0]) E_list = Es;
        for (double E : E_list) {
          std::printf("  r_mu %.3f, E_mu %.4g Pa\n", rs[k], E);
          const auto m = calib::measure(s, E, rs[k], axes, tol);
          if (E == E_list[0]) {
            nu[k].push_back(m.nu_M);
            er[k].push_back(m.E_M / E);
          }
          if (f)
            for (int a = 0; a < axes; ++a)
              f << D << ',' << n_real << ',' << sd << ',' << rs[k] << ',' << E << ',' << a << ',' << m.E_axes[a] << ','
                << m.E_axes[a] / E << ',' << m.nu_axes[a] << ',' << m.residual << ',' << m.energy << ',' << m.steps << ','
                << m.seconds << '\n' << std::flush;
        }
      }
    }
    auto mean_sd = [](const std::vector<double>& v) {
      double m = 0, q = 0;
      for (double x : v) m += x / v.size();
      for (double x : v) q += (x - m) * (x - m);
      return std::pair{m, v.size() > 1 ? std::sqrt(q / (v.size() - 1)) : 0.0};
    };
    std::printf("\n// table rows {r_mu, nu_M, nu_M_sd, E_M/E_mu, sd} over %zu seeds, %lld particles:\n", seeds.size(), n_real);
    for (std::size_t k = 0; k < rs.size(); ++k) {
      const auto [mn, sn] = mean_sd(nu[k]);
      const auto [me, se] = mean_sd(er[k]);
      std::printf("      {%.2f, %.6f, %.6f, %.7f, %.7f},\n", rs[k], mn, sn, me, se);
    }
    out.set("wall_seconds", seconds_since(t0));
    if (!json.empty()) out.write(json);
    return 0;
  }

  if (c.flag("strength")) {
    const auto seed_list = c.get_int_list("seeds", {1, 2, 3}, 0, max_seed);
    const std::vector<double> seeds(seed_list.begin(), seed_list.end());
    const double sigma_t = c.get_positive("sigma_t", 1.5e6), m_w = c.get_nonnegative("weibull-m", 0.0);
    const double E_M_t = c.get_positive("E_M", 5.1e9), nu_M_t = c.get("nu_M", 0.24, examples::range::open(-1, 0.5));
    double E_mu = c.get_positive("E_mu", 0.0), r_mu = c.get_positive("r_mu", 0.0);
    c.check_unknown();
    if (!(c.has("E_mu") && c.has("r_mu"))) {
      const auto b = cal::calibrate(E_M_t, nu_M_t, cal::fit_table(table_of_packing()));
      if (!c.has("E_mu")) E_mu = b.E_mu;
      if (!c.has("r_mu")) r_mu = b.r_mu;
    }
    beamdem::require_positive("calibration: --r_mu", r_mu);
    beamdem::require_positive("calibration: --E_mu (Pa)", E_mu);
    std::printf("micro strength: %s, %lld particles, beams E_mu = %.6g Pa, r_mu = %.5f%s; target sigma_t = %.6g Pa\n",
                pd.str().c_str(), n, E_mu, r_mu, m_w > 0 ? ", Weibull beam strengths" : "", sigma_t);
    std::vector<double> peak, first, sf;
    double worst_residual = 0;
    for (double sd : seeds) {
      const auto smp = cal::make_sample<D>(pd, n, std::uint64_t(sd));
      std::vector<double> factor;
      if (m_w > 0) factor = beamdem::weibull_factors<double>(smp.pairs.size(), m_w, std::uint64_t(sd));
      cal::strength_options so;
      const auto r = calib::tension_peak(smp, E_mu, r_mu, factor, so);
      peak.push_back(r.peak_ratio);
      first.push_back(r.first_ratio);
      sf.push_back(cal::beam_strength_for(sigma_t, r));
      worst_residual = std::max(worst_residual, r.worst_residual);
      std::printf("  seed %.0f: %d particles, %zu bonds; sigma_peak / sigma_f = %.5f after %ld broken beams (first failure at %.5f), "
                  "%ld events, %lld relax steps, %.1f s -> sigma_f = %.6g Pa\n",
                  sd, int(smp.p.size()), smp.pairs.size(), r.peak_ratio, r.events_to_peak, r.first_ratio, r.events,
                  (long long)r.steps, r.seconds, sf.back());
      std::fflush(stdout);
    }
    auto mean = [](const std::vector<double>& v) {
      double m = 0;
      for (double x : v) m += x / double(v.size());
      return m;
    };
    auto sdev = [&](const std::vector<double>& v) {
      const double m = mean(v);
      double q = 0;
      for (double x : v) q += (x - m) * (x - m);
      return v.size() > 1 ? std::sqrt(q / double(v.size() - 1)) : 0.0;
    };
    const double ratio = mean(peak), sigma_f = sigma_t / ratio;
    std::printf("sigma_peak / sigma_f = %.5f +- %.5f (sd over %zu seeds, CV %.3f); first failure %.5f; "
                "sigma_f = sigma_t / ratio = %.6g Pa\n",
                ratio, sdev(peak), seeds.size(), sdev(peak) / ratio, mean(first), sigma_f);
    out.set("E_mu", E_mu).set("r_mu", r_mu).set("sigma_t", sigma_t).set("weibull_m", m_w).set("seeds", seeds);
    out.set("peak_ratio", ratio).set("peak_ratio_sd", sdev(peak)).set("peak_ratios", peak).set("first_ratio", mean(first));
    out.set("sigma_f", sigma_f).set("sigma_f_seeds", sf).set("worst_residual", worst_residual);
    out.set("wall_seconds", seconds_since(t0));
    if (!json.empty()) out.write(json);
    return 0;
  }

  const double E_M_target = c.get_positive("E_M", 5.1e9);
  const double nu_M_target = c.get("nu_M", 0.24, examples::range::open(-1, 0.5));
  double E_mu = c.get_positive("E_mu", 2.469e9), r_mu = c.get_positive("r_mu", 0.5);
  const bool forward = c.flag("forward");
  c.check_unknown();
  if (!forward) {
    const cal::table& ref = table_of_packing();
    const cal::fit F = cal::fit_table(ref);
    const auto b = cal::calibrate(E_M_target, nu_M_target, F);
    E_mu = b.E_mu;
    r_mu = b.r_mu;
    std::printf("table: %s, %lld particles x %zu seeds; f rms %.2g (r_mu), h rms %.2g (relative); nu_M range [%.4f, %.4f]\n",
                pd.str().c_str(), (long long)ref.particles, ref.seeds.size(), F.f_rms, F.h_rms, F.nu_min, F.nu_max);
    std::printf("calibrated: E_mu = %.6g Pa, r_mu = %.5f for E_M = %.6g Pa, nu_M = %.4f\n", E_mu, r_mu, E_M_target,
                nu_M_target);
    out.set("target_E_M", E_M_target).set("target_nu_M", nu_M_target);
    out.set("nu_M_min", F.nu_min).set("nu_M_max", F.nu_max).set("f_rms", F.f_rms).set("h_rms", F.h_rms);
  }
  const auto s = cal::make_sample<D>(pd, n, seed);
  std::printf("sample: seed %llu, %d particles, %zu bonds, core phi %.4f Z %.4f, global phi %.4f Z %.4f, %d packings in %.1f s\n",
              (unsigned long long)seed, int(s.p.size()), s.pairs.size(), s.phi, s.Z, s.phi_global, s.Z_global, s.packings, s.seconds);
  const auto m = calib::measure(s, E_mu, r_mu, axes, tol);
  std::printf("%s: E_mu = %.6g Pa, r_mu = %.5f -> E_M = %.6g Pa, nu_M = %.5f\n", forward ? "forward" : "verified", E_mu,
              r_mu, m.E_M, m.nu_M);
  if (!forward)
    std::printf("errors: E_M %+.3f %%, nu_M %+.3f %%\n", 100 * (m.E_M / E_M_target - 1), 100 * (m.nu_M / nu_M_target - 1));
  out.set("E_mu", E_mu).set("r_mu", r_mu).set("E_M", m.E_M).set("nu_M", m.nu_M);
  out.set("E_M_reaction", m.E_reaction).set("E_M_axes", m.E_axes).set("nu_M_axes", m.nu_axes);
  if (!forward) out.set("E_M_error", m.E_M / E_M_target - 1).set("nu_M_error", m.nu_M / nu_M_target - 1);
  out.set("particles", int(s.p.size())).set("bonds", (long long)s.pairs.size()).set("phi", s.phi).set("Z", s.Z);
  out.set("seed", (long long)seed).set("relax_steps", m.steps).set("relax_residual", m.residual);
  out.set("energy_balance", m.energy).set("kinetic_ratio", m.kinetic).set("packings", s.packings).set("pack_seconds", s.seconds).set("test_seconds", m.seconds);
  out.set("wall_seconds", seconds_since(t0));
  if (!json.empty()) out.write(json);
  std::printf("wall %.1f s\n", seconds_since(t0));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    // a bad option exits with status 2 (cli::fail) before any work; errors of the run: 1
    const examples::cli c(argc, argv, usage);
    const int dim = int(c.get_int("dim", 2, 2, 3));
    return dim == 2 ? run<2>(c, t0) : run<3>(c, t0);
  } catch (const std::exception& e) {
    return examples::exit_status(e);
  }
}
