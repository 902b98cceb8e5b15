// examples/04_calibration/virtual_tests_def.hpp: the definitions of the virtual tests
// (virtual_tests.hpp), instantiated once per dimension by virtual_tests_2.cpp and
// virtual_tests_3.cpp.
#pragma once

#include "virtual_tests.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

template <int D>
calib::measured calib::measure(const cal::sample<D>& s, double E_mu, double r_mu, int axes, double tol) {
  measured m;
  for (int a = 0; a < axes; ++a) {
    cal::elastic_options o;
    o.axis = a;
    o.tolerance = tol;
    const auto r = cal::elastic_test(s, E_mu, r_mu, o);
    std::printf("    axis %d: E_M = %.6g Pa (E_M/E_mu %.5f; from the reaction F/A %.5f), nu_M = %.5f (lateral %.5f %.5f), relax %lld steps, residual %.2g, "
                "U/W-1 %.2g, K/U %.2g, reactions balance %.2g, %d interior, %.1f s\n",
                a, r.E_M, r.E_ratio, r.E_M_reaction / E_mu, r.nu_M, r.nu_lateral[0], r.nu_lateral[1], (long long)r.steps, r.residual,
                r.energy_balance, r.kinetic_ratio, r.reaction_balance, int(r.interior), r.seconds);
    std::fflush(stdout);
    if (!r.converged) throw beamdem::error("calibration: relax did not converge");
    m.E_axes.push_back(r.E_M);
    m.E_reaction += r.E_M_reaction / axes;
    m.nu_axes.push_back(r.nu_M);
    m.E_M += r.E_M / axes;
    m.nu_M += r.nu_M / axes;
    m.residual = std::max(m.residual, r.residual);
    m.energy = std::max(m.energy, std::abs(r.energy_balance));
    m.kinetic = std::max(m.kinetic, r.kinetic_ratio);
    m.steps += r.steps;
    m.seconds += r.seconds;
  }
  return m;
}

template <int D>
calib::cal::strength_result calib::tension_peak(const cal::sample<D>& s, double E_mu, double r_mu,
                                                const std::vector<double>& factor, const cal::strength_options& o) {
  return cal::tension_strength(s, E_mu, r_mu, factor, o);
}
