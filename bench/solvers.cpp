// bench/solvers.cpp: the LinearSolver backends (solvers/linear_solver.hpp) on the tangent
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
//
// Where the component petsc is found (BEAMDEM_BENCH_PETSC), on the 3D tablet's rest
// tangent (the main job's 3D preset, seed 1, with its rigid-body modes):
//   setup3d/<amg>/<N>         petsc_gamg::factorize: the copy of K and the multigrid set-up
//   solve3d/<amg>/<N>         one CG solve to a relative residual of 1e-10
// <amg>: 0 = GAMG, 1 = hypre's BoomerAMG. Counters: dofs, iterations, hierarchy_nonzeros.
#include <beamdem/integrate/direct_static.hpp>
#include <beamdem/scenes/presets.hpp>
#include <beamdem/solvers/linear_solver.hpp>
#if BEAMDEM_BENCH_CHOLMOD
#include <beamdem/solvers/cholmod.hpp>
#endif
#if BEAMDEM_BENCH_PETSC
#include <beamdem/solvers/petsc.hpp>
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

#if BEAMDEM_BENCH_PETSC
/// The rest-state tangent of the 3D preset at n particles and its rigid-body modes (cached).
const std::pair<sparse_matrix, Eigen::MatrixXd>& tangent_3d(long n) {
  using S3 = space<3, double>;
  static std::map<long, std::pair<sparse_matrix, Eigen::MatrixXd>> cache;
  auto& KZ = cache[n];
  if (KZ.first.rows() == 0) {
    auto plan = presets::calibrate(presets::tablet_3d());
    plan.p.options.particles = n;
    auto t = presets::build<S3>(plan);
    auto& s = t->get_scene();
    s.prepare();
    const auto& b = s.get<bond_forces<cohesive_beam<S3>>>().b;
    std::int64_t nf = 0;
    const auto dof = free_dofs(s.p, nf);
    const auto floating = floating_particles(s.p, b);
    KZ.first = bond_tangent(s.p, b, dof, nf, floating, 1e-8);
    KZ.second = rigid_body_modes(s.p, dof, nf);
  }
  return KZ;
}

petsc_options amg_of(const benchmark::State& state) {
  petsc_options o;
  o.preconditioner = state.range(0) == 0 ? petsc_options::amg::gamg : petsc_options::amg::boomeramg;
  return o;
}

void setup3d(benchmark::State& state) {
  const auto& [K, Z] = tangent_3d(state.range(1));
  petsc_gamg l(amg_of(state));
  for (auto _ : state) l.factorize(K, Z);
  state.SetItemsProcessed(state.iterations() * K.rows());
  state.counters["dofs"] = double(K.rows());
  state.counters["hierarchy_nonzeros"] = double(l.report().factor_nonzeros);
}

void solve3d(benchmark::State& state) {
  const auto& [K, Z] = tangent_3d(state.range(1));
  petsc_gamg l(amg_of(state));
  l.factorize(K, Z);
  const Eigen::VectorXd g = load(K);
  for (auto _ : state) {
    Eigen::VectorXd x = l.solve(g);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(state.iterations() * K.rows());
  state.counters["dofs"] = double(K.rows());
  state.counters["iterations"] = l.report().iterations;
}
#endif

}  // namespace

#if BEAMDEM_BENCH_PETSC
BENCHMARK(setup3d)->ArgsProduct({{0, 1}, {20000, 100000}})->Unit(benchmark::kMillisecond);
BENCHMARK(solve3d)->ArgsProduct({{0, 1}, {20000, 100000}})->Unit(benchmark::kMillisecond);
#endif
BENCHMARK_TEMPLATE(factorize, eigen_ldlt)->Arg(5000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(solve, eigen_ldlt)->Arg(5000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);
#if BEAMDEM_BENCH_CHOLMOD
BENCHMARK_TEMPLATE(factorize, cholmod_llt)->Arg(5000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(solve, cholmod_llt)->Arg(5000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);
#endif
BENCHMARK(reuse)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(refactorize)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
