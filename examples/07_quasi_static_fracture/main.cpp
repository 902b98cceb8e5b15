// examples/07_quasi_static_fracture: the diametral compression test of a 2D disc broken by
// the sequentially linear path (scenes/quasi_static_fracture.hpp, docs/model.md
// "Quasi-static fracture"): one linear solve per step, the most critical beam broken at the
// load that makes it critical, the factor reused across the steps.
//
//   quasi_static_fracture --particles 20000 --max-events 200
//   quasi_static_fracture --particles 2000 --criterion local_tensile_shear --tau_f 5e6 --stop-fraction 0.05
//   quasi_static_fracture --particles 20000 --max-events 200 --refactor every --json every.json
//
// The disc is the default 2D preset (presets::plane_disc: deflated packing, calibrated
// lactose beams, rigid stuck platens). It prints the steps, the peak, sigma_BTS and the
// solver's figures; --json writes them, --csv one line per broken beam.
#include <beamdem/io/csv.hpp>
#include <beamdem/io/json.hpp>
#include <beamdem/scenes/presets.hpp>
#include <beamdem/scenes/quasi_static_fracture.hpp>

#include "common/cli.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include <unistd.h>

namespace {

using namespace beamdem;
using Sp = space<2, double>;

const char* usage =
    "usage: quasi_static_fracture [options]\n"
    "  the 2D disc of the default preset (presets::plane_disc) broken step by step by linear solves\n"
    "    --particles N      discs (default 20000)\n"
    "    --seed S           packing seed (default 1)\n"
    "    --criterion C      max_tensile_stress, tensile_shear, local_tensile_stress (default) or local_tensile_shear\n"
    "    --sigma_f S        tensile strength in Pa (default 2e4; the halo stress's for the local criteria)\n"
    "    --tau_f T          beam shear strength in Pa (the *_shear criteria; no default)\n"
    "    --smoothing K      bond rings of the local stress halo (default 3)\n"
    "    --weibull-m M      per-beam strength factors from a unit-mean Weibull law (default 0: equal)\n"
    "    --tolerance t      beams within (1 - t) of the largest ratio break together, [0, 1) (default 0)\n"
    "    --stop-fraction f  stop when a step's load is below f F_max after beams broke (default 0.5)\n"
    "    --max-events N     steps at most (default 1000000)\n"
    "    --refactor P       pays (reuse the factor until a solve costs more than the mean since it), cg-limit\n"
    "                       (until CG needs more than 30 iterations) or every (a factorisation per step; default pays)\n"
    "    --json FILE        the summary as JSON\n"
    "    --csv FILE         one line per broken beam: step, delta (m), F (N), bond, mode, x, y (m);\n"
    "                       rewritten (atomically) every 50 steps as the run goes, and at the end\n"
    "    --progress         a progress line on stderr every 50 steps also when it is not a terminal\n";

int run(int argc, char** argv) {
  examples::cli c(argc, argv, usage);
  auto pr = presets::plane_disc();
  pr.options.particles = static_cast<long>(c.get_int("particles", 20000, 200, 100000000));
  pr.options.seed = static_cast<std::uint64_t>(c.get_int("seed", 1, 0, 1000000000));
  quasi_static_fracture_options o;
  o.criterion = c.get_choice("criterion", "local_tensile_stress",
                             {"max_tensile_stress", "tensile_shear", "local_tensile_stress", "local_tensile_shear"});
  o.sigma_f = c.get_positive("sigma_f", 2e4);
  o.tau_f = c.get("tau_f", 0.0, examples::range::above(0));
  o.smoothing = static_cast<int>(c.get_int("smoothing", 3, 0, 8));
  const double m = c.get("weibull-m", 0.0, examples::range::at_least(0));
  o.tolerance = c.get("tolerance", 0.0, examples::range::half_open(0, 1));
  o.stop_fraction = c.get("stop-fraction", 0.5, examples::range::open(0, 1));
  o.max_events = static_cast<long>(c.get_int("max-events", 1000000, 1, 1000000000));
  const std::string policy = c.get_choice("refactor", "pays", {"pays", "cg-limit", "every"});
  o.refactor = policy == "every"      ? refactor_policy::every_event
               : policy == "cg-limit" ? refactor_policy::on_cg_limit
                                      : refactor_policy::when_it_pays;
  const std::string json = c.get_output_file("json", std::string());
  const std::string csv = c.get_output_file("csv", std::string());
  const bool progress = c.has("progress") || isatty(2);
  c.check_unknown();
  if (o.criterion.ends_with("_shear") && !(o.tau_f > 0)) {
    std::fprintf(stderr, "error: --criterion %s needs --tau_f (the beams' shear strength, Pa)\n\n%s\n", o.criterion.c_str(), usage);
    return 2;
  }

  const auto t0 = std::chrono::steady_clock::now();
  const auto test = presets::build<Sp>(presets::calibrate(pr));
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (m > 0) o.factor = weibull_factors<double>(static_cast<std::size_t>(test->bond_count()), m, pr.options.seed);
  std::printf("%ld discs, %ld beams (built in %.2f s); criterion %s, sigma_f %g Pa\n", long(test->get_scene().p.size()),
              long(test->bond_count()), build_s, o.criterion.c_str(), o.sigma_f);
  // the broken beams so far, rewritten atomically (io/csv.hpp)
  const auto write_csv = [&](const quasi_static_fracture_result& so_far) {
    if (csv.empty()) return;
    io::csv_table t({"step", "delta", "F", "bond", "mode", "x", "y"});
    for (const auto& e : so_far.events)
      t.add({double(e.step), e.delta, e.F, double(e.bond), double(static_cast<int>(e.mode)), e.x, e.y});
    t.write(csv);
  };
  o.progress = [&](const quasi_static_fracture_result& so_far) {
    if (so_far.steps % 50 != 0) return;
    write_csv(so_far);
    if (progress)
      std::fprintf(stderr, "%sstep %ld: %zu beams broken, F %.4g N of F_max %.4g N, %.1f s%s", isatty(2) ? "\r" : "",
                   so_far.steps, so_far.events.size(), so_far.events.empty() ? 0.0 : so_far.events.back().F, so_far.F_max,
                   so_far.seconds, isatty(2) ? "   " : "\n");
  };
  quasi_static_fracture_result r;
  if (o.refactor == refactor_policy::every_event) {
    eigen_ldlt solver;
    r = quasi_static_fracture(*test, o, solver);
  } else {
    reused_factor<eigen_ldlt> solver;
    r = quasi_static_fracture(*test, o, solver);
  }
  if (progress && isatty(2)) std::fprintf(stderr, "\n");
  const double R = test->options().R;
  const auto& first = r.events.empty() ? quasi_static_fracture_event{} : r.events.front();
  std::printf("%ld steps, %zu beams broken; first at F = %.5g N, (%.3f, %.3f) R; F_max = %.5g N at delta = %.4g m; "
              "sigma_BTS = %.5g Pa\n",
              r.steps, r.events.size(), first.F, first.x / R, first.y / R, r.F_max, r.delta_at_peak, r.sigma_BTS);
  std::printf("end: %s; crack along the diameter %.3f; worst residual %.2e, energy %.2e, balance %.2e; %ld floating\n",
              r.split ? "split" : r.dropped ? "load drop" : r.unloaded ? "unloaded" : "max_events", r.crack_length,
              r.worst_residual, r.worst_energy, r.worst_balance, r.floating);
  std::printf("solver %s: %d factorisations (%.3f s), %d reused solves, %ld CG iterations, solves %.3f s; run %.3f s, "
              "%.3g steps/s\n",
              r.solver.c_str(), r.refactorizations, r.factor_seconds, r.reused_solves, r.cg_iterations, r.solve_seconds,
              r.seconds, double(r.steps) / r.seconds);
  if (!json.empty()) {
    io::json_object out;
    out.set("particles", static_cast<long long>(test->get_scene().p.size()))
        .set("bonds", static_cast<long long>(test->bond_count()))
        .set("criterion", o.criterion)
        .set("sigma_f", o.sigma_f)
        .set("tau_f", o.tau_f)
        .set("steps", static_cast<long long>(r.steps))
        .set("broken", static_cast<long long>(r.events.size()))
        .set("F_first", first.F)
        .set("F_max", r.F_max)
        .set("delta_at_peak", r.delta_at_peak)
        .set("sigma_BTS", r.sigma_BTS)
        .set("split", r.split)
        .set("dropped", r.dropped)
        .set("crack_length", r.crack_length)
        .set("worst_residual", r.worst_residual)
        .set("worst_energy", r.worst_energy)
        .set("floating", static_cast<long long>(r.floating))
        .set("solver", r.solver)
        .set("refactorizations", r.refactorizations)
        .set("reused_solves", r.reused_solves)
        .set("cg_iterations", static_cast<long long>(r.cg_iterations))
        .set("factor_seconds", r.factor_seconds)
        .set("solve_seconds", r.solve_seconds)
        .set("seconds", r.seconds)
        .set("build_seconds", build_s);
    out.write(json);
  }
  write_csv(r);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    return examples::exit_status(e);
  }
}
