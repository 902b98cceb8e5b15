// examples/05_diametral_compression: THE MAIN JOB. The diametral compression (Brazilian)
// test of a tablet, with or without a central hole: pack, bond, load quasi-statically,
// estimate the stress field with the halo, and compare with the closed forms.
//
//   diametral_compression                          2D disc of 100,000 discs, no hole (~1 min)
//   diametral_compression --lambda 0.4             with a hole: K0, K1 against the ring
//   diametral_compression --dim 3 --particles 20000
//   diametral_compression --full                   the 2M-particle reference tablet (hours)
//
// Output folder (--out, default out/diametral_compression): summary.json, profile_x.csv
// (sigma_yy* along x), profile_y.csv (sigma_xx* along y), stress.vtk (particles with
// per-particle Zhou stress and halo stress, normalised), plots via scripts/plot_diametral.py.
// docs/diametral-compression.md explains the test, the quasi-static path and the results.
#include "common/cli.hpp"

#include <beamdem/calibration/reference_table.hpp>

#include <beamdem/analytic/brazilian_disc.hpp>
#include <beamdem/analytic/ring.hpp>
#include <beamdem/io/csv.hpp>
#include <beamdem/io/json.hpp>
#include <beamdem/effects/contacts.hpp>
#include <beamdem/scenes/diametral_fracture.hpp>
#include <beamdem/io/vtk.hpp>
#include <beamdem/scenes/diametral_compression.hpp>
#include <beamdem/stress/michell_fit.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <string>
#include <type_traits>
#include <unistd.h>
#include <vector>

