// bench/scene_overhead.cpp: what does the compile-time scene cost?
//
//   scene_bonds_only_3d_double/threads:<n>         scene<Sp, bond_forces<law>>::compute_forces()
//   hand_loop_3d_double/threads:<n>                the same work written out by hand: clear
//                                                  loads, bonds in SIMD batches of the law's
//                                                  batch_loads (scalar deform + loads for the
//                                                  rest), gather per particle in CSR order
//   scene_with_unused_effects_3d_double/threads:<n> the bonds-only scene plus effects with no
//                                                  hooks: must cost nothing
//
//   verlet_step_growth_watch_3d_double/threads:<n>  one velocity_verlet step of the bonds-only
//   verlet_step_growth_off_3d_double/threads:<n>    scene with the energy-growth monitor on
//                                                  (the default) and off: the monitor's cost
//                                                  is the difference (one ordered sum of the
//                                                  kinetic energy over the particles)
//
// Issue 2 acceptance: the bonds-only scene runs within 5% of the hand-written loop.
// items_per_second = bond-steps/s, as in beam_kernel.cpp.
#include "bench_support.hpp"

#include <cstdio>
#include <cstdlib>
#include <memory>

namespace {

using namespace beamdem;
namespace bb = beamdem::bench;

using Sp = space<3, double>;
using S = Sp::scalar;
using law = cohesive_beam<Sp>;
using bonds_only = scene<Sp, bond_forces<law>>;

/// Effects with no per-step hook (only prepare, which runs once: an effect must have a
/// hook, effects/effect.hpp): the step generates nothing for them.
struct no_hooks {
  using space_type = Sp;
  template <class Scene>
  void prepare(Scene&) {}
};
struct no_hooks_with_data {
  using space_type = Sp;
  std::vector<double> unused = std::vector<double>(16, 0.0);
  template <class Scene>
  void prepare(Scene&) {}
};
using with_unused = scene<Sp, no_hooks, bond_forces<law>, no_hooks_with_data>;

bonds_only& base() {
  static std::unique_ptr<bonds_only> s;
  if (!s) {
    const bb::cluster_params c;
    s = std::make_unique<bonds_only>(particles<Sp>{}, bond_forces<law>(law(S(c.E_mu), S(c.r_mu))));
    bb::build_cluster(*s, c);
  }
  return *s;
}

/// The same particles and bonds (copied) in a scene that also names hookless effects.
with_unused& unused() {
  static std::unique_ptr<with_unused> s;
  if (!s) {
    auto& b = base();
    const auto& bf = b.get<bond_forces<law>>();
    s = std::make_unique<with_unused>(b.p, no_hooks{}, bond_forces<law>(bf.law, bf.b), no_hooks_with_data{});
    s->prepare();
  }
  return *s;
}

/// The hand-written equivalent of compute_forces() for a bonds-only scene.
void hand_loop(particles<Sp>& p, bonds<Sp, law>& b) {
  using vector = Sp::vector;
  using angular = Sp::angular;
  using coeffs = Sp::orientation_coeffs;
  p.f.setZero();
  p.t.setZero();
  const double* x = p.x.data();
  const double* q = p.q.data();
  const auto* state = b.state.data();
  const bond_pair* ends = b.ends.data();
  bond_load<Sp>* load = b.load.data();
  const std::int64_t nb = b.size(), np = p.size();
  // one bond, scalar: broken bonds carry no load
  const auto scalar = [&](std::int64_t k) {
    const auto& st = state[k];
    if (st.broken) {
      load[k] = bond_load<Sp>{};
      return;
    }
    const beamdem::index_t i = ends[k][0], j = ends[k][1];
    const auto d = law::deform(st, Eigen::Map<const vector>(x + 3 * i), Eigen::Map<const vector>(x + 3 * j),
                               Eigen::Map<const coeffs>(q + 4 * i), Eigen::Map<const coeffs>(q + 4 * j));
    load[k] = law::loads(st, d.n, d.L, d.delta, d.theta_i, d.theta_j, d.phi);
  };
  // batches of W bonds through the law's SIMD kernel; the lanes it leaves, and the
  // last nb mod W bonds, scalar
  constexpr int W = detail::batch_width<S>;
  const std::int64_t batches = nb / W;
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
  for (std::int64_t c = 0; c < batches; ++c) {
    double nL[W][4];
    const unsigned rest = law::batch_loads<W>(state + c * W, ends + c * W, x, q, load + c * W, nL);
    for (int l = 0; l < W; ++l)
      if (rest >> l & 1u) scalar(c * W + l);
  }
  for (std::int64_t k = batches * W; k < nb; ++k) scalar(k);
  const beamdem::index_t* offset = b.offset.data();
  const beamdem::index_t* entry = b.entry.data();
  double* f = p.f.data();
  double* t = p.t.data();
#if defined(_OPENMP)
#pragma omp parallel for schedule(static)
#endif
  for (std::int64_t i = 0; i < np; ++i) {
    vector fi = vector::Zero();
    angular ti = angular::Zero();
    for (beamdem::index_t e = offset[i]; e < offset[i + 1]; ++e) {
      const beamdem::index_t code = entry[e];
      const bond_load<Sp>& l = load[code >> 1];
      if (code & 1) {
        fi += l.f;
        ti += l.mj;
      } else {
        fi -= l.f;
        ti += l.mi;
      }
    }
    Eigen::Map<vector>(f + 3 * i) += fi;
    Eigen::Map<angular>(t + 3 * i) += ti;
  }
}

template <class Scene>
void report(benchmark::State& st, Scene& s, int threads) {
  const double nb = s.template get<bond_forces<law>>().b.size(), np = s.p.size();
  // compute_forces = kernel + clearing f and t (written once more per particle)
  const double bytes = bb::traffic<Sp>::kernel(nb, np) + 2.0 * 3 * sizeof(S) * np / nb;
  bb::report(st, nb, np, bytes, threads);
}

void scene_bonds_only(benchmark::State& st, int threads) {
  auto& s = base();
  for (auto _ : st) {
    s.compute_forces();
    benchmark::DoNotOptimize(s.p.f.data());
    benchmark::ClobberMemory();
  }
  report(st, s, threads);
}

void hand(benchmark::State& st, int threads) {
  auto& s = base();
  auto& b = s.get<bond_forces<law>>().b;
  for (auto _ : st) {
    hand_loop(s.p, b);
    benchmark::DoNotOptimize(s.p.f.data());
    benchmark::ClobberMemory();
  }
  report(st, s, threads);
}

void scene_unused(benchmark::State& st, int threads) {
  auto& s = unused();
  for (auto _ : st) {
    s.compute_forces();
    benchmark::DoNotOptimize(s.p.f.data());
    benchmark::ClobberMemory();
  }
  report(st, s, threads);
}

/// Verlet steps on a copy of the cluster at half the critical step (stable: the monitor
/// never stops it, so both variants do the same work but the monitor's).
void verlet_step(benchmark::State& st, int threads, growth_check g) {
  auto& b = base();
  const auto& bf = b.get<bond_forces<law>>();
  bonds_only s{b.p, bond_forces<law>(bf.law, bf.b)};
  velocity_verlet vv(s, S(0.5) * s.critical_dt(), dt_check::enforce, g);
  for (auto _ : st) {
    vv.step();
    benchmark::DoNotOptimize(s.p.x.data());
    benchmark::ClobberMemory();
  }
  report(st, s, threads);
}
void verlet_watch(benchmark::State& st, int threads) { verlet_step(st, threads, growth_check::watch); }
void verlet_off(benchmark::State& st, int threads) { verlet_step(st, threads, growth_check::off); }

/// The hand loop and the scene must compute the same forces (else the comparison is moot).
/// Equal to round-off, not bitwise: the same inline SIMD kernel, compiled into two
/// functions, may contract a different set of a * b + c into fused multiply-adds.
void check_same_forces() {
  auto& s = base();
  s.compute_forces();
  const Eigen::MatrixXd f_scene = s.p.f, t_scene = s.p.t;
  hand_loop(s.p, s.get<bond_forces<law>>().b);
  const double df = (s.p.f - f_scene).cwiseAbs().maxCoeff() / f_scene.cwiseAbs().maxCoeff();
  const double dt = (s.p.t - t_scene).cwiseAbs().maxCoeff() / t_scene.cwiseAbs().maxCoeff();
  if (!(df < 1e-12) || !(dt < 1e-12)) {
    std::fprintf(stderr, "scene_overhead: hand loop and scene forces differ: max |df| / max |f| = %g, torques %g (limit 1e-12)\n", df, dt);
    std::exit(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // interleaved per thread count, so that drifting machine load hits both alike
  for (int t : {1, 2}) {
    bb::register_threads("hand_loop_3d_double", hand, {t});
    bb::register_threads("scene_bonds_only_3d_double", scene_bonds_only, {t});
    bb::register_threads("scene_with_unused_effects_3d_double", scene_unused, {t});
  }
  for (int t : {1, 2}) {
    bb::register_threads("verlet_step_growth_off_3d_double", verlet_off, {t});
    bb::register_threads("verlet_step_growth_watch_3d_double", verlet_watch, {t});
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  check_same_forces();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
