// bench/solvers.cpp: the linear_solver backends (solvers/linear_solver.hpp) on the tangent
// stiffness of the 2D diametral compression test (the main job's 2D preset, seed 1, the
// tangent at the rest state as the scene factorises it):
//
//   factorize/<backend>/<N>   analysis + numeric factorisation of K (first call) and the
//                             numeric factorisation alone after it (same pattern)
//   solve/<backend>/<N>       one solve with the factor
//   reuse/<N>                 reused_factor<eigen_ldlt>: one bond removed (a rank-one
//                             change), CG on the old factor, against
//   refactorize/<N>           the same change, factorised anew
//
// <backend>: eigen_ldlt, and cholmod_llt where the optional component is found (the bench
// is then compiled with BEAMDEM_BENCH_CHOLMOD). items_per_second = dofs per second.
// Counters: dofs, factor_nonzeros, iterations (reuse).
#include <beamdem/integrate/direct_static.hpp>
#include <beamdem/scenes/presets.hpp>
#include <beamdem/solvers/linear_solver.hpp>
#if BEAMDEM_BENCH_CHOLMOD
#include <beamdem/solvers/cholmod.hpp>
#endif

#include <benchmark/benchmark.h>

#include <map>
#include <memory>

namespace {

using namespace beamdem;
using Sp = space<2, double>;

/// The rest-state tangent of the 2D preset at n particles (cached per n).
const sparse_matrix& tangent(long n) {
  static std::map<long, sparse_matrix> cache;
  auto& K = cache[n];
  if (K.rows() == 0) {
    auto plan = presets::calibrate(presets::plane_disc());
    plan.p.options.particles = n;
    auto t = presets::build<Sp>(plan);
    auto& s = t->get_scene();
    s.prepare();
    const auto& b = s.get<bond_forces<cohesive_beam<Sp>>>().b;
    std::int64_t nf = 0;
    const auto dof = free_dofs(s.p, nf);
    const auto floating = floating_particles(s.p, b);
    K = bond_tangent(s.p, b, dof, nf, floating, 1e-8);
  }
  return K;
}

Eigen::VectorXd load(const sparse_matrix& K) { return Eigen::VectorXd::LinSpaced(K.rows(), -1, 1); }

template <class L>
void factorize(benchmark::State& state) {
  const auto& K = tangent(state.range(0));
  L l;
  l.factorize(K);  // analysis outside the loop: the loop measures the numeric factorisation
  for (auto _ : state) l.factorize(K);
  state.SetItemsProcessed(state.iterations() * K.rows());
  state.counters["dofs"] = double(K.rows());
  state.counters["factor_nonzeros"] = double(l.report().factor_nonzeros);
  state.counters["analyse_s"] = l.report().analyse_seconds;
}

template <class L>
void solve(benchmark::State& state) {
  const auto& K = tangent(state.range(0));
  L l;
  l.factorize(K);
  const Eigen::VectorXd g = load(K);
  for (auto _ : state) {
    Eigen::VectorXd x = l.solve(g);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(state.iterations() * K.rows());
}

/// K with one off-diagonal coupling of the middle column removed, as a broken bond does.
sparse_matrix one_bond_less(const sparse_matrix& K) {
  sparse_matrix M = K;
  const int c = static_cast<int>(K.cols() / 2);
  for (sparse_matrix::InnerIterator it(M, c); it; ++it)
    if (it.row() != c) {
      const int r = static_cast<int>(it.row());
      const double k = it.value();  // K + k (e_r - e_c)(e_r - e_c)^T, k = K_rc: rank one, the coupling gone
      it.valueRef() = 0;
      M.coeffRef(c, c) += k;
      M.coeffRef(r, r) += k;
      break;
    }
  return M;
}

void reuse(benchmark::State& state) {
  const auto& K = tangent(state.range(0));
  const sparse_matrix K1 = one_bond_less(K);
  const Eigen::VectorXd g = load(K);
  reused_factor<eigen_ldlt> l;
  l.factorize(K);
  for (auto _ : state) {
    l.update(K1);
    Eigen::VectorXd x = l.solve(g);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(state.iterations() * K.rows());
  state.counters["iterations"] = l.report().iterations;
}

void refactorize(benchmark::State& state) {
  const auto& K = tangent(state.range(0));
  const sparse_matrix K1 = one_bond_less(K);
  const Eigen::VectorXd g = load(K);
  eigen_ldlt l;
  l.factorize(K);
  for (auto _ : state) {
    l.factorize(K1);
    Eigen::VectorXd x = l.solve(g);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(state.iterations() * K.rows());
}

}  // namespace

BENCHMARK_TEMPLATE(factorize, eigen_ldlt)->Arg(5000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(solve, eigen_ldlt)->Arg(5000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);
#if BEAMDEM_BENCH_CHOLMOD
BENCHMARK_TEMPLATE(factorize, cholmod_llt)->Arg(5000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(solve, cholmod_llt)->Arg(5000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);
#endif
BENCHMARK(reuse)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(refactorize)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