namespace {

namespace bd = beamdem;
using clock_type = std::chrono::steady_clock;

const char* usage =
    "usage: diametral_compression [options]\n"
    "  --dim 2|3        2D disc of discs or 3D tablet (default 2)\n"
    "  --R R            tablet radius in m (default 0.02)\n"
    "  --h h            tablet height in m (default 0.016; 2D: thickness for normalisation)\n"
    "  --lambda L       hole radius / tablet radius in [0, 1) (default 0)\n"
    "  --particles N    about N particles (default 100000 in 2D, 20000 in 3D); sets the\n"
    "                   mean diameter\n"
    "  --halo X         halo radius: R_h = X R without hole (default 0.08),\n"
    "                   R_h = X a with a hole (default 0.1)\n"
    "  --halo-height Y  3D halo height h_h = Y h (default 0.8)\n"
    "  --halo-sweep X,Y,...  also read the same equilibrium with these halo ratios\n"
    "                   (centre stresses, or K0 and K1 with a hole) beside the closed\n"
    "                   form averaged over each halo; JSON keys halo_sweep_*\n"
    "  --halo-height-sweep Y,Z,...  3D: the same with these halo heights h_h / h at the\n"
    "                   default radius (the stress through the thickness); halo_height_sweep_*\n"
    "  --fit-outer X    also fit the plane elastic field (Michell series) to the region\n"
    "                   r <= X R and read it at the centre (JSON sigma_*_center_fit), or\n"
    "                   with a hole, the field of a traction-free hole to a <= r <= X R and\n"
    "                   read K0, K1 at its edge (JSON K0_fit, K1_fit), each beside the\n"
    "                   closed form through the same fit (stress/michell_fit.hpp; default\n"
    "                   X = 0.8 in 2D without a hole, else lambda + 0.6 (1 - lambda); 0:\n"
    "                   that second, the library's)\n"
    "  --fit-modes N    Michell modes n = 2, 4, ..., 2N of that fit (default 8)\n"
    "  --reading R      which estimator the summary's sigma_xx_center, sigma_yy_center,\n"
    "                   K0 and K1 report: fit (the Michell fit above, the default) or\n"
    "                   halo (the halo of --halo); both are always written as *_fit and\n"
    "                   *_halo (docs/diametral-compression.md, \"Which reading\")\n"
    "  --phi F          target solid fraction (default 0.82 in 2D; 3D 0.64, stepping down\n"
    "                   to 0.62 and 0.60 where a small tablet jams before 0.64)\n"
    "  --compress-phi C pack to fraction C > phi, then shrink the radii to phi: a\n"
    "                   homogeneous packing without the voids left below jamming\n"
    "                   (docs/packing.md, \"Compress, then deflate\"; default 0.835 in\n"
    "                   2D without --phi, whose calibration is shipped; 0: off, the 3D\n"
    "                   default)\n"
    "  --Z Z            target mean cardinal number of the bonds (default 5 in 2D, 7.5\n"
    "                   in 3D); calibrations are shipped for the default packings, so\n"
    "                   another Z keeps the normalised stresses but not F (a note says so)\n"
    "  --min-bonds K    every particle first takes its K nearest candidates (default 3)\n"
    "  --bond-reach G   ... each within gap G = distance / (R_i + R_j) - 1 (default 0.3)\n"
    "  --float          run packing, relaxation and stress in single precision (the\n"
    "                   closed forms stay double; --to-failure needs double)\n"
    "  --packed-hole    pack against the hole wall instead of drilling the hole into a\n"
    "                   packed tablet (the default; docs/diametral-compression.md)\n"
    "  --surface-correction  drilled hole: give the particles at the cut the stiffness of\n"
    "                   the bonds the drill took (energy-based surface correction, docs/\n"
    "                   model.md; bonds the undrilled tablet too); JSON surface_correction_*\n"
    "  --alpha A        contact half-angle in rad (default max(A0, 3 mean diameters / R),\n"
    "                   A0 = 0.025 in 2D, 0.05 in 3D)\n"
    "  --alpha-min A0   that floor A0 in rad\n"
    "  --strain E       platen displacement / R on each side (default 1e-5)\n"
    "  --tol T          equilibrium: residual force / F (default 1e-4)\n"
    "  --max-steps N    FIRE step budget; beyond it the run fails (default 2000000)\n"
    "  --solver S       quasi-static path: direct (Newton on a sparse LDLT factor of the\n"
    "                   bonds' tangent stiffness, integrate/direct_static.hpp: 2D runs in\n"
    "                   seconds, memory grows with the factor; JSON direct_*; the 2D\n"
    "                   default) or fire (FIRE relaxation, the 3D default)\n"
    "  --E_M E          material Young's modulus in Pa (default 5.1e9, lactose)\n"
    "  --nu_M nu        material Poisson ratio (default 0.24)\n"
    "  --E_mu E         beam Young's modulus in Pa (default: calibrated from E_M, nu_M)\n"
    "  --r_mu r         beam radius ratio (default: calibrated from nu_M)\n"
    "  --seed S         packing seed (default 1)\n"
    "  --full           the reference tablet of the paper: 3D, R = 2 cm, h = 1.6 cm, mean\n"
    "                   diameter 240 um (1.38 million spheres at phi 0.64: about 12 minutes\n"
    "                   and 2 GB on 2 cores; the paper quotes 2 million)\n"
    "  --out DIR        output folder (default out/diametral_compression)\n"
    "  --json FILE      also write the summary to FILE\n"
    "  --no-plot        do not run scripts/plot_diametral.py\n"
    "  --no-vtk         do not write stress.vtk\n"
    "  --to-failure     then load the tablet dynamically until it breaks (docs/strength.md):\n"
    "                   F_max, sigma_t = F_max / (pi R h), the loading curve\n"
    "                   (fracture_curve.csv) and the broken beams (broken_bonds.csv)\n"
    "  --sigma-f S      beam tensile strength in Pa for --to-failure (default 2e7;\n"
    "                   illustrative, not calibrated)\n"
    "  --weibull-m M    per-beam strengths from a unit-mean Weibull law of modulus M\n"
    "                   (default 0: all beams equal)\n"
    "  --criterion C    beam failure criterion for --to-failure: beam (the beam's own\n"
    "                   N/S + |M| a/I, default) or local (the local stress across the beam,\n"
    "                   n . sigma . n, over --smoothing bond rings; docs/model.md)\n"
    "  --smoothing K    bond rings of the local criterion's stress halo (default 3)\n"
    "  --rate X         platen displacement / R per wave transit (default 2e-5)\n"
    "  --stop-after N   with --to-failure: stop once N beams broke (initiation studies)\n"
    "  --contacts       broken pairs that touch interact by contact (k_n of a mean beam,\n"
    "                   k_t = 0.5 k_n, friction mu = 0.5)\n"
    "  --sprung-platens push the contact zones through springs as a uniform traction (the\n"
    "                   load of the closed form) instead of rigid, stuck zones, which read\n"
    "                   the centre low by about 1 % at alpha 0.05 (docs/diametral-\n"
    "                   compression.md, \"Sprung platens\"); with --to-failure it needs\n"
    "                   --contacts\n"
    "  --help";

struct args {
  int dim = 2;
  std::string calibration_packing;  ///< the packing of the shipped table the beams come from
  struct {
    bool set = false;  ///< 2D default deflated packing: pack straight if it jams
    double E_mu = 0, r_mu = 0;
    std::string calibration;
  } plain_fallback;
  bd::diametral_compression_options o;
  double halo = 0, halo_height = 0.8;
  double fit_outer = 0;  ///< Michell fit: r_out / R (0: the library default)
  int fit_modes = 8;     ///< Michell fit: modes
  std::string reading = "fit";  ///< the estimator behind the summary's headline keys: fit or halo
  std::vector<double> halo_sweep;         ///< extra halo ratios evaluated on the same equilibrium
  std::vector<double> halo_height_sweep;  ///< extra 3D halo heights h_h / h, same equilibrium
  bool full = false, plot = true, vtk = true;
  bool to_failure = false, contacts = false;
  bool single = false;  ///< --float: the whole test in single precision
  double sigma_f = 2e7, weibull_m = 0, rate = 2e-5;
  std::string criterion = "beam";
  long stop_after = 0;
  int smoothing = 3;
  std::string out = "out/diametral_compression", json;
};

/// A progress bar with ETA on stderr (redrawn in place on a terminal, a line per 10 %
/// otherwise).
class progress_bar {
public:
  explicit progress_bar(std::string label) : label_(std::move(label)), tty_(isatty(2)) {}
  void update(double frac, double seconds, const std::string& extra) {
    frac = std::clamp(frac, 0.0, 1.0);
    const int width = 30, fill = static_cast<int>(frac * width + 0.5);
    const double eta = frac > 0.02 ? seconds * (1 - frac) / frac : -1;
    char eta_s[32];
    if (eta < 0) std::snprintf(eta_s, sizeof eta_s, "--");
    else std::snprintf(eta_s, sizeof eta_s, "%.0f s", eta);
    if (!tty_ && frac < 1 && static_cast<int>(frac * 10) == last_decile_) return;
    last_decile_ = static_cast<int>(frac * 10);
    std::fprintf(stderr, "%s%s [%s%s] %3.0f%%  %.0f s, ETA %s  %s%s", tty_ ? "\r" : "", label_.c_str(),
                 std::string(fill, '#').c_str(), std::string(width - fill, '.').c_str(), 100 * frac, seconds, eta_s,
                 extra.c_str(), tty_ ? "   " : "\n");
    std::fflush(stderr);
  }
  void done() {
    if (tty_) std::fprintf(stderr, "\n");
  }

private:
  std::string label_;
  bool tty_;
  int last_decile_ = -1;
};

double seconds_since(clock_type::time_point t) { return std::chrono::duration<double>(clock_type::now() - t).count(); }

/// Appends normalised per-particle fields to the legacy VTK file written by write_vtk.
void append_vtk_scalars(const std::string& path, const std::vector<std::pair<std::string, std::vector<double>>>& fields) {
  std::ofstream f(path, std::ios::binary | std::ios::app);
  if (!f) bd::detail::fail("cannot append to ", path);
  for (const auto& [name, v] : fields) {
    f << "SCALARS " << name << " double 1\nLOOKUP_TABLE default\n";
    for (double x : v) bd::detail::vtk_put<double>(f, x, true);
    f << '\n';
  }
  if (!f) bd::detail::fail("writing ", path, " failed");
}

/// The run to failure of the same tablet (scenes/diametral_fracture.hpp).
template <int D, class Crit, class... Extra>
void fracture_run(const args& a, const bd::diametral_compression<bd::space<D, double>>& test, bd::io::json_object& js,
                  Crit crit, Extra... extra) {
  using Sp = bd::space<D, double>;
  if (a.weibull_m != 0) crit.factor = bd::weibull_factors<double>(test.network().pairs.size(), a.weibull_m, a.o.seed);
  bd::fracture_options fo;
  fo.rate = a.rate;
  fo.sprung_platens = test.sprung();
  fo.stop_after_broken = a.stop_after;
  bd::diametral_fracture<Sp, Crit, Extra...> f(test, std::move(crit), fo, std::move(extra)...);
  std::printf("\n  to failure   %s strength sigma_f = %.4g Pa%s, %s platen speed %.4g m/s (%.2g R per transit of %.3g s)\n",
              a.criterion == "local" ? "local tensile stress" : "beam", a.sigma_f, a.weibull_m != 0 ? " (Weibull)" : "",
              test.sprung() ? "sprung (uniform traction)" : "rigid", f.platen_speed(), a.rate, f.transit_time());
  progress_bar bar("loading");
  const auto r = f.run([&](const bd::fracture_point& q) {
    char extra_s[96];
    std::snprintf(extra_s, sizeof extra_s, "F %.4g N, %ld broken, balance %.1e", q.F, q.broken, q.balance_error());
    bar.update(std::min(1.0, q.delta / (a.o.R * fo.max_strain)), 0.0, extra_s);
  });
  bar.done();
  std::printf("               F_max = %.6g N at delta = %.4g m (first failure at F = %.6g N), sigma_t = F_max / (pi R h) = %.6g Pa\n",
              r.F_max, r.delta_at_peak, r.F_first, r.sigma_t);
  const char* end = r.failed ? "load dropped below half the peak"
                    : (a.stop_after > 0 && r.broken_bonds >= a.stop_after) ? "stopped at --stop-after"
                                                                            : "no failure up to max_strain";
  std::printf("               %ld broken beams (%.2f %%), %s; energy balance |W - (U + K + D + E_b)| / W <= %.2e at every output\n",
              r.broken_bonds, 100 * r.broken_fraction, end, r.energy_balance_error);
  std::printf("               %ld steps of %.3g s (dt_crit %.3g s), %.1f s\n", r.steps, r.dt, r.dt_crit, r.seconds);
  bd::io::csv_table curve({"time", "delta", "F", "W", "U", "K", "D", "E_broken", "broken", "balance_error"});
  for (const auto& q : r.curve)
    curve.add({q.time, q.delta, q.F, q.W, q.U, q.K, q.D, q.E_broken, double(q.broken), q.balance_error()});
  curve.write(a.out + "/fracture_curve.csv");
  std::vector<std::string> cols{"time", "x", "y"};
  if (D == 3) cols.push_back("z");
  cols.push_back("mode");
  bd::io::csv_table broken(cols);
  for (const auto& b : f.bonds_effect().broken_log) {
    std::vector<double> row{double(b.time), double(b.position(0)), double(b.position(1))};
    if (D == 3) row.push_back(double(b.position(D - 1)));
    row.push_back(double(static_cast<int>(b.mode)));
    broken.add(row);
  }
  broken.write(a.out + "/broken_bonds.csv");
  js.set("F_max", r.F_max).set("sigma_t", r.sigma_t).set("broken_bonds", static_cast<long long>(r.broken_bonds));
  js.set("energy_balance_error", r.energy_balance_error).set("F_first", r.F_first).set("failed", r.failed);
  js.set("delta_at_peak", r.delta_at_peak).set("sigma_f", a.sigma_f).set("weibull_m", a.weibull_m).set("rate", a.rate);
  js.set("platens", test.sprung() ? "sprung" : "rigid").set("criterion", a.criterion);
  if (a.criterion == "local") js.set("smoothing", static_cast<long long>(a.smoothing));
  js.set("contacts", a.contacts).set("fracture_steps", static_cast<long long>(r.steps)).set("fracture_seconds", r.seconds);
}

/// The run to failure with the criterion the options name.
template <int D, class... Extra>
void fracture_with(const args& a, const bd::diametral_compression<bd::space<D, double>>& test, bd::io::json_object& js,
                   Extra... extra) {
  if (a.criterion == "beam") return fracture_run<D>(a, test, js, bd::max_tensile_stress<double>(a.sigma_f), std::move(extra)...);
  // the local stress's volumes: each particle's share of the body at its measured solid fraction
  const auto& o = test.options();
  const auto p = test.reference_particles();
  double v = 0;
  for (bd::index i = 0; i < p.size(); ++i) {
    const double r = p.radius(i);
    v += D == 3 ? 4.0 / 3.0 * std::numbers::pi * r * r * r : std::numbers::pi * r * r * o.h;
  }
  const double phi = v / (std::numbers::pi * o.R * o.R * (1 - o.lambda * o.lambda) * o.h);
  return fracture_run<D>(a, test, js, bd::local_tensile_stress<double>(a.sigma_f, phi, o.h, a.smoothing), std::move(extra)...);
}

template <int D>
void fracture(const args& a, const bd::diametral_compression<bd::space<D, double>>& test, bd::io::json_object& js) {
  using Sp = bd::space<D, double>;
  if (!a.contacts) return fracture_with<D>(a, test, js);
  // contact stiffness of a beam of the mean size: k_n = E_mu pi a^2 / L, a = r_mu d / 2, L = d
  const double d = test.mean_diameter(), ab = a.o.r_mu * d / 2;
  bd::contact_parameters<double> cp;
  cp.k_n = a.o.E_mu * std::numbers::pi * ab * ab / d;
  cp.kt_ratio = 0.5;  // friction mu = 0.5, an illustrative powder value
  cp.mu = 0.5;
  return fracture_with<D>(a, test, js, bd::contacts<Sp>(cp));
}

template <int D, class T>
int run(const args& a) {
  using Sp = bd::space<D, T>;
  using vector = typename Sp::vector;
  const auto t_start = clock_type::now();
  auto o = a.o;  // o.phi is settled by the packing below
  const double R = o.R, h = o.h, lambda = o.lambda, hole = lambda * R;
  const bool with_hole = lambda > 0;
  const double halo_ratio = a.halo > 0 ? a.halo : (with_hole ? 0.1 : 0.08);
  const double R_h = halo_ratio * (with_hole ? hole : R);
  const bd::halo_shape shape{R_h, a.halo_height * h};

  std::printf("diametral compression %dD: R = %g m, h = %g m, lambda = %g, E_mu = %g Pa, r_mu = %g\n", D, R, h, lambda,
              o.E_mu, o.r_mu);
  std::fprintf(stderr, "packing and bonding ...\n");
  bd::pack_report<T> rep;
  // 3D without --phi: 0.64, the reference fraction, where the packing reaches it; small
  // tablets (a large share of looser wall layers) jam below it and step down to 0.62, 0.60.
  // 2D with the default deflated packing: a small disc (about 1,000 discs, a large share
  // of wall layer) jams before 0.835 and is packed straight to phi instead, with the
  // beams of that packing's calibration
  struct attempt {
    double phi, compress_phi;
  };
  std::vector<attempt> tries{{o.phi, o.compress_phi}};
  if (D == 3 && o.phi == 0 && o.compress_phi == 0)  // with --compress-phi: no retry, its error names it
    tries = {{0.64, 0}, {0.62, 0}, {0.60, 0}};
  if (a.plain_fallback.set) tries.push_back({o.phi, 0});
  std::string calibration_packing = a.calibration_packing;
  std::optional<bd::diametral_compression<Sp>> built;
  double pack_seconds = 0;
  for (std::size_t k = 0; k < tries.size(); ++k) {
    o.phi = tries[k].phi;
    if (tries[k].compress_phi != o.compress_phi) {
      o.compress_phi = tries[k].compress_phi;
      o.E_mu = a.plain_fallback.E_mu, o.r_mu = a.plain_fallback.r_mu;
      calibration_packing = a.plain_fallback.calibration;
    }
    const auto t_try = clock_type::now();
    try {
      built.emplace(o, &rep);
      pack_seconds += rep.seconds;
      break;
    } catch (const bd::pack_jammed& e) {
      pack_seconds += std::chrono::duration<double>(clock_type::now() - t_try).count();
      if (k + 1 == tries.size()) throw;
      if (tries[k + 1].compress_phi != tries[k].compress_phi)
        std::fprintf(stderr,
                     "  note: the deflated packing (compress_phi = %.3f) jams in this disc (at %.4f); packed straight "
                     "to phi instead, with the beams of its calibration: E_mu = %g Pa, r_mu = %g\n",
                     tries[k].compress_phi, e.phi_reached, a.plain_fallback.E_mu, a.plain_fallback.r_mu);
      else
        std::fprintf(stderr, "  phi = %.2f is not reached by this tablet (jammed at %.4f); packing again at phi = %.2f\n",
                     tries[k].phi, e.phi_reached, tries[k + 1].phi);
    }
  }
  rep.seconds = pack_seconds;
  auto& test = *built;
  const auto& p = test.get_scene().p;
  std::printf("  packing      %d particles (mean diameter %.4g m), %d bonds, Z = %.3f, phi = %.4f, %.1f s\n", p.size(),
              test.mean_diameter(), test.bond_count(), double(test.network().Z), double(rep.phi), rep.seconds);
  if (o.surface_correction) {
    const auto& sc = test.surface_correction();
    std::printf("  surface correction  %d bonds cut by the drill, %d particles at the cut, %d beams stiffened "
                "(mean x %.3f, max x %.3f)\n",
                sc.lost_bonds, sc.skin_particles, sc.beams_scaled, sc.mean_factor, sc.max_factor);
  }
  std::printf("  platens      %s, %d + %d driven particles, contact half-angle alpha = %.4f rad\n",
              test.sprung() ? "sprung (uniform traction)" : "rigid and stuck", test.driven(1), test.driven(2), test.alpha());

  progress_bar bar("relaxing");
  std::fflush(stdout);
  const auto res = test.solve([&](const bd::relax_progress& pr) {
    char extra[96];
    std::snprintf(extra, sizeof extra, "residual %.2e (target %.0e), %ld steps", pr.residual, o.tolerance, pr.steps);
    bar.update(pr.fraction, pr.seconds, extra);
  });
  bar.done();
  const double F = res.F, pu = test.stress_unit(F);
  const bool direct = o.solver == bd::diametral_compression_options::solver_kind::direct;
  std::printf("  equilibrium  F = %.6g N, |F_left + F_right| / F = %.2e, residual / F = %.2e, %ld %s, %.1f s\n", F,
              res.balance, res.residual, res.steps, direct ? "Newton iterations" : "FIRE steps", res.seconds);
  if (direct) {
    const auto& dr = test.direct_report();
    std::printf("               direct: %lld dofs, %lld + %lld nonzeros (K, L), assembly %.1f s, factor %.1f s, "
                "solves %.1f s, %lld floating particles tied\n",
                static_cast<long long>(dr.dofs), static_cast<long long>(dr.matrix_nonzeros),
                static_cast<long long>(dr.factor_nonzeros), dr.assemble_seconds, dr.factor_seconds, dr.solve_seconds,
                static_cast<long long>(dr.floating));
  }
  std::printf("               elastic energy %.6g J vs platen work F delta %.6g J (ratio %.5f)\n", res.elastic_energy,
              res.work, res.elastic_energy / res.work);

  // ---- stress: per-particle Zhou and halo
  const auto t_stress = clock_type::now();
  const auto M = test.zhou();
  // binned and evaluated at the reference positions, where the body is defined: under load
  // a particle carved at the hole's edge moves into the hole (small strain: Lagrangian)
  const auto p_ref = test.reference_particles();
  const bd::halo_estimator<Sp> halo(test.body(), shape, p_ref, M, h);
  auto point = [&](double x, double y) {
    vector c = vector::Zero();
    c(0) = x, c(1) = y;
    return c;
  };
  auto star = [&](const bd::halo_value<D>& v) { return v.stress / pu; };
  // K0 at (+-a, 0) and K1 at (0, +-a): each the mean of its two symmetric points
  const std::vector<vector> k_points{point(hole, 0), point(-hole, 0), point(0, hole), point(0, -hole)};
  auto k_pair = [&](const std::vector<bd::halo_value<D>>& v) {
    return std::array<double, 2>{0.5 * (star(v[0])(1, 1) + star(v[1])(1, 1)), -0.5 * (star(v[2])(0, 0) + star(v[3])(0, 0))};
  };

  // theory: the loaded width is a Hondros arc of half-angle alpha (no hole); the ring
  // (point loads) with a hole; both also averaged over the same halo, clipped (2D).
  const double alpha = test.alpha();
  const bd::analytic::brazilian_disc<double> disc_arc(R, h, F, alpha), disc_point(R, h, F);
  std::optional<bd::analytic::ring<double>> ring;
  if (with_hole) ring.emplace(R, h, F, lambda);
  auto theory = [&](double x, double y) {
    return with_hole ? ring->normalised_stress(x, y) : disc_arc.normalised_stress(x, y);
  };
  auto theory_halo = [&](double x, double y, double radius = 0) {
    if (radius <= 0) radius = R_h;
    const auto m = with_hole ? ring->halo(x, y, radius, 1e-7) : disc_arc.halo(x, y, radius, 1e-7);
    return (1 / pu) * m.stress;
  };

  bd::io::json_object js;
  js.set("dim", D).set("particles", static_cast<long long>(p.size())).set("bonds", static_cast<long long>(test.bond_count()));
  js.set("R", R).set("h", h).set("lambda", lambda).set("mean_diameter", test.mean_diameter());
  if (!calibration_packing.empty()) js.set("calibration_packing", calibration_packing);
  js.set("E_mu", o.E_mu).set("r_mu", o.r_mu).set("Z", double(test.network().Z)).set("phi", double(rep.phi)).set("phi_target", o.phi).set("compress_phi", o.compress_phi);
  js.set("min_bonds", o.min_bonds).set("bond_reach", o.bond_reach).set("fraction_below_3", double(test.network().fraction_below_3));
  if (with_hole) js.set("hole", o.carve_hole ? "carved" : "packed");
  js.set("surface_correction", o.surface_correction);
  if (o.surface_correction) {
    const auto& sc = test.surface_correction();
    js.set("surface_correction_lost_bonds", static_cast<long long>(sc.lost_bonds))
        .set("surface_correction_beams_scaled", static_cast<long long>(sc.beams_scaled))
        .set("surface_correction_mean_factor", sc.mean_factor)
        .set("surface_correction_max_factor", sc.max_factor);
  }
  js.set("alpha", alpha).set("halo_radius", R_h).set("halo_ratio", halo_ratio).set("halo_ratio_of", with_hole ? "a" : "R");
  if (D == 3) js.set("halo_height", shape.height);
  js.set("F", F).set("F_left", res.F_left).set("F_right", res.F_right).set("force_balance", res.balance);
  js.set("equilibrium_residual", res.residual).set("relax_steps", static_cast<long long>(res.steps));
  js.set("solver", std::string(direct ? "direct" : "fire"));
  js.set("platens", test.sprung() ? "sprung" : "rigid");
  if (direct) {
    const auto& dr = test.direct_report();
    js.set("direct_dofs", static_cast<long long>(dr.dofs))
        .set("direct_factor_nonzeros", static_cast<long long>(dr.factor_nonzeros))
        .set("direct_assemble_seconds", dr.assemble_seconds)
        .set("direct_factor_seconds", dr.factor_seconds)
        .set("direct_floating", static_cast<long long>(dr.floating));
  }
  js.set("energy_ratio", res.elastic_energy / res.work);
  js.set("precision", std::is_same_v<T, float> ? "float" : "double").set("strain", o.strain).set("tolerance", o.tolerance);

  // the estimator behind the summary's headline keys (docs/diametral-compression.md, "Which reading")
  const bool by_fit = a.reading == "fit";
  const char* reading_label = by_fit ? "the Michell fit; --reading halo: the halo" : "the halo; --reading fit: the Michell fit";
  js.set("reading", a.reading);
  if (!with_hole) {
    const auto c = halo.at(point(0, 0));
    const auto s = star(c);
    const auto th = disc_arc.normalised_stress(0, 0);
    const auto thh = theory_halo(0, 0);
    std::printf("\n  centre stress (normalised s* = s pi R h / F), halo R_h = %.3g R (%d particles):\n", halo_ratio, c.count);
    std::printf("                   DEM       Hondros(alpha)  Hondros halo   point loads   error vs -3/+1\n");
    std::printf("    sigma_xx*  %9.4f   %9.4f       %9.4f      %9.4f      %+6.2f %%\n", s(0, 0), th.xx, thh.xx, -3.0,
                100 * (s(0, 0) + 3) / 3);
    std::printf("    sigma_yy*  %9.4f   %9.4f       %9.4f      %9.4f      %+6.2f %%\n", s(1, 1), th.yy, thh.yy, 1.0,
                100 * (s(1, 1) - 1));
    std::printf("    sigma_xy*  %9.4f   %9.4f       %9.4f      %9.4f\n", s(0, 1), th.xy, thh.xy, 0.0);
    js.set("sigma_xx_center_halo", s(0, 0)).set("sigma_yy_center_halo", s(1, 1)).set("sigma_xy_center_halo", s(0, 1));
    js.set("sigma_xx_center_theory", -3.0).set("sigma_yy_center_theory", 1.0);
    js.set("sigma_xx_center_theory_arc", th.xx).set("sigma_yy_center_theory_arc", th.yy);
    js.set("sigma_xx_center_theory_halo", thh.xx).set("sigma_yy_center_theory_halo", thh.yy);
    js.set("center_halo_particles", static_cast<long long>(c.count));
    // the Michell fit of the solid disc's field over r <= r_out, read at the centre
    bd::michell_fit_options fo;
    fo.outer_radius = a.fit_outer * R, fo.modes = a.fit_modes, fo.height = shape.height, fo.thickness = h;
    const auto fit = bd::fit_michell_field(test.body(), p_ref, M, fo);
    const auto fit_th = bd::fit_michell_field(disc_arc, R, 0.0, fo);
    const auto sf = (1 / pu) * fit.stress(0, 0), sft = (1 / pu) * fit_th.stress(0, 0);
    std::printf("  Michell fit (%d modes, r <= %.3g R, %lld particles, %d x %d bins, misfit %.3f):\n", fit.modes(),
                fit.outer_radius() / R, static_cast<long long>(fit.particles), fit.radial_bins, fit.angular_bins,
                fit.misfit);
    std::printf("    sigma_xx*  %9.4f   %9.4f       %9.4f (through the fit)  %+6.2f %%\n", sf.xx, th.xx, sft.xx,
                100 * (sf.xx + 3) / 3);
    std::printf("    sigma_yy*  %9.4f   %9.4f       %9.4f (through the fit)  %+6.2f %%\n", sf.yy, th.yy, sft.yy,
                100 * (sf.yy - 1));
    if (D == 2)
      std::printf("  (one 2D run scatters by 2 to 7 %% through the 0.08 R halo, by 0.6 to 1.1 %% through the fit:\n"
                  "   docs/diametral-compression.md, \"The 2D defaults\")\n");
    js.set("sigma_xx_center_fit", sf.xx).set("sigma_yy_center_fit", sf.yy).set("sigma_xy_center_fit", sf.xy);
    // the headline keys: the reading --reading names
    const double rxx = by_fit ? sf.xx : s(0, 0), ryy = by_fit ? sf.yy : s(1, 1), rxy = by_fit ? sf.xy : s(0, 1);
    js.set("sigma_xx_center", rxx).set("sigma_yy_center", ryy).set("sigma_xy_center", rxy);
    std::printf("  reading      sigma_xx* = %.4f, sigma_yy* = %.4f (%s) against -3, +1: %+.2f %%, %+.2f %%\n", rxx, ryy,
                reading_label, 100 * (rxx + 3) / 3, 100 * (ryy - 1));
    js.set("sigma_xx_center_fit_theory", sft.xx).set("sigma_yy_center_fit_theory", sft.yy);
    js.set("fit_outer_radius", fit.outer_radius()).set("fit_modes", fit.modes()).set("fit_misfit", fit.misfit);
    js.set("fit_particles", static_cast<long long>(fit.particles));
    if (c.count < 10)
      std::fprintf(stderr,
                   "warning: the centre halo holds only %d particle(s) (R_h = %.3g m, mean diameter %.3g m): "
                   "its centre stresses (sigma_*_center_halo) measure the particles, not the field; use a larger --halo or more --particles\n",
                   c.count, R_h, test.mean_diameter());
  } else {
    // K0 at (+-a, 0), K1 at (0, +-a): the two symmetric points are averaged.
    const auto v = halo.at_points(k_points);
    const double K0a = star(v[0])(1, 1), K0b = star(v[1])(1, 1), K1a = -star(v[2])(0, 0), K1b = -star(v[3])(0, 0);
    const auto [K0, K1] = k_pair(v);
    const auto scf = ring->scf();
    const double K0h = theory_halo(hole, 0).yy, K1h = -theory_halo(0, hole).xx;
    std::printf("\n  stress concentration factors, halo R_h = %.3g a (%d and %d particles):\n", halo_ratio, v[0].count,
                v[2].count);
    std::printf("            DEM (+, - side)            ring     ring halo   DEM/ring  DEM/ring halo\n");
    std::printf("    K0  %8.3f (%7.3f, %7.3f)  %8.3f  %8.3f    %6.3f    %6.3f\n", K0, K0a, K0b, scf.K0, K0h, K0 / scf.K0,
                K0 / K0h);
    std::printf("    K1  %8.3f (%7.3f, %7.3f)  %8.3f  %8.3f    %6.3f    %6.3f\n", K1, K1a, K1b, scf.K1, K1h, K1 / scf.K1,
                K1 / K1h);
    js.set("K0_halo", K0).set("K1_halo", K1).set("K0_theory", scf.K0).set("K1_theory", scf.K1);
    js.set("K0_theory_halo", K0h).set("K1_theory_halo", K1h);
    js.set("K0_sides", std::vector<double>{K0a, K0b}).set("K1_sides", std::vector<double>{K1a, K1b});
    js.set("K_halo_particles", std::vector<double>{double(v[0].count), double(v[2].count)});
    // the boundary-corrected (local linear) halo, DEM and ring seen through it
    const auto [K0l, K1l] = k_pair(halo.at_points_linear(k_points));
    const double K0lh = ring->halo_linear(hole, 0, R_h, 1e-7).stress.yy / pu;
    const double K1lh = -ring->halo_linear(0, hole, R_h, 1e-7).stress.xx / pu;
    std::printf("    boundary-corrected (local linear) halo, same R_h:\n");
    std::printf("    K0  %8.3f                      %8.3f  %8.3f    %6.3f    %6.3f\n", K0l, scf.K0, K0lh, K0l / scf.K0, K0l / K0lh);
    std::printf("    K1  %8.3f                      %8.3f  %8.3f    %6.3f    %6.3f\n", K1l, scf.K1, K1lh, K1l / scf.K1, K1l / K1lh);
    js.set("K0_linear", K0l).set("K1_linear", K1l).set("K0_linear_theory_halo", K0lh).set("K1_linear_theory_halo", K1lh);
    // the Michell fit: the field of a traction-free hole over the annulus, read at its edge
    bd::michell_fit_options fo;
    fo.outer_radius = a.fit_outer * R, fo.modes = a.fit_modes, fo.height = shape.height, fo.thickness = h;
    const auto fit = bd::fit_michell_field(test.body(), p_ref, M, fo);
    const auto fit_ring = bd::fit_michell_field(*ring, R, hole, fo);
    const double K0f = fit.edge_hoop(0) / pu, K1f = -fit.edge_hoop(std::numbers::pi / 2) / pu;
    const double K0ft = fit_ring.edge_hoop(0) / pu, K1ft = -fit_ring.edge_hoop(std::numbers::pi / 2) / pu;
    std::printf("    Michell fit (%d modes, a <= r <= %.3g R, %lld particles, %d x %d bins, misfit %.3f):\n",
                fit.modes(), fit.outer_radius() / R, static_cast<long long>(fit.particles), fit.radial_bins,
                fit.angular_bins, fit.misfit);
    std::printf("    K0  %8.3f                      %8.3f  %8.3f    %6.3f    %6.3f\n", K0f, scf.K0, K0ft, K0f / scf.K0, K0f / K0ft);
    std::printf("    K1  %8.3f                      %8.3f  %8.3f    %6.3f    %6.3f\n", K1f, scf.K1, K1ft, K1f / scf.K1, K1f / K1ft);
    js.set("K0_fit", K0f).set("K1_fit", K1f).set("K0_fit_theory", K0ft).set("K1_fit_theory", K1ft);
    // the headline keys: the reading --reading names
    const double rK0 = by_fit ? K0f : K0, rK1 = by_fit ? K1f : K1;
    js.set("K0", rK0).set("K1", rK1);
    std::printf("  reading      K0 = %.3f, K1 = %.3f (%s) against the ring %.3f, %.3f: %+.2f %%, %+.2f %%\n", rK0, rK1,
                reading_label, scf.K0, scf.K1, 100 * (rK0 / scf.K0 - 1), 100 * (rK1 / scf.K1 - 1));
    js.set("fit_outer_radius", fit.outer_radius()).set("fit_modes", fit.modes()).set("fit_misfit", fit.misfit);
    js.set("fit_particles", static_cast<long long>(fit.particles));
    const int fewest = std::min({v[0].count, v[1].count, v[2].count, v[3].count});
    if (fewest < 10)
      std::fprintf(stderr,
                   "warning: a halo at the hole edge holds only %d particle(s) (R_h = %.3g m, mean diameter %.3g m): "
                   "its K0 and K1 (K0_halo, K1_halo) measure the particles, not the field; use a larger --halo or more --particles\n",
                   fewest, R_h, test.mean_diameter());
  }

  // ---- the same equilibrium read with other halo radii (the study of R_h, at no
  // relaxation cost): centre stresses without a hole, K0 and K1 with one
  auto sweep = [&](const std::vector<double>& values, bool heights) {
    if (values.empty()) return;
    std::vector<double> ratio, count, dem_1, dem_2, th_1, th_2, lin_1, lin_2, lth_1, lth_2;
    std::printf("\n  halo %s sweep (same equilibrium), %s:\n", heights ? "height" : "radius",
                with_hole ? "K0 and K1" : "centre stresses");
    std::printf("    %s  particles   %s\n", heights ? "h_h / h" : (with_hole ? "R_h / a" : "R_h / R"),
                with_hole ? "     K0  ring halo       K1  ring halo" : "sigma_xx*  Hondros halo  sigma_yy*  Hondros halo");
    for (const double x : values) {
      const double radius = heights ? R_h : x * (with_hole ? hole : R);
      const double height = heights ? x * h : shape.height;
      const bd::halo_estimator<Sp> hx(test.body(), bd::halo_shape{radius, height}, p_ref, M, h);
      double d1, d2, t1, t2;
      int n;
      if (with_hole) {
        const auto v = hx.at_points(k_points);
        const auto k = k_pair(v);
        d1 = k[0], d2 = k[1];
        t1 = theory_halo(hole, 0, radius).yy;
        t2 = -theory_halo(0, hole, radius).xx;
        n = (v[0].count + v[1].count) / 2;
        const auto kl = k_pair(hx.at_points_linear(k_points));
        lin_1.push_back(kl[0]);
        lin_2.push_back(kl[1]);
        lth_1.push_back(ring->halo_linear(hole, 0, radius, 1e-7).stress.yy / pu);
        lth_2.push_back(-ring->halo_linear(0, hole, radius, 1e-7).stress.xx / pu);
      } else {
        const auto c = hx.at(point(0, 0));
        d1 = star(c)(0, 0);
        d2 = star(c)(1, 1);
        const auto th = theory_halo(0, 0, radius);
        t1 = th.xx;
        t2 = th.yy;
        n = c.count;
      }
      std::printf("    %8.3f  %9d   %9.4f  %9.4f   %9.4f  %9.4f", x, n, d1, t1, d2, t2);
      if (with_hole)
        std::printf("   linear: K0 %7.3f (ring %7.3f)  K1 %7.3f (ring %7.3f)", lin_1.back(), lth_1.back(), lin_2.back(),
                    lth_2.back());
      std::printf("\n");
      ratio.push_back(x), count.push_back(n), dem_1.push_back(d1), dem_2.push_back(d2), th_1.push_back(t1),
          th_2.push_back(t2);
    }
    const std::string k1 = with_hole ? "K0" : "sigma_xx_center", k2 = with_hole ? "K1" : "sigma_yy_center";
    const std::string pre = heights ? "halo_height_sweep_" : "halo_sweep_";
    js.set(pre + "ratio", ratio).set(pre + "particles", count);
    js.set(pre + k1, dem_1).set(pre + k1 + "_theory_halo", th_1);
    js.set(pre + k2, dem_2).set(pre + k2 + "_theory_halo", th_2);
    if (with_hole) {
      js.set(pre + "K0_linear", lin_1).set(pre + "K0_linear_theory_halo", lth_1);
      js.set(pre + "K1_linear", lin_2).set(pre + "K1_linear_theory_halo", lth_2);
    }
  };
  sweep(a.halo_sweep, false);
  sweep(a.halo_height_sweep, true);

  // ---- profiles in the mid-plane: sigma_yy* along x, sigma_xx* along y
  std::filesystem::create_directories(a.out);
  const int n_prof = 81;
  auto profile = [&](int axis, const std::string& file) {
    const int comp = axis == 0 ? 1 : 0;  // along x: sigma_yy; along y: sigma_xx
    const std::string nm = axis == 0 ? "sigma_yy" : "sigma_xx";
    bd::io::csv_table t({axis == 0 ? "x_over_R" : "y_over_R", nm + "_dem", nm + "_theory", nm + "_theory_halo",
                         nm + "_point_loads", "halo_particles"});
    std::vector<vector> pts;
    std::vector<double> u;
    for (int k = 0; k < n_prof; ++k) {
      const double s = -1 + 2.0 * k / (n_prof - 1);
      const double r = std::abs(s) * R;
      if (r > R * (1 - 1e-9) || (with_hole && r < hole)) continue;  // load points and the hole
      u.push_back(s);
      pts.push_back(axis == 0 ? point(s * R, 0) : point(0, s * R));
    }
    const auto v = halo.at_points(pts);
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const double x = double(pts[k](0)), y = double(pts[k](1));
      const auto th = theory(x, y);
      const auto thh = theory_halo(x, y);
      const auto pl = with_hole ? th : disc_point.normalised_stress(x, y);
      t.add({u[k], star(v[k])(comp, comp), comp == 1 ? th.yy : th.xx, comp == 1 ? thh.yy : thh.xx,
             comp == 1 ? pl.yy : pl.xx, double(v[k].count)});
    }
    t.write(a.out + "/" + file);
  };
  profile(0, "profile_x.csv");
  profile(1, "profile_y.csv");

