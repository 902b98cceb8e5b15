// bench/float_energy.cpp: energy drift of undamped float dynamics over long runs.
//
//   float_energy<D>/<n>           a ringing cluster (10 x 10 in 2D, 5 x 5 x 5 in 3D, spacing
//                                 2 mm, coordinates up to 2 cm, E_mu = 2 GPa, r_mu = 0.5) at
//                                 0.5 dt_crit for n steps; counter E_over_E0 is the total
//                                 energy after the run over the initial one (1 = no drift)
//
// The figure behind float_undamped_max_steps (integrate/velocity_verlet.hpp) and the
// "Float dynamics" paragraph of docs/model.md; items_per_second = particle-steps/s.
// The 1e6-step 2D run takes about a minute:
//   bench_float_energy --benchmark_filter='float_energy<2>/1000000'
#include "bench_support.hpp"

#include <numbers>

namespace {

using namespace beamdem;

template <int D>
void float_energy(benchmark::State& st) {
  using Sp = space<D, float>;
  using law = cohesive_beam<Sp>;
  const std::int64_t steps = st.range(0);
  double ratio = 0, n = 0;
  for (auto _ : st) {
    const int side = D == 2 ? 10 : 5;
    const double h = 2e-3;
    particles<Sp> p;
    std::vector<bond_pair> pairs;
    for (int k = 0; k < (D == 2 ? 1 : side); ++k)
      for (int j = 0; j < side; ++j)
        for (int i = 0; i < side; ++i) {
          typename Sp::vector x;
          x(0) = float(h * i), x(1) = float(h * j);
          if constexpr (D == 3) x(2) = float(h * k);
          p.add(x, float(0.45 * h), 1500.f);
        }
    for (beamdem::index_t a = 0; a < p.size(); ++a)
      for (beamdem::index_t b = a + 1; b < p.size(); ++b)
        if ((p.x.col(b) - p.x.col(a)).template cast<double>().norm() < 1.5 * h) pairs.push_back({a, b});
    scene<Sp, bond_forces<law>> s{p, bond_forces<law>(law(2e9f, 0.5f))};
    s.template get<bond_forces<law>>().connect(s.p, pairs);
    const double L = side * h;
    for (beamdem::index_t i = 0; i < s.p.size(); ++i) {
      const double x = s.p.x(0, i) / L, y = s.p.x(1, i) / L;
      s.p.v(1, i) = float(0.05 * std::sin(std::numbers::pi * x));
      s.p.v(0, i) = float(0.03 * std::cos(std::numbers::pi * y));
      if constexpr (D == 3) s.p.v(2, i) = float(0.02 * std::sin(2 * std::numbers::pi * x * y));
    }
    velocity_verlet vv(s, 0.5f * s.critical_dt(), dt_check::enforce, growth_check::watch, float_dynamics::accept_heating);
    const double E0 = s.total_energy();
    vv.run(steps);
    ratio = double(s.total_energy()) / E0;
    n = double(s.p.size());
  }
  st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()) * steps * static_cast<std::int64_t>(n));
  st.counters["E_over_E0"] = ratio;
  st.counters["particles"] = n;
  st.counters["steps"] = double(steps);
}

}  // namespace

BENCHMARK_TEMPLATE(float_energy, 2)->Arg(1000)->Arg(100000)->Arg(1000000)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_TEMPLATE(float_energy, 3)->Arg(1000)->Arg(100000)->Arg(1000000)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK_MAIN();
