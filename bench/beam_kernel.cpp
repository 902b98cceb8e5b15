// bench/beam_kernel.cpp: rates of the cohesive beam bond kernel and of the full step.
//
//   beam_kernel_<D>d_<S>/threads:<n>  bond_forces::accumulate (bond loop + CSR gather) on a
//                                     jittered polydisperse lattice of about 1 million
//                                     bonds (Z = 7.5 in 3D, 4.5 in 2D)
//   full_step_<D>d_double/threads:<n> velocity_verlet::step of a scene with bond_forces
//                                     and rayleigh_damping (bonds + integration + damping)
//   beam_bond_loop_3d_double, beam_gather_3d_double
//                                     the two halves of beam_kernel_3d_double, timed apart
//   stream_triad_double/threads:<n>   a[i] = b[i] + s c[i] on three arrays of 400 MB in
//                                     total: the machine's streaming bandwidth, to turn
//                                     bytes_per_second of the kernels into a fraction
//
// items_per_second = bond-steps/s. Threads are OpenMP threads (omp_set_num_threads), not
// Google Benchmark's ->Threads(), which would run independent copies. docs/performance.md
// has the commands and the results; scripts/bench_table.py makes the table.
#include "bench_support.hpp"

#include <memory>

namespace {

using namespace beamdem;
namespace bb = beamdem::bench;

template <class Sp>
using kernel_scene = scene<Sp, bond_forces<cohesive_beam<Sp>>>;
template <class Sp>
using step_scene = scene<Sp, bond_forces<cohesive_beam<Sp>>, rayleigh_damping<Sp>>;

template <class Scene>
Scene make_scene() {
  using Sp = typename Scene::space_type;
  using S = typename Sp::scalar;
  const bb::cluster_params c;
  if constexpr (Scene::template has<rayleigh_damping<Sp>>)
    return Scene(particles<Sp>{}, bond_forces<cohesive_beam<Sp>>(cohesive_beam<Sp>(S(c.E_mu), S(c.r_mu))),
                 rayleigh_damping<Sp>{});
  else
    return Scene(particles<Sp>{}, bond_forces<cohesive_beam<Sp>>(cohesive_beam<Sp>(S(c.E_mu), S(c.r_mu))));
}

/// One cluster per scene type, built on first use and shared by the thread variants.
template <class Scene>
Scene& cluster() {
  static std::unique_ptr<Scene> s;
  if (!s) {
    s = std::make_unique<Scene>(make_scene<Scene>());
    bb::build_cluster(*s);
  }
  return *s;
}

template <int D, class S>
void beam_kernel(benchmark::State& st, int threads) {
  using Sp = space<D, S>;
  auto& s = cluster<kernel_scene<Sp>>();
  auto& bf = s.template get<bond_forces<cohesive_beam<Sp>>>();
  const double nb = bf.b.size(), np = s.p.size();
  for (auto _ : st) {
    bf.accumulate(s);
    benchmark::DoNotOptimize(s.p.f.data());
    benchmark::ClobberMemory();
  }
  bb::report(st, nb, np, bb::traffic<Sp>::kernel(nb, np), threads);
}

/// The two halves of the kernel, to see where its time goes: part 0 = bond loop only
/// (deform + loads into bonds::load), part 1 = CSR gather only.
template <int D, class S, int Part>
void kernel_part(benchmark::State& st, int threads) {
  using Sp = space<D, S>;
  auto& s = cluster<kernel_scene<Sp>>();
  auto& bf = s.template get<bond_forces<cohesive_beam<Sp>>>();
  const double nb = bf.b.size(), np = s.p.size();
  using tr = bb::traffic<Sp>;
  for (auto _ : st) {
    if constexpr (Part == 0)
      bf.template compute_bond_loads<false>(s.p);
    else
      bf.gather(s.p);
    benchmark::ClobberMemory();
  }
  const double s_ = sizeof(S);
  const double bytes = Part == 0 ? sizeof(typename tr::state) + 2.0 * sizeof(beamdem::index_t) + sizeof(bond_load<Sp>) +
                                       (tr::D + tr::O) * s_ * np / nb
                                 : sizeof(bond_load<Sp>) + 2.0 * sizeof(beamdem::index_t) +
                                       (sizeof(beamdem::index_t) + 2 * (tr::D + tr::A) * s_) * np / nb;
  bb::report(st, nb, np, bytes, threads);
}

template <int D, class S>
void full_step(benchmark::State& st, int threads) {
  using Sp = space<D, S>;
  using Scene = step_scene<Sp>;
  static S dt = S(0);
  auto& s = cluster<Scene>();
  if (dt == S(0)) {
    // damping ratio 5% between omega_max / 100 and omega_max, step half the critical one
    const S w = s.template get<bond_forces<cohesive_beam<Sp>>>().omega_max(s);
    s.template get<rayleigh_damping<Sp>>() = rayleigh_damping<Sp>::from_ratio(S(0.05), w / S(100), w);
    dt = s.critical_dt() / S(2);
  }
  velocity_verlet<Scene> vv(s, dt);
  const double nb = s.template get<bond_forces<cohesive_beam<Sp>>>().b.size(), np = s.p.size();
  for (auto _ : st) {
    vv.step();
    benchmark::DoNotOptimize(s.p.x.data());
    benchmark::ClobberMemory();
  }
  bb::report(st, nb, np, bb::traffic<Sp>::full_step(nb, np), threads);
  st.counters["dt_over_dt_crit"] = dt / vv.critical_dt();
}

/// STREAM triad on three arrays, 400 MB in total; bytes counted STREAM's way (24 per
/// element: two reads, one write; the write-allocate read is not counted).
void stream_triad(benchmark::State& st, int threads) {
  constexpr std::int64_t n = 400'000'000 / (3 * sizeof(double));
  static std::unique_ptr<double[]> a, b, c;
  if (!a) {
    a.reset(new double[n]);
    b.reset(new double[n]);
    c.reset(new double[n]);
    detail::parallel_for(n, [&](std::int64_t i) {  // first touch by the threads that use it
      a[i] = 0.0;
      b[i] = 1.0;
      c[i] = 2.0;
    });
  }
  double* pa = a.get();
  const double* pb = b.get();
  const double* pc = c.get();
  const double scale = 3.0;
  for (auto _ : st) {
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
    for (std::int64_t i = 0; i < n; ++i) pa[i] = pb[i] + scale * pc[i];
    benchmark::DoNotOptimize(pa);
    benchmark::ClobberMemory();
  }
  st.SetBytesProcessed(st.iterations() * n * 3 * static_cast<std::int64_t>(sizeof(double)));
  st.counters["array_MB"] = 3.0 * n * sizeof(double) / 1e6;
  st.counters["omp_threads"] = threads;
}

}  // namespace

int main(int argc, char** argv) {
  bb::register_threads("stream_triad_double", stream_triad);
  bb::register_threads("beam_kernel_2d_float", beam_kernel<2, float>);
  bb::register_threads("beam_kernel_2d_double", beam_kernel<2, double>);
  bb::register_threads("beam_kernel_3d_float", beam_kernel<3, float>);
  bb::register_threads("beam_kernel_3d_double", beam_kernel<3, double>);
  bb::register_threads("beam_bond_loop_3d_double", kernel_part<3, double, 0>);
  bb::register_threads("beam_gather_3d_double", kernel_part<3, double, 1>);
  bb::register_threads("full_step_2d_double", full_step<2, double>);
  bb::register_threads("full_step_3d_double", full_step<3, double>);
  benchmark::AddCustomContext("omp_max_threads", std::to_string(detail::max_threads()));
  benchmark::AddCustomContext("sizeof_state_3d_double", std::to_string(sizeof(cohesive_beam_state<space<3, double>>)));
  benchmark::AddCustomContext("sizeof_load_3d_double", std::to_string(sizeof(bond_load<space<3, double>>)));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