  if (a.vtk) {
    // per-particle Zhou stress and, up to 500,000 particles, the halo stress at every particle
    const double phi = double(rep.phi);
    const auto ps = bd::particle_stress(p, M, phi, h);
    std::vector<std::pair<std::string, std::vector<double>>> fields;
    std::vector<double> zxx, zyy, zxy;
    for (const auto& m : ps) zxx.push_back(m(0, 0) / pu), zyy.push_back(m(1, 1) / pu), zxy.push_back(m(0, 1) / pu);
    fields.push_back({"zhou_sigma_xx_star", zxx});
    fields.push_back({"zhou_sigma_yy_star", zyy});
    fields.push_back({"zhou_sigma_xy_star", zxy});
    if (p.size() <= 500000) {
      const auto hv = halo.at_particles(p_ref);
      std::vector<double> hxx, hyy, hxy;
      for (const auto& v : hv) hxx.push_back(v.stress(0, 0) / pu), hyy.push_back(v.stress(1, 1) / pu), hxy.push_back(v.stress(0, 1) / pu);
      fields.push_back({"halo_sigma_xx_star", hxx});
      fields.push_back({"halo_sigma_yy_star", hyy});
      fields.push_back({"halo_sigma_xy_star", hxy});
    }
    bd::write_vtk(a.out + "/stress.vtk", p, test.network().pairs);
    append_vtk_scalars(a.out + "/stress.vtk", fields);
  }
  const double stress_seconds = seconds_since(t_stress);
  if constexpr (std::is_same_v<T, double>)
    if (a.to_failure) fracture<D>(a, test, js);
  const double wall = seconds_since(t_start);
  js.set("pack_seconds", double(rep.seconds)).set("relax_seconds", res.seconds).set("stress_seconds", stress_seconds);
  js.set("wall_seconds", wall).set("threads", bd::detail::max_threads());
  js.write(a.out + "/summary.json");
  if (!a.json.empty()) js.write(a.json);
  std::printf("\n  wrote        %s/{summary.json, profile_x.csv, profile_y.csv%s}\n", a.out.c_str(), a.vtk ? ", stress.vtk" : "");

