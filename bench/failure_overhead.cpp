// bench/failure_overhead.cpp: what a failure criterion costs in the bond kernel.
//
//   failure_none_3d_double/threads:<n>        cohesive_beam<Sp, no_failure>: the check compiles away
//   failure_max_tensile_3d_double/threads:<n> cohesive_beam<Sp, max_tensile_stress>, strength
//                                             never reached: the cost of evaluating sigma
//                                             every step and of the breakage count
//   failure_local_3d_double/threads:<n>       cohesive_beam<Sp, local_tensile_stress>, 2 rings,
//                                             strength never reached: the Zhou tensors, the
//                                             halo passes and n . sigma . n per beam
// Same cluster as beam_kernel (about 1 million bonds). items_per_second = bond-steps/s.
#include "bench_support.hpp"

#include <memory>

namespace {

using namespace beamdem;
namespace bb = beamdem::bench;

template <class Law>
using kscene = scene<typename Law::space_type, bond_forces<Law>>;

template <class Law>
kscene<Law>& cluster(Law law) {
  static std::unique_ptr<kscene<Law>> s;
  if (!s) {
    using Sp = typename Law::space_type;
    const bb::cluster_params c;
    s = std::make_unique<kscene<Law>>(particles<Sp>{}, bond_forces<Law>(std::move(law)));
    const int n = bb::sites_per_side(Sp::dim, c.target_bonds, bb::mean_coordination<Sp>(c));
    bb::lattice<Sp> lat(n, c.h, c.rho, c.p_diag, 12345u);
    s->p = std::move(lat.p);
    s->template get<bond_forces<Law>>().connect(s->p, lat.pairs);
    bb::lattice<Sp>::perturb(s->p, c.h, c.eps, 678u);
    s->prepare();
  }
  return *s;
}

template <class Law>
void kernel(benchmark::State& st, int threads, Law law) {
  auto& s = cluster<Law>(std::move(law));
  auto& bf = s.template get<bond_forces<Law>>();
  for (auto _ : st) {
    bf.accumulate(s);
    benchmark::DoNotOptimize(s.p.f.data());
    benchmark::ClobberMemory();
  }
  if (bf.broken_count() != 0) st.SkipWithError("a beam broke: the strength must never be reached here");
  bb::report(st, bf.b.size(), s.p.size(), bb::traffic<typename Law::space_type>::kernel(bf.b.size(), s.p.size()),
             threads);
}

using Sp = space<3, double>;
const bb::cluster_params params;

}  // namespace

int main(int argc, char** argv) {
  bb::register_threads("failure_none_3d_double", [](benchmark::State& st, int t) {
    kernel(st, t, cohesive_beam<Sp, no_failure>(params.E_mu, params.r_mu));
  });
  bb::register_threads("failure_max_tensile_3d_double", [](benchmark::State& st, int t) {
    kernel(st, t, cohesive_beam<Sp, max_tensile_stress<double>>(params.E_mu, params.r_mu, 0.3,
                                                                 max_tensile_stress<double>(1e30)));
  });
  bb::register_threads("failure_local_3d_double", [](benchmark::State& st, int t) {
    kernel(st, t, cohesive_beam<Sp, local_tensile_stress<double>>(params.E_mu, params.r_mu, 0.3,
                                                                   local_tensile_stress<double>(1e30, 0.64, 1.0, 2)));
  });
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
