// examples/05_diametral_compression/fracture.hpp: the main job's --to-failure, the dynamic
// loading of the solved tablet until it breaks (scenes/diametral_fracture.hpp), with each
// failure criterion, with and without contacts: fracture_curve.csv, broken_bonds.csv and
// the time series fracture.pvd (snapshot.hpp), all rewritten atomically as the run goes.
#pragma once

#include "job.hpp"
#include "snapshot.hpp"

#include <beamdem/effects/contacts.hpp>
#include <beamdem/detail/fnv1a.hpp>
#include <beamdem/io/csv.hpp>
#include <beamdem/scenes/diametral_fracture.hpp>

#include <chrono>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>

namespace job {

/// Per-bond ratio of the criterion's stress to the beam's strength (1: it breaks), from
/// the last force evaluation; NaN for a broken beam. beam: sigma / sigma_f with sigma the
/// beam stress `sigma` (bond_cells); local: n . sigma_b . n / sigma_f with sigma_b the
/// mean of the ends' local stresses (laws/failure.hpp).
template <class Sp, class BF>
std::vector<double> criterion_ratio(const bd::particles<Sp>& p, const BF& bf, const std::vector<double>& sigma) {
  const auto& crit = bf.law.failure;
  const auto& b = bf.b;
  std::vector<double> r(static_cast<std::size_t>(b.size()), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (b.state[k].broken) continue;
    const double limit = double(crit.factor.empty() ? crit.sigma_f : crit.sigma_f * crit.factor[k]);
    if constexpr (BF::local_criterion) {
      const bd::index_t i = b.ends[k][0], j = b.ends[k][1];
      const auto sb = ((bf.local_stress(i) + bf.local_stress(j)) / 2).eval();
      Eigen::Matrix<double, Sp::dim, 1> u = p.chord(i, j).template cast<double>();
      u /= u.norm();
      r[k] = u.dot(sb * u) / limit;
    } else {
      r[k] = sigma[k] / limit;
    }
  }
  return r;
}

/// The run to failure of the same tablet (scenes/diametral_fracture.hpp): the loading
/// curve and the broken beams (rewritten as they grow), and a fracture.pvd snapshot every
/// --snapshots points of the curve and at the end.
template <int D, class Crit, class... Extra>
void fracture_run(const args& a, const bd::diametral_compression<bd::space<D, double>>& test, bd::io::json_object& js,
                  const snapshot_inputs& in, Crit crit, Extra... extra) {
  using Sp = bd::space<D, double>;
  if (a.weibull_m != 0) crit.factor = bd::weibull_factors<double>(test.network().pairs.size(), a.weibull_m, a.o().seed);
  bd::fracture_options fo;
  fo.rate = a.rate;
  fo.sprung_platens = test.sprung();
  fo.stop_after_broken = a.stop_after;
  bd::diametral_fracture<Sp, Crit, Extra...> f(test, std::move(crit), fo, std::move(extra)...);
  std::printf("\n  to failure   %s strength sigma_f = %.4g Pa%s, %s platen speed %.4g m/s (%.2g R per transit of %.3g s)\n",
              a.criterion == "local" ? "local tensile stress" : "beam", a.sigma_f, a.weibull_m != 0 ? " (Weibull)" : "",
              test.sprung() ? "sprung (uniform traction)" : "rigid", f.platen_speed(), a.rate, f.transit_time());
  const auto& bf = f.bonds_effect();
  // the loading curve and the broken beams so far, rewritten atomically as they grow
  std::vector<bd::fracture_point> curve;
  // checkpoints: named by the tablet (its particles and bonds) and every option of the loading
  const std::string checkpoint_path = a.out + "/checkpoint.bmds";
  const std::string run_name = [&] {
    const auto p = test.reference_particles();
    const auto& pairs = test.network().pairs;
    const auto h = bd::detail::fnv1a(reinterpret_cast<const unsigned char*>(p.x.data()), sizeof(double) * std::size_t(p.x.size())) ^
                   bd::detail::fnv1a(reinterpret_cast<const unsigned char*>(pairs.data()), sizeof(bd::bond_pair) * pairs.size());
    char s[512];
    std::snprintf(s, sizeof s,
                  "%dD tablet of %lld particles and %zu bonds (hash %016llx), E_mu %.17g, r_mu %.17g, %s criterion, "
                  "sigma_f %.17g, Weibull m %.17g, seed %llu, rate %.17g, smoothing %d, %s platens, stop after %ld",
                  D, static_cast<long long>(p.size()), pairs.size(), static_cast<unsigned long long>(h), test.options().E_mu, test.options().r_mu,
                  a.criterion.c_str(), a.sigma_f, a.weibull_m, static_cast<unsigned long long>(test.options().seed), a.rate, a.smoothing,
                  test.sprung() ? "sprung" : "rigid", a.stop_after);
    return std::string(s);
  }();
  constexpr bool can_checkpoint = decltype(f)::scene_type::checkpointable;
  if constexpr (can_checkpoint) {
    if (!a.resume.empty()) {
      f.load_checkpoint(a.resume, run_name);
      curve = f.result_so_far().curve;
      std::printf("               resumed from %s at t = %.6g s, point %zu of the loading curve\n", a.resume.c_str(),
                  curve.empty() ? 0.0 : curve.back().time, curve.size());
      js.set("resumed_from", a.resume).set("resumed_at_point", static_cast<long long>(curve.size()));
    }
  }
  const auto write_logs = [&] {
    bd::io::csv_table c({"time", "delta", "F", "W", "U", "K", "D", "E_broken", "broken", "balance_error"});
    for (const auto& q : curve) c.add({q.time, q.delta, q.F, q.W, q.U, q.K, q.D, q.E_broken, double(q.broken), q.balance_error()});
    c.write(a.out + "/fracture_curve.csv");
    std::vector<std::string> cols{"time", "bond", "i", "j", "x", "y"};
    if (D == 3) cols.push_back("z");
    cols.insert(cols.end(), {"mode", "energy"});
    bd::io::csv_table broken(cols);
    for (const auto& b : bf.broken_log) {
      const auto& e = bf.b.ends[static_cast<std::size_t>(b.bond)];
      std::vector<double> row{double(b.time), double(b.bond), double(e[0]), double(e[1]), double(b.position(0)), double(b.position(1))};
      if (D == 3) row.push_back(double(b.position(D - 1)));
      row.push_back(double(static_cast<int>(b.mode)));  // 1: tension, 2: shear (laws/failure.hpp)
      row.push_back(double(b.energy));
      broken.add(row);
    }
    broken.write(a.out + "/broken_bonds.csv");
  };
  // the time series: every --snapshots points of the curve, and the last state
  std::optional<bd::io::pvd_series> series;
  if (a.vtk && a.snapshots > 0) series.emplace(a.out + "/fracture.pvd");
  const bd::particles<Sp> p_ref = test.reference_particles();
  const bool with_halo = vtk_with_halo(a, p_ref.size());
  double last_snapshot = -1;
  if (series && !curve.empty()) {  // resumed: the snapshots of the points before the checkpoint, as written then
    for (std::size_t k = 0; k < curve.size(); k += static_cast<std::size_t>(a.snapshots)) {
      char name[32];
      std::snprintf(name, sizeof name, "/fracture_%06zu.vtp", series->size());
      series->add(curve[k].time, a.out + name);
      last_snapshot = curve[k].time;
    }
  }
  const auto snapshot = [&](const bd::fracture_point& q) {
    if (!series || !(q.time > last_snapshot)) return;
    const auto& s = f.get_scene();
    bd::io::vtp_writer<Sp> w;
    point_fields(w, s.p, p_ref, bf.b, test.body(), in, with_halo, 1.0, "");
    w.bonds(bf.b.ends);
    std::vector<double> sigma;
    bond_cells(w, s.p, bf.b, sigma);
    w.cell_scalar("criterion_ratio", criterion_ratio(s.p, bf, sigma));
    std::vector<double> t_break(sigma.size(), std::numeric_limits<double>::quiet_NaN());
    for (const auto& b : bf.broken_log) t_break[static_cast<std::size_t>(b.bond)] = double(b.time);
    w.cell_scalar("breaking_time", t_break);
    w.field("time", q.time).field("load", q.F).field("step", static_cast<long long>(s.steps));
    w.field("delta", q.delta).field("broken_bonds", static_cast<long long>(q.broken));
    series->write(q.time, w);
    last_snapshot = q.time;
  };
  const long flush_every = a.snapshots > 0 ? a.snapshots : 10;
  catch_stop_signals();  // the static summary is on disk: from here a stop writes what the run has
  const auto t0 = clock_type::now();
  progress_bar bar("loading");
  bd::fracture_result r;
  try {
    r = f.run([&](const bd::fracture_point& q) {
      curve.push_back(q);
      const long k = static_cast<long>(curve.size()) - 1;
      if (a.snapshots > 0 && k % a.snapshots == 0) snapshot(q);
      if (k % flush_every == 0) write_logs();
      if constexpr (can_checkpoint) {
        if (a.checkpoint_every > 0 && k % a.checkpoint_every == 0) {
          if (k % flush_every != 0) write_logs();  // the logs of the checkpoint's points are on disk with it
          f.save_checkpoint(checkpoint_path, run_name);
        }
      }
      char extra_s[96];
      std::snprintf(extra_s, sizeof extra_s, "F %.4g N, %ld broken, balance %.1e", q.F, q.broken, q.balance_error());
      bar.update(std::min(1.0, q.delta / (a.o().R * fo.max_strain)), seconds_since(t0), extra_s);
      if (stop_signal) throw interrupted(stop_signal);
    });
  } catch (const interrupted& e) {
    bar.done();
    std::fprintf(stderr, "stopped by signal %d after %zu points of the loading curve: writing what the run has\n", e.signal,
                 curve.size());
    if (a.checkpoint_every > 0 && std::filesystem::exists(checkpoint_path))
      std::fprintf(stderr, "resume with the same options and --resume %s\n", checkpoint_path.c_str());
    write_logs();
    if (!curve.empty()) snapshot(curve.back());
    double F_max = 0;
    for (const auto& q : curve) F_max = std::max(F_max, q.F);
    js.set("interrupted", true).set("stop_signal", e.signal).set("F_max_so_far", F_max);
    js.set("broken_bonds", static_cast<long long>(bf.broken_count())).set("fracture_seconds", seconds_since(t0));
    if (series) js.set("fracture_snapshots", static_cast<long long>(series->size()));
    throw;
  }
  bar.done();
  snapshot(r.curve.back());
  write_logs();
  std::printf("               F_max = %.6g N at delta = %.4g m (first failure at F = %.6g N), sigma_t = F_max / (pi R h) = %.6g Pa\n",
              r.F_max, r.delta_at_peak, r.F_first, r.sigma_t);
  const char* end = r.failed ? "load dropped below half the peak"
                    : (a.stop_after > 0 && r.broken_bonds >= a.stop_after) ? "stopped at --stop-after"
                                                                            : "no failure up to max_strain";
  std::printf("               %ld broken beams (%.2f %%), %s; energy balance |W - (U + K + D + E_b)| / W <= %.2e at every output\n",
              r.broken_bonds, 100 * r.broken_fraction, end, r.energy_balance_error);
  std::printf("               %ld steps of %.3g s (dt_crit %.3g s), %.1f s\n", r.steps, r.dt, r.dt_crit, r.seconds);
  if (series) std::printf("               %zu snapshots in %s\n", series->size(), series->path().c_str());
  js.set("F_max", r.F_max).set("sigma_t", r.sigma_t).set("broken_bonds", static_cast<long long>(r.broken_bonds));
  js.set("energy_balance_error", r.energy_balance_error).set("F_first", r.F_first).set("failed", r.failed);
  js.set("delta_at_peak", r.delta_at_peak).set("sigma_f", a.sigma_f).set("weibull_m", a.weibull_m).set("rate", a.rate);
  js.set("platens", test.sprung() ? "sprung" : "rigid").set("criterion", a.criterion);
  if (a.criterion == "local") js.set("smoothing", static_cast<long long>(a.smoothing));
  js.set("contacts", a.contacts).set("fracture_steps", static_cast<long long>(r.steps)).set("fracture_seconds", r.seconds);
  js.set("fracture_snapshots", static_cast<long long>(series ? series->size() : 0)).set("snapshot_every", static_cast<long long>(a.snapshots));
  js.set("checkpoint_every", static_cast<long long>(a.checkpoint_every));
}

/// The run to failure with the criterion the options name.
template <int D, class... Extra>
void fracture_with(const args& a, const bd::diametral_compression<bd::space<D, double>>& test, bd::io::json_object& js,
                   const snapshot_inputs& in, Extra... extra) {
  if (a.criterion == "beam") return fracture_run<D>(a, test, js, in, bd::max_tensile_stress<double>(a.sigma_f), std::move(extra)...);
  // the local stress's volumes: each particle's share of the body at its measured solid fraction
  const auto& o = test.options();
  const auto p = test.reference_particles();
  double v = 0;
  for (bd::index_t i = 0; i < p.size(); ++i) {
    const double r = p.radius(i);
    v += D == 3 ? 4.0 / 3.0 * std::numbers::pi * r * r * r : std::numbers::pi * r * r * o.h;
  }
  const double phi = v / (std::numbers::pi * o.R * o.R * (1 - o.lambda * o.lambda) * o.h);
  return fracture_run<D>(a, test, js, in, bd::local_tensile_stress<double>(a.sigma_f, phi, o.h, a.smoothing), std::move(extra)...);
}

template <int D>
void fracture(const args& a, const bd::diametral_compression<bd::space<D, double>>& test, bd::io::json_object& js,
              const snapshot_inputs& in) {
  if (!a.contacts) return fracture_with<D>(a, test, js, in);
  return fracture_contacts<D>(a, test, js, in);
}

template <int D>
void fracture_contacts(const args& a, const bd::diametral_compression<bd::space<D, double>>& test, bd::io::json_object& js,
                       const snapshot_inputs& in) {
  using Sp = bd::space<D, double>;
  // contact stiffness of a beam of the mean size: k_n = E_mu pi a^2 / L, a = r_mu d / 2, L = d
  const double d = test.mean_diameter(), ab = a.o().r_mu * d / 2;
  bd::contact_parameters<double> cp;
  cp.k_n = a.o().E_mu * std::numbers::pi * ab * ab / d;
  cp.kt_ratio = 0.5;  // friction mu = 0.5, an illustrative powder value
  cp.mu = 0.5;
  return fracture_with<D>(a, test, js, in, bd::contacts<Sp>(cp));
}

}  // namespace job

// fracture_contacts is compiled in fracture_<D>c.cpp only
extern template void job::fracture_contacts<2>(const args&, const bd::diametral_compression<bd::space<2, double>>&, bd::io::json_object&,
                                               const snapshot_inputs&);
extern template void job::fracture_contacts<3>(const args&, const bd::diametral_compression<bd::space<3, double>>&, bd::io::json_object&,
                                               const snapshot_inputs&);