  std::fflush(stdout);
  if (a.plot) {
    const std::filesystem::path script =
        std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / "scripts" / "plot_diametral.py";
    if (std::filesystem::exists(script) && std::filesystem::exists("/usr/bin/python3")) {
      const std::string cmd = "/usr/bin/python3 '" + script.string() + "' '" + a.out + "'";
      if (std::system(cmd.c_str()) != 0) std::printf("  (plotting failed: %s)\n", cmd.c_str());
    } else {
      std::printf("  (no plots: %s or /usr/bin/python3 not found)\n", script.string().c_str());
    }
  }
  std::printf("  wall time    %.1f s (packing %.1f s, relaxation %.1f s, stress %.1f s), %d threads\n", wall,
              double(rep.seconds), res.seconds, stress_seconds, bd::detail::max_threads());
  return 0;
}

/// The shipped table the beams of packing `pd` come from: its own, else that of the same
/// packing at the default Z and densification, else the dimension's reference table.
const beamdem::calibration::table& calibration_table(const beamdem::calibration::packing_description& pd) {
  namespace cal = beamdem::calibration;
  if (const cal::table* t = cal::shipped_table(pd)) return *t;
  auto p = cal::packing_description::reference(pd.dim);
  p.phi = pd.phi, p.compress_phi = pd.compress_phi;
  if (const cal::table* t = cal::shipped_table(p)) return *t;
  return cal::reference_table(pd.dim);
}

}  // namespace

