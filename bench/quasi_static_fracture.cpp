// bench/quasi_static_fracture.cpp: the sequentially linear fracture path
// (scenes/quasi_static_fracture.hpp) on the 2D disc of the default preset
// (presets::plane_disc, seed 1, calibrated lactose beams), the first `events` steps of a
// run with the local tensile stress criterion (sigma_f = 2e4 Pa, 3 bond rings), which
// break beams along the loaded diameter:
//
//   reuse_2d/<N>/<events>    reused_factor<eigen_ldlt>, refactor_policy::when_it_pays: CG on
//                            the last factor after each removed beam, a new factorisation
//                            when a solve costs more than the mean since the last one
//   cg_limit_2d/<N>/<events> reused_factor<eigen_ldlt>, refactor_policy::on_cg_limit: a new
//                            factorisation only when CG needs more than 30 iterations
//   refactor_2d/<N>/<events> eigen_ldlt, refactor_policy::every_event: a new numeric
//                            factorisation of K at every step (the symbolic one is reused:
//                            removed beams keep their entries in K's pattern)
//
// Each iteration is a whole run from the intact disc (assembly and first factorisation
// included). items_per_second = steps (linear solves that break beams) per second.
// Counters: factorizations, reused (solves by CG), cg_per_reuse (CG iterations per reused
// solve), factor_s and solve_s (the backend's phases, s), particles.
#include <beamdem/scenes/presets.hpp>
#include <beamdem/scenes/quasi_static_fracture.hpp>

#include <benchmark/benchmark.h>

#include <map>
#include <memory>

namespace {

using namespace beamdem;
using Sp = space<2, double>;

diametral_compression<Sp>& disc(long n) {
  static std::map<long, std::unique_ptr<diametral_compression<Sp>>> cache;
  auto& t = cache[n];
  if (!t) {
    auto pr = presets::plane_disc();
    pr.options.particles = n;
    t = presets::build<Sp>(presets::calibrate(pr));
  }
  return *t;
}

template <class Solver>
void run(benchmark::State& state, refactor_policy policy) {
  auto& t = disc(state.range(0));
  quasi_static_fracture_options o;
  o.criterion = "local_tensile_stress";
  o.sigma_f = 2e4;
  o.max_events = state.range(1);
  o.refactor = policy;
  quasi_static_fracture_result r;
  for (auto _ : state) {
    Solver solver;
    r = quasi_static_fracture(t, o, solver);
    benchmark::DoNotOptimize(r.F_max);
  }
  state.SetItemsProcessed(state.iterations() * r.steps);
  state.counters["factorizations"] = r.refactorizations;
  state.counters["reused"] = r.reused_solves;
  state.counters["cg_per_reuse"] = r.reused_solves > 0 ? double(r.cg_iterations) / r.reused_solves : 0.0;
  state.counters["factor_s"] = r.factor_seconds;
  state.counters["solve_s"] = r.solve_seconds;
  state.counters["particles"] = double(t.get_scene().p.size());
}

void reuse_2d(benchmark::State& state) { run<reused_factor<eigen_ldlt>>(state, refactor_policy::when_it_pays); }
void cg_limit_2d(benchmark::State& state) { run<reused_factor<eigen_ldlt>>(state, refactor_policy::on_cg_limit); }
void refactor_2d(benchmark::State& state) { run<eigen_ldlt>(state, refactor_policy::every_event); }

}  // namespace

BENCHMARK(reuse_2d)->Args({20000, 200})->Iterations(2)->Unit(benchmark::kMillisecond);
BENCHMARK(cg_limit_2d)->Args({20000, 200})->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(refactor_2d)->Args({20000, 200})->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
