// examples/05_diametral_compression/run.hpp: the main job's run of one test in dimension D
// and scalar T on one bond law: pack and bond (presets::build), solve (both in scene.hpp), read the centre or the hole through
// the halo and the Michell fit (scenes/readings.hpp), then the halo sweeps, the profiles,
// the VTK XML file (stress.vtp, snapshot.hpp) and summary.json. Instantiated once per test type (job.hpp: beam_test<D, T>, bpm_test<D>) by
// run_<D><f|d>.cpp and run_<D>b.cpp.
#pragma once

#include "job.hpp"
#include "snapshot.hpp"
#include "common/spawn.hpp"

#include <beamdem/io/csv.hpp>
#include <beamdem/version.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <type_traits>

namespace job {

/// The commit the program was built from (provenance.cpp): 40 hex digits, "-dirty" after
/// them when tracked files differed from it, or "unknown" outside a git checkout.
const char* git_commit();

/// The summary's keys of the parallel bond (--law bpm).
inline void law_summary(bd::io::json_object& js, const bpm_choice& b) {
  js.set("E_c", b.E_c).set("bond_lambda", b.lambda).set("kn_over_ks", b.kn_over_ks).set("bpm_calibrated", b.calibrated);
  if (b.calibrated)
    js.set("bpm_calibration_E_M", b.E_M_check).set("bpm_calibration_nu_M", b.nu_M_check)
        .set("bpm_calibration_particles", b.sample_particles).set("bpm_calibration_tests", b.tests)
        .set("bpm_calibration_seconds", b.seconds);
}

/// The summary's keys of the packing and the solve.
template <class Test, class Sp = typename Test::space_type>
void summary_of_test(bd::io::json_object& js, const args& a, const Test& test,
                     const bd::presets::build_report<typename Sp::scalar>& rep, const bd::diametral_reader<Sp>& rd,
                     const bd::diametral_compression_result& res) {
  constexpr int D = Sp::dim;
  const auto& o = rep.options;
  const bool with_hole = o.lambda > 0;
  js.set("dim", D).set("particles", static_cast<long long>(test.get_scene().p.size())).set("bonds", static_cast<long long>(test.bond_count()));
  js.set("R", o.R).set("h", o.h).set("lambda", o.lambda).set("mean_diameter", test.mean_diameter());
  if (!rep.calibration_packing.empty()) js.set("calibration_packing", rep.calibration_packing);
  js.set("law", Test::beam ? "beam" : "bpm");
  if (Test::beam) js.set("E_mu", o.E_mu).set("r_mu", o.r_mu);
  else law_summary(js, a.bpm);
  js.set("Z", double(test.network().Z)).set("phi", double(rep.pack.phi)).set("phi_target", o.phi).set("compress_phi", o.compress_phi);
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
  js.set("alpha", test.alpha()).set("halo_radius", rd.shape().radius).set("halo_ratio", rd.halo_ratio()).set("halo_ratio_of", with_hole ? "a" : "R");
  if (D == 3) js.set("halo_height", rd.shape().height);
  js.set("F", res.F).set("F_left", res.F_left).set("F_right", res.F_right).set("force_balance", res.balance);
  js.set("equilibrium_residual", res.residual).set("relax_steps", static_cast<long long>(res.steps));
  const bool direct = o.solver == bd::diametral_compression_options::solver_kind::direct;
  const std::string& backend = test.direct_report().solver;
  js.set("solver", std::string(!direct                            ? "fire"
                               : backend == "cholmod_llt"          ? "cholmod"
                               : backend.starts_with("petsc_")    ? "gamg"
                                                                  : "direct"));
  js.set("platens", test.sprung() ? "sprung" : "rigid");
  if (direct) {
    const auto& dr = test.direct_report();
    js.set("direct_backend", dr.solver).set("direct_dofs", static_cast<long long>(dr.dofs))
        .set("direct_factor_nonzeros", static_cast<long long>(dr.factor_nonzeros))
        .set("direct_assemble_seconds", dr.assemble_seconds)
        .set("direct_factor_seconds", dr.factor_seconds)
        .set("direct_floating", static_cast<long long>(dr.floating));
  }
  js.set("energy_ratio", res.elastic_energy / res.work);
  js.set("precision", std::is_same_v<typename Sp::scalar, float> ? "float" : "double").set("strain", o.strain).set("tolerance", o.tolerance);
}

inline const char* reading_label(bool by_fit) {
  return by_fit ? "the Michell fit; --reading halo: the halo" : "the halo; --reading fit: the Michell fit";
}

/// The centre of a solid tablet: printed, and written to the summary. Returns the Michell
/// fit, which the profiles read too.
template <class Sp>
bd::michell_field report_centre(const args& a, const bd::diametral_reader<Sp>& rd, double mean_d, bd::io::json_object& js) {
  const auto c = rd.centre();
  const auto &s = c.halo.dem, &th = c.arc, &thh = c.halo.theory, &sf = c.fit, &sft = c.fit_theory;
  const auto& fit = c.fit_field;
  const double R = a.o().R;
  const bool by_fit = a.reading == "fit";
  std::printf("\n  centre stress (normalised s* = s pi R h / F), halo R_h = %.3g R (%d particles):\n", rd.halo_ratio(), c.halo.particles);
  std::printf("                   DEM       Hondros(alpha)  Hondros halo   point loads   error vs -3/+1\n");
  std::printf("    sigma_xx*  %9.4f   %9.4f       %9.4f      %9.4f      %+6.2f %%\n", s.xx, th.xx, thh.xx, -3.0, 100 * (s.xx + 3) / 3);
  std::printf("    sigma_yy*  %9.4f   %9.4f       %9.4f      %9.4f      %+6.2f %%\n", s.yy, th.yy, thh.yy, 1.0, 100 * (s.yy - 1));
  std::printf("    sigma_xy*  %9.4f   %9.4f       %9.4f      %9.4f\n", s.xy, th.xy, thh.xy, 0.0);
  js.set("sigma_xx_center_halo", s.xx).set("sigma_yy_center_halo", s.yy).set("sigma_xy_center_halo", s.xy);
  js.set("sigma_xx_center_theory", -3.0).set("sigma_yy_center_theory", 1.0);
  js.set("sigma_xx_center_theory_arc", th.xx).set("sigma_yy_center_theory_arc", th.yy);
  js.set("sigma_xx_center_theory_halo", thh.xx).set("sigma_yy_center_theory_halo", thh.yy);
  js.set("center_halo_particles", static_cast<long long>(c.halo.particles));
  std::printf("  Michell fit (%d modes, r <= %.3g R, %lld particles, %d x %d bins, misfit %.3f):\n", fit.modes(),
              fit.outer_radius() / R, static_cast<long long>(fit.particles), fit.radial_bins, fit.angular_bins, fit.misfit);
  std::printf("    sigma_xx*  %9.4f   %9.4f       %9.4f (through the fit)  %+6.2f %%\n", sf.xx, th.xx, sft.xx, 100 * (sf.xx + 3) / 3);
  std::printf("    sigma_yy*  %9.4f   %9.4f       %9.4f (through the fit)  %+6.2f %%\n", sf.yy, th.yy, sft.yy, 100 * (sf.yy - 1));
  if (Sp::dim == 2)
    std::printf("  (one 2D run scatters by 2 to 7 %% through the 0.08 R halo, by 0.6 to 1.1 %% through the fit:\n"
                "   docs/diametral-compression.md, \"The 2D defaults\")\n");
  js.set("sigma_xx_center_fit", sf.xx).set("sigma_yy_center_fit", sf.yy).set("sigma_xy_center_fit", sf.xy);
  // the headline keys: the reading --reading names
  const double rxx = by_fit ? sf.xx : s.xx, ryy = by_fit ? sf.yy : s.yy, rxy = by_fit ? sf.xy : s.xy;
  if (!std::isfinite(rxx) || !std::isfinite(ryy))
    bd::detail::fail("the centre reading is not a number: sigma_xx* = ", rxx, ", sigma_yy* = ", ryy);
  js.set("sigma_xx_center", rxx).set("sigma_yy_center", ryy).set("sigma_xy_center", rxy);
  std::printf("  reading      sigma_xx* = %.4f, sigma_yy* = %.4f (%s) against -3, +1: %+.2f %%, %+.2f %%\n", rxx, ryy,
              reading_label(by_fit), 100 * (rxx + 3) / 3, 100 * (ryy - 1));
  js.set("sigma_xx_center_fit_theory", sft.xx).set("sigma_yy_center_fit_theory", sft.yy);
  // the trace check: each reading's s*_xx + s*_yy against the trace the platens' load
  // implies (docs/diametral-compression.md, "The trace check")
  const double T_load = c.load.load, T_arc = c.trace_arc;
  const auto &trf = c.trace_fit, &trh = c.trace_halo;
  std::printf("  trace        s*_xx + s*_yy %.4f (fit), %.4f (halo) against the load's %.4f (uniform arc %.4f): %+.2f %%, %+.2f %%%s\n",
              sf.xx + sf.yy, s.xx + s.yy, T_load, T_arc, 100 * trf.relative, 100 * trh.relative,
              trf.flagged || trh.flagged ? " (beyond the claimed accuracy)" : "");
  js.set("trace_load", T_load).set("trace_arc", T_arc);
  js.set("trace_error_fit", trf.relative).set("trace_error_halo", trh.relative);
  js.set("trace_flagged_fit", trf.flagged).set("trace_flagged_halo", trh.flagged);
  js.set("fit_outer_radius", fit.outer_radius()).set("fit_modes", fit.modes()).set("fit_misfit", fit.misfit);
  js.set("fit_particles", static_cast<long long>(fit.particles));
  if (!by_fit && c.halo.particles == 0)  // an empty halo reads zero: not a headline
    bd::detail::refuse("the centre halo (R_h = ", rd.shape().radius, " m) holds no particle; use a larger --halo");
  js.set("center_halo_flagged", c.halo.particles < 10);
  if (c.halo.particles < 10)
    std::fprintf(stderr,
                 "warning: the centre halo holds only %d particle(s) (R_h = %.3g m, mean diameter %.3g m): "
                 "its centre stresses (sigma_*_center_halo) measure the particles, not the field; use a larger --halo or more --particles\n",
                 c.halo.particles, rd.shape().radius, mean_d);
  return c.fit_field;
}

/// K0 and K1 at the edge of the hole: printed, and written to the summary. Returns the
/// Michell fit, which the profiles read too.
template <class Sp>
bd::michell_field report_hole(const args& a, const bd::diametral_reader<Sp>& rd, double mean_d, bd::io::json_object& js) {
  const auto k = rd.hole();
  const auto& h = k.halo;
  const double K0 = h.K0, K1 = h.K1, P0 = k.K0_point, P1 = k.K1_point, K0h = h.K0_theory, K1h = h.K1_theory;
  const bool by_fit = a.reading == "fit";
  std::printf("\n  stress concentration factors, halo R_h = %.3g a (%d and %d particles):\n", rd.halo_ratio(), h.particles[0], h.particles[2]);
  std::printf("            DEM (+, - side)            ring     ring halo   DEM/ring  DEM/ring halo\n");
  std::printf("    K0  %8.3f (%7.3f, %7.3f)  %8.3f  %8.3f    %6.3f    %6.3f\n", K0, h.K0_sides[0], h.K0_sides[1], P0, K0h, K0 / P0, K0 / K0h);
  std::printf("    K1  %8.3f (%7.3f, %7.3f)  %8.3f  %8.3f    %6.3f    %6.3f\n", K1, h.K1_sides[0], h.K1_sides[1], P1, K1h, K1 / P1, K1 / K1h);
  js.set("K0_halo", K0).set("K1_halo", K1).set("K0_theory", P0).set("K1_theory", P1);
  js.set("K0_theory_halo", K0h).set("K1_theory_halo", K1h);
  js.set("K0_sides", std::vector<double>{h.K0_sides[0], h.K0_sides[1]}).set("K1_sides", std::vector<double>{h.K1_sides[0], h.K1_sides[1]});
  js.set("K_halo_particles", std::vector<double>{double(h.particles[0]), double(h.particles[2])});
  const double K0l = h.K0_linear, K1l = h.K1_linear, K0lh = h.K0_linear_theory, K1lh = h.K1_linear_theory;
  std::printf("    boundary-corrected (local linear) halo, same R_h:\n");
  std::printf("    K0  %8.3f                      %8.3f  %8.3f    %6.3f    %6.3f\n", K0l, P0, K0lh, K0l / P0, K0l / K0lh);
  std::printf("    K1  %8.3f                      %8.3f  %8.3f    %6.3f    %6.3f\n", K1l, P1, K1lh, K1l / P1, K1l / K1lh);
  js.set("K0_linear", K0l).set("K1_linear", K1l).set("K0_linear_theory_halo", K0lh).set("K1_linear_theory_halo", K1lh);
  const auto& fit = k.fit_field;
  const double K0f = k.K0_fit, K1f = k.K1_fit, K0ft = k.K0_fit_theory, K1ft = k.K1_fit_theory;
  std::printf("    Michell fit (%d modes, a <= r <= %.3g R, %lld particles, %d x %d bins, misfit %.3f):\n", fit.modes(),
              fit.outer_radius() / a.o().R, static_cast<long long>(fit.particles), fit.radial_bins, fit.angular_bins, fit.misfit);
  std::printf("    K0  %8.3f                      %8.3f  %8.3f    %6.3f    %6.3f\n", K0f, P0, K0ft, K0f / P0, K0f / K0ft);
  std::printf("    K1  %8.3f                      %8.3f  %8.3f    %6.3f    %6.3f\n", K1f, P1, K1ft, K1f / P1, K1f / K1ft);
  js.set("K0_fit", K0f).set("K1_fit", K1f).set("K0_fit_theory", K0ft).set("K1_fit_theory", K1ft);
  const double rK0 = by_fit ? K0f : K0, rK1 = by_fit ? K1f : K1;  // the headline keys: the reading --reading names
  if (!std::isfinite(rK0) || !std::isfinite(rK1)) bd::detail::fail("the hole reading is not a number: K0 = ", rK0, ", K1 = ", rK1);
  js.set("K0", rK0).set("K1", rK1);
  std::printf("  reading      K0 = %.3f, K1 = %.3f (%s) against the ring %.3f, %.3f: %+.2f %%, %+.2f %%\n", rK0, rK1,
              reading_label(by_fit), P0, P1, 100 * (rK0 / P0 - 1), 100 * (rK1 / P1 - 1));
  js.set("fit_outer_radius", fit.outer_radius()).set("fit_modes", fit.modes()).set("fit_misfit", fit.misfit);
  js.set("fit_particles", static_cast<long long>(fit.particles));
  const int fewest = std::min({h.particles[0], h.particles[1], h.particles[2], h.particles[3]});
  if (!by_fit && fewest == 0)
    bd::detail::refuse("a halo at the hole edge (R_h = ", rd.shape().radius, " m) holds no particle; use a larger --halo");
  js.set("K_halo_flagged", fewest < 10);
  if (fewest < 10)
    std::fprintf(stderr,
                 "warning: a halo at the hole edge holds only %d particle(s) (R_h = %.3g m, mean diameter %.3g m): "
                 "its K0 and K1 (K0_halo, K1_halo) measure the particles, not the field; use a larger --halo or more --particles\n",
                 fewest, rd.shape().radius, mean_d);
  return k.fit_field;
}

/// The same equilibrium read with other halo radii or heights (the study of R_h, at no
/// relaxation cost): centre stresses without a hole, K0 and K1 with one.
template <class Sp>
void sweep(const args& a, const bd::diametral_reader<Sp>& rd, const std::vector<double>& values, bool heights, bd::io::json_object& js) {
  if (values.empty()) return;
  const bool with_hole = rd.with_hole();
  const double R = a.o().R, h = a.o().h, hole = a.o().lambda * R;
  std::vector<double> ratio, count, dem_1, dem_2, th_1, th_2, lin_1, lin_2, lth_1, lth_2;
  std::printf("\n  halo %s sweep (same equilibrium), %s:\n", heights ? "height" : "radius", with_hole ? "K0 and K1" : "centre stresses");
  std::printf("    %s  particles   %s\n", heights ? "h_h / h" : (with_hole ? "R_h / a" : "R_h / R"),
              with_hole ? "     K0  ring halo       K1  ring halo" : "sigma_xx*  Hondros halo  sigma_yy*  Hondros halo");
  for (const double x : values) {
    const double radius = heights ? rd.shape().radius : x * (with_hole ? hole : R);
    const double height = heights ? x * h : rd.shape().height;
    const auto hx = rd.halo_with(bd::halo_shape{radius, height});
    double d1, d2, t1, t2;
    int n;
    if (with_hole) {
      const auto k = rd.hole_halo(hx, radius);
      d1 = k.K0, d2 = k.K1, t1 = k.K0_theory, t2 = k.K1_theory;
      n = (k.particles[0] + k.particles[1]) / 2;
      lin_1.push_back(k.K0_linear), lin_2.push_back(k.K1_linear);
      lth_1.push_back(k.K0_linear_theory), lth_2.push_back(k.K1_linear_theory);
    } else {
      const auto c = rd.centre_halo(hx, radius);
      d1 = c.dem.xx, d2 = c.dem.yy, t1 = c.theory.xx, t2 = c.theory.yy;
      n = c.particles;
    }
    std::printf("    %8.3f  %9d   %9.4f  %9.4f   %9.4f  %9.4f", x, n, d1, t1, d2, t2);
    if (with_hole)
      std::printf("   linear: K0 %7.3f (ring %7.3f)  K1 %7.3f (ring %7.3f)", lin_1.back(), lth_1.back(), lin_2.back(), lth_2.back());
    std::printf("\n");
    ratio.push_back(x), count.push_back(n), dem_1.push_back(d1), dem_2.push_back(d2), th_1.push_back(t1), th_2.push_back(t2);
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
}

/// A mid-plane profile along x (axis 0) or y (axis 1): first its main component (sigma_yy*
/// along x, sigma_xx* along y; the first six columns, which tools/ring_fit.cpp and
/// scripts/profile_noise.sh read), then the other component's DEM, closed form, halo and
/// point-load columns, and both components of the Michell fit where it holds,
/// a <= r <= r_out (nan elsewhere).
template <class Sp>
void profile(const args& a, const bd::diametral_reader<Sp>& rd, const bd::michell_field& fit, int axis,
             const std::string& file) {
  const int n_prof = 81, comp = axis == 0 ? 1 : 0;  // along x: sigma_yy; along y: sigma_xx
  const double R = a.o().R, hole = a.o().lambda * R;
  const bool with_hole = rd.with_hole();
  const std::string nm = axis == 0 ? "sigma_yy" : "sigma_xx", om = axis == 0 ? "sigma_xx" : "sigma_yy";
  bd::io::csv_table t({axis == 0 ? "x_over_R" : "y_over_R", nm + "_dem", nm + "_theory", nm + "_theory_halo",
                       nm + "_point_loads", "halo_particles", om + "_dem", om + "_theory", om + "_theory_halo",
                       om + "_point_loads", "sigma_xx_fit", "sigma_yy_fit"});
  std::vector<typename Sp::vector> pts;
  std::vector<double> u;
  for (int k = 0; k < n_prof; ++k) {
    const double s = -1 + 2.0 * k / (n_prof - 1);
    const double r = std::abs(s) * R;
    if (r > R * (1 - 1e-9) || (with_hole && r < hole)) continue;  // load points and the hole
    u.push_back(s);
    pts.push_back(axis == 0 ? rd.point(s * R, 0) : rd.point(0, s * R));
  }
  const auto v = rd.halo().at_points(pts);
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const double x = double(pts[k](0)), y = double(pts[k](1));
    const auto th = rd.theory(x, y);
    const auto thh = rd.theory_halo(x, y);
    const auto pl = with_hole ? th : rd.disc_point().normalised_stress(x, y);
    const int oc = 1 - comp;
    const double r = std::hypot(x, y), nan = std::numeric_limits<double>::quiet_NaN();
    const bool in_fit = r >= fit.hole_radius() && r <= fit.outer_radius() && fit.modes() > 0;
    const auto f = in_fit ? (1 / rd.stress_unit()) * fit.stress(x, y) : bd::analytic::plane_stress<double>{};
    t.add({u[k], rd.star(v[k])(comp, comp), comp == 1 ? th.yy : th.xx, comp == 1 ? thh.yy : thh.xx,
           comp == 1 ? pl.yy : pl.xx, double(v[k].count), rd.star(v[k])(oc, oc), oc == 1 ? th.yy : th.xx,
           oc == 1 ? thh.yy : thh.xx, oc == 1 ? pl.yy : pl.xx, in_fit ? f.xx : nan, in_fit ? f.yy : nan});
  }
  t.write(a.out + "/" + file);
}

/// stress.vtp: the solved state (snapshot.hpp), stresses normalised by F / (pi R h) as in
/// the summary; the halo stress at every particle up to vtk_halo_limit particles (or with
/// --vtk-halo). Returns the names of the arrays left out.
template <class Test, class Sp = typename Test::space_type>
std::string write_stress_vtp(const args& a, const Test& test, const bd::diametral_reader<Sp>& rd,
                             const snapshot_inputs& in, double F) {
  const auto& s = test.get_scene();
  const auto& b = s.template get<bd::bond_forces<typename Test::law>>().b;
  const bool with_halo = vtk_with_halo(a, s.p.size());
  bd::io::vtp_writer<Sp> w;
  point_fields(w, s.p, rd.reference_particles(), b, test.body(), in, with_halo, rd.stress_unit(), "_star");
  w.bonds(b.ends);
  std::vector<double> sigma;
  bond_cells(w, s.p, b, sigma);
  w.field("time", 0.0).field("load", F).field("step", 0LL).field("stress_unit", rd.stress_unit());
  w.write(a.out + "/stress.vtp");
  return with_halo ? std::string() : std::string("halo_stress_star, halo_stress_star_principal");
}

/// scripts/plot_diametral.py on the output folder, if python3 is there.
inline void plot(const args& a) {
  const std::filesystem::path script =
      std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / "scripts" / "plot_diametral.py";
  if (std::filesystem::exists(script) && std::filesystem::exists("/usr/bin/python3")) {
    // an argument vector, no shell: --out may hold quotes, spaces or $(...)
    if (examples::run_program({"/usr/bin/python3", script.string(), a.out}) != 0)
      std::printf("  (plotting failed: /usr/bin/python3 %s %s)\n", script.string().c_str(), a.out.c_str());
  } else {
    std::printf("  (no plots: %s or /usr/bin/python3 not found)\n", script.string().c_str());
  }
}

template <class Test>
int run(const args& a) {
  using Sp = typename Test::space_type;
  using T = typename Sp::scalar;
  const auto t_start = clock_type::now();
  bd::presets::build_report<T> rep;
  const auto test = pack<Test>(a, rep);
  const auto res = solve(*test, a.backend);
  const auto t_stress = clock_type::now();
  const bd::diametral_reader<Sp> rd(*test, res.F, a.ro());
  bd::io::json_object js;
  summary_of_test(js, a, *test, rep, rd, res);
  js.set("reading", a.reading);  // the estimator behind the headline keys (docs/diametral-compression.md, "Which reading")
  const auto fit = rd.with_hole() ? report_hole(a, rd, test->mean_diameter(), js)
                                  : report_centre(a, rd, test->mean_diameter(), js);
  sweep(a, rd, a.halo_sweep, false, js);
  sweep(a, rd, a.halo_height_sweep, true, js);
  std::filesystem::create_directories(a.out);
  profile(a, rd, fit, 0, "profile_x.csv");
  profile(a, rd, fit, 1, "profile_y.csv");
  const snapshot_inputs in{rd.shape(), double(rep.pack.phi), a.o().h};
  if (a.vtk) {
    std::fflush(stdout);
    std::string omitted;
    {
      stage_ticker tick("writing stress.vtp");  // the halo at every particle: O(particles x halo particles)
      omitted = write_stress_vtp(a, *test, rd, in, res.F);
    }
    if (!omitted.empty()) {
      std::fprintf(stderr, "note: the .vtp files leave out %s (%lld particles > %lld; --vtk-halo writes them)\n",
                   omitted.c_str(), static_cast<long long>(test->get_scene().p.size()), vtk_halo_limit);
      js.set("vtk_omitted", omitted);
    }
  }
  const double stress_seconds = seconds_since(t_stress);
  // provenance: what reproduces this summary (the seed is among the options)
  js.set("command_line", a.command_line).set("version", BEAMDEM_VERSION_STRING).set("git_commit", git_commit());
  js.set("seed", static_cast<long long>(a.o().seed)).set("E_M", a.plan.p.beams.E_M).set("nu_M", a.plan.p.beams.nu_M);
  js.set("pack_seconds", double(rep.pack.seconds)).set("relax_seconds", res.seconds).set("stress_seconds", stress_seconds);
  js.set("threads", bd::detail::max_threads());
  js.set("memory_estimate_bytes", test->memory().total());
  const auto write_summary = [&] {
    js.set("peak_memory_bytes", bd::peak_memory());
    js.write(a.out + "/summary.json");  // atomically: a killed run keeps the last complete one
    if (!a.json.empty()) {
      const auto folder = std::filesystem::path(a.json).parent_path();
      if (!folder.empty()) std::filesystem::create_directories(folder);
      js.write(a.json);
    }
  };
  if constexpr (std::is_same_v<T, double> && Test::beam)
    if (a.to_failure) {
      write_summary();  // the static part, before the run to failure (which may be killed)
      try {
        fracture<Sp::dim>(a, *test, js, in);
      } catch (const interrupted& e) {
        js.set("wall_seconds", seconds_since(t_start));
        write_summary();
        std::fprintf(stderr, "stopped: %s/summary.json, fracture_curve.csv, broken_bonds.csv%s hold the run so far\n",
                     a.out.c_str(), a.vtk ? " and fracture.pvd" : "");
        return 128 + e.signal;
      }
    }
  const double wall = seconds_since(t_start);
  js.set("wall_seconds", wall);
  write_summary();
  std::printf("\n  wrote        %s/{summary.json, profile_x.csv, profile_y.csv%s}\n", a.out.c_str(), a.vtk ? ", stress.vtp" : "");
  std::fflush(stdout);
  if (a.plot) plot(a);
  std::printf("  wall time    %.1f s (packing %.1f s, relaxation %.1f s, stress %.1f s), %d threads\n", wall,
              double(rep.pack.seconds), res.seconds, stress_seconds, bd::detail::max_threads());
  return 0;
}

}  // namespace job