int main(int argc, char** argv) {
  examples::cli cl(argc, argv, usage);
  args a;
  a.full = cl.has("full");
  a.dim = static_cast<int>(cl.get_int("dim", a.full ? 3 : 2));
  if (a.dim != 2 && a.dim != 3) {
    std::fprintf(stderr, "error: --dim %d: must be 2 or 3\n", a.dim);
    return 2;
  }
  a.o.R = cl.get("R", 0.02);
  a.o.h = cl.get("h", 0.016);
  a.o.lambda = cl.get("lambda", 0.0);
  a.o.particles = cl.get_int("particles", a.full ? 0 : a.dim == 2 ? 100000 : 20000);
  if (a.full) a.o.mean_diameter = 240e-6;
  a.halo = cl.get("halo", 0.0);
  a.halo_height = cl.get("halo-height", 0.8);
  a.halo_sweep = cl.get_list("halo-sweep");
  a.halo_height_sweep = cl.get_list("halo-height-sweep");
  // 2D defaults, measured in docs/diametral-compression.md ("The 2D defaults"): the
  // centre is read through the Michell fit over r <= 0.8 R, a narrower loaded arc, and the
  // deflated packing, whose calibration is shipped
  a.fit_outer = cl.get("fit-outer", a.dim == 2 && a.o.lambda == 0 ? 0.8 : 0.0);
  a.o.alpha_min = cl.get("alpha-min", a.dim == 2 ? 0.025 : 0.05);
  a.fit_modes = static_cast<int>(cl.get_int("fit-modes", a.fit_modes));
  a.reading = cl.get("reading", a.reading);
  a.o.alpha = cl.get("alpha", 0.0);
  a.o.phi = cl.get("phi", 0.0);
  a.o.compress_phi = cl.get("compress-phi", a.dim == 2 && !cl.has("phi") ? 0.835 : 0.0);
  a.o.Z = cl.get("Z", 0.0);
  a.o.min_bonds = static_cast<int>(cl.get_int("min-bonds", a.o.min_bonds));
  a.o.bond_reach = cl.get("bond-reach", a.o.bond_reach);
  a.o.carve_hole = !cl.has("packed-hole");
  a.o.surface_correction = cl.has("surface-correction");
  a.o.strain = cl.get("strain", 1e-5);
  a.o.tolerance = cl.get("tol", 1e-4);
  a.o.max_steps = cl.get_int("max-steps", a.o.max_steps);
  {
    // 2D: the direct solve (seconds at 100,000 discs, where FIRE's tail takes minutes);
    // 3D: FIRE (the direct factor of a 3D tablet outgrows memory)
    const std::string sv = cl.get("solver", std::string(a.dim == 2 ? "direct" : "fire"));
    if (sv == "direct") a.o.solver = bd::diametral_compression_options::solver_kind::direct;
    else if (sv != "fire") {
      std::fprintf(stderr, "error: --solver %s: must be fire or direct\n", sv.c_str());
      return 2;
    }
  }
  // beam parameters from the shipped calibration of this run's packing, else of the
  // nearest shipped packing with a note (calibration_table; calibration/reference_table.hpp,
  // docs/calibration.md), unless given explicitly
  const double E_M = cl.get("E_M", 5.1e9), nu_M = cl.get("nu_M", 0.24);
  const bool explicit_beam = cl.has("E_mu") || cl.has("r_mu");
  auto run_packing = beamdem::calibration::packing_description::reference(a.dim);
  if (a.o.phi > 0) run_packing.phi = a.o.phi;
  if (a.o.Z > 0) run_packing.Z = a.o.Z;
  run_packing.min_bonds = a.o.min_bonds;
  run_packing.compress_phi = a.o.compress_phi;
  const auto& cal_table = calibration_table(run_packing);
  // (E_mu, r_mu) from table t, the options overriding; false if t cannot reach nu_M and
  // the beams are not given (the error is printed unless quiet)
  auto beams_from = [&](const beamdem::calibration::table& t, double& E_mu, double& r_mu, bool quiet) {
    double E_cal = 0, r_cal = 0;
    try {
      const auto bp = beamdem::calibration::calibrate(E_M, nu_M, t);
      E_cal = bp.E_mu, r_cal = bp.r_mu;
    } catch (const beamdem::error& e) {
      if (!explicit_beam) {
        if (!quiet) std::fprintf(stderr, "%s\n", e.what());
        return false;
      }
    }
    E_mu = cl.get("E_mu", E_cal), r_mu = cl.get("r_mu", r_cal);
    return true;
  };
  if (!beams_from(cal_table, a.o.E_mu, a.o.r_mu, false)) return 2;
  if (!explicit_beam) a.calibration_packing = cal_table.packing.str();
  if (a.dim == 2 && !cl.has("compress-phi") && a.o.compress_phi > 0) {
    // the default deflated packing may jam in a small disc: the beams of the straight one
    // (none if its table cannot reach nu_M: the jam is then the error)
    auto pp = run_packing;
    pp.compress_phi = 0;
    const auto& t = calibration_table(pp);
    a.plain_fallback.set = beams_from(t, a.plain_fallback.E_mu, a.plain_fallback.r_mu, true);
    if (a.plain_fallback.set && !explicit_beam) a.plain_fallback.calibration = t.packing.str();
  }
  a.o.seed = static_cast<std::uint64_t>(cl.get_int("seed", 1));
  a.out = cl.get("out", a.out);
  a.json = cl.get("json", std::string());
  a.plot = !cl.has("no-plot");
  a.vtk = !cl.has("no-vtk");
  a.to_failure = cl.has("to-failure");
  if (cl.has("sprung-platens")) a.o.platens = bd::diametral_compression_options::platen_kind::sprung;
  a.sigma_f = cl.get("sigma-f", a.sigma_f);
  a.weibull_m = cl.get("weibull-m", a.weibull_m);
  a.rate = cl.get("rate", a.rate);
  a.criterion = cl.get("criterion", a.criterion);
  a.stop_after = static_cast<long>(cl.get_int("stop-after", 0));
  a.smoothing = static_cast<int>(cl.get_int("smoothing", a.smoothing));
  a.contacts = cl.has("contacts");
  a.single = cl.has("float");
  cl.check_unknown();
  // sweeps are checked before the relaxation, not after it
  for (const double x : a.halo_sweep) {
    const double base = a.o.lambda > 0 ? a.o.lambda * a.o.R : a.o.R;
    if (!(x > 0) || !(x * base < a.o.R)) {
      std::fprintf(stderr, "error: --halo-sweep %g gives R_h = %g m; it must be > 0 and smaller than R = %g m\n", x,
                   x * base, a.o.R);
      return 2;
    }
  }
  if (a.reading != "fit" && a.reading != "halo") {
    std::fprintf(stderr, "error: --reading %s: must be fit or halo\n", a.reading.c_str());
    return 2;
  }
  if (cl.has("fit-outer") && a.fit_outer != 0 && !(a.fit_outer > a.o.lambda && a.fit_outer < 1)) {
    std::fprintf(stderr, "error: --fit-outer %g: r_out / R must lie in (lambda, 1) = (%g, 1), or be 0 (the library's region)\n", a.fit_outer, a.o.lambda);
    return 2;
  }
  if (!(a.o.alpha_min > 0 && a.o.alpha_min < 1.5)) {
    std::fprintf(stderr, "error: --alpha-min %g: the half-angle floor must lie in (0, 1.5) rad\n", a.o.alpha_min);
    return 2;
  }
  if (a.fit_modes < 1 || a.fit_modes > 64) {
    std::fprintf(stderr, "error: --fit-modes %d: must lie in [1, 64]\n", a.fit_modes);
    return 2;
  }
  if (a.o.platens == bd::diametral_compression_options::platen_kind::sprung && a.to_failure && !a.contacts) {
    std::fprintf(stderr, "error: --sprung-platens with --to-failure needs --contacts (a loaded particle that loses its "
                         "beams would otherwise be pushed through the tablet)\n");
    return 2;
  }
  if (a.stop_after < 0) {
    std::fprintf(stderr, "error: --stop-after %ld: must be >= 0\n", a.stop_after);
    return 2;
  }
  if (a.smoothing < 0 || a.smoothing > 8) {
    std::fprintf(stderr, "error: --smoothing %d: the local criterion's bond rings must lie in [0, 8]\n", a.smoothing);
    return 2;
  }
  if (a.criterion != "beam" && a.criterion != "local") {
    std::fprintf(stderr, "error: --criterion %s: must be beam or local\n", a.criterion.c_str());
    return 2;
  }
  if (a.single && a.to_failure) {
    std::fprintf(stderr, "error: --to-failure runs in double precision only; drop --float\n");
    return 2;
  }
  for (const double y : a.halo_height_sweep)
    if (!(y > 0 && y <= 1)) {
      std::fprintf(stderr, "error: --halo-height-sweep %g: h_h / h must lie in (0, 1]\n", y);
      return 2;
    }
  if (!a.halo_height_sweep.empty() && a.dim != 3) {
    std::fprintf(stderr, "error: --halo-height-sweep needs --dim 3 (got --dim %d)\n", a.dim);
    return 2;
  }
  if (a.o.Z < 0) {
    std::fprintf(stderr, "error: --Z %g: the mean cardinal number must be > 0 (0: the default)\n", a.o.Z);
    return 2;
  }
  if (a.o.min_bonds < 0) {
    std::fprintf(stderr, "error: --min-bonds %d: must be >= 0\n", a.o.min_bonds);
    return 2;
  }
  if (a.o.min_bonds > 0 && !(a.o.bond_reach > 0)) {
    std::fprintf(stderr, "error: --bond-reach %g: must be > 0 with --min-bonds %d\n", a.o.bond_reach, a.o.min_bonds);
    return 2;
  }
  if (!explicit_beam && !cal_table.packing.matches(run_packing, 1e-9)) {
    const auto& pc = cal_table.packing;
    if (a.o.Z > 0 && std::abs(a.o.Z - pc.Z) > 1e-9)
      std::fprintf(stderr,
                   "note: --Z %g: the beams keep the calibration made at Z = %g (E_mu, r_mu); the normalised "
                   "stresses do not depend on them, F and the tablet's modulus do\n",
                   a.o.Z, pc.Z);
    if (a.o.min_bonds != pc.min_bonds)
      std::fprintf(stderr,
                   "note: --min-bonds %d: the beams keep the calibration made with %d (E_mu, r_mu); the "
                   "normalised stresses do not depend on them, F and the tablet's modulus do\n",
                   a.o.min_bonds, pc.min_bonds);
    if (std::abs(run_packing.compress_phi - pc.compress_phi) > 1e-9 || std::abs(run_packing.phi - pc.phi) > 1e-9)
      std::fprintf(stderr,
                   "note: no calibration is shipped for this packing (%s); the beams keep the one of (%s); "
                   "the normalised stresses do not depend on them, F and the tablet's modulus do\n",
                   run_packing.str().c_str(), pc.str().c_str());
  }
  try {
    if (a.dim == 2) return a.single ? run<2, float>(a) : run<2, double>(a);
    if (a.dim == 3) return a.single ? run<3, float>(a) : run<3, double>(a);
    std::fprintf(stderr, "error: --dim must be 2 or 3\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nerror: %s\n", e.what());
    return 1;
  }
}
