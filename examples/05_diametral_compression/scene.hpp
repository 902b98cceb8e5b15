// examples/05_diametral_compression/scene.hpp: the main job's packing (presets::build, with
// its retries) and quasi-static solve, with what they print; instantiated once per
// dimension and scalar in scene_<D><f|d>.cpp, apart from the readings (run.hpp), so that
// no translation unit compiles both the solvers and the estimators.
#pragma once

#include "job.hpp"

namespace job {

template <class Test>
std::unique_ptr<Test> pack(const args& a, bd::presets::build_report<typename Test::S>& rep) {
  using Sp = typename Test::space_type;
  const auto& o = a.o();
  if constexpr (Test::beam)
    std::printf("diametral compression %dD: R = %g m, h = %g m, lambda = %g, E_mu = %g Pa, r_mu = %g\n", Sp::dim, o.R, o.h,
                o.lambda, o.E_mu, o.r_mu);
  else
    std::printf("diametral compression %dD: R = %g m, h = %g m, lambda = %g, parallel bonds E_c = %g Pa, lambda_b = %g, "
                "k_n / k_s = %g\n", Sp::dim, o.R, o.h, o.lambda, a.bpm.E_c, a.bpm.lambda, a.bpm.kn_over_ks);
  std::unique_ptr<Test> test;
  {
    // the bars hold their state in shared objects: the test keeps a copy of its options
    auto packing = std::make_shared<pack_display>();
    auto solving = std::make_shared<solve_display>();
    bd::presets::plan pl = a.plan;
    pl.p.options.pack_progress = [packing](const bd::pack_progress& e) { (*packing)(e); };
    pl.p.options.solve_progress = [solving](const bd::static_progress& e) { (*solving)(e); };
    const auto note = [&](const std::string& n) {
      packing->finish();
      std::fprintf(stderr, "%s\n", n.c_str());
    };
    if constexpr (Test::beam)
      test = bd::presets::build<Sp>(pl, &rep, note);
    else
      test = bd::presets::build<Sp>(pl, typename Test::law(a.bpm.E_c, a.bpm.lambda, a.bpm.kn_over_ks), &rep, note);
    packing->end();
  }
  const auto& p = test->get_scene().p;
  std::printf("  packing      %d particles (mean diameter %.4g m), %d bonds, Z = %.3f, phi = %.4f, %.1f s\n", p.size(),
              test->mean_diameter(), test->bond_count(), double(test->network().Z), double(rep.pack.phi),
              rep.pack.seconds);
  if (o.surface_correction) {
    const auto& sc = test->surface_correction();
    std::printf("  surface correction  %d bonds cut by the drill, %d particles at the cut, %d beams stiffened "
                "(mean x %.3f, max x %.3f)\n",
                sc.lost_bonds, sc.skin_particles, sc.beams_scaled, sc.mean_factor, sc.max_factor);
  }
  std::printf("  platens      %s, %d + %d driven particles, contact half-angle alpha = %.4f rad\n",
              test->sprung() ? "sprung (uniform traction)" : "rigid and stuck", test->driven(1), test->driven(2),
              test->alpha());
  return test;
}

template <class Test>
bd::diametral_compression_result solve(Test& test, const std::string& backend) {
  using Sp = typename Test::space_type;
  const auto& o = test.options();
  progress_bar bar("relaxing");
  std::fflush(stdout);
  const bool direct = o.solver == bd::diametral_compression_options::solver_kind::direct;
  const auto show = [&](const bd::relax_progress& pr) {
    if (direct) return;  // the direct path's phases have their own bars (solve_display)
    char extra[96];
    std::snprintf(extra, sizeof extra, "residual %.2e (target %.0e), %ld steps", pr.residual, o.tolerance, pr.steps);
    bar.update(pr.fraction, pr.seconds, extra);
  };
  bd::diametral_compression_result res;
  if (backend == "cholmod") {
    if constexpr (std::is_same_v<typename Sp::scalar, float> || !Test::beam)
      bd::detail::fail("--solver cholmod: beams in double precision only (drop --float, --law bpm)");
    else
      res = solve_on_cholmod(test, show);
  } else if (backend == "gamg") {
    if constexpr (std::is_same_v<typename Sp::scalar, float> || !Test::beam)
      bd::detail::fail("--solver gamg: beams in double precision only (drop --float, --law bpm)");
    else
      res = solve_on_petsc(test, show);
  } else {
    res = test.solve(show);
  }
  bar.done();
  std::printf("  equilibrium  F = %.6g N, |F_left + F_right| / F = %.2e, residual / F = %.2e, %ld %s, %.1f s\n", res.F,
              res.balance, res.residual, res.steps, direct ? "Newton iterations" : "FIRE steps", res.seconds);
  if (direct) {
    const auto& dr = test.direct_report();
    std::printf("               direct (%s): %lld dofs, %lld + %lld nonzeros (K, L), assembly %.1f s, factor %.1f s, "
                "solves %.1f s, %lld floating particles tied\n",
                dr.solver.c_str(), static_cast<long long>(dr.dofs), static_cast<long long>(dr.matrix_nonzeros),
                static_cast<long long>(dr.factor_nonzeros), dr.assemble_seconds, dr.factor_seconds, dr.solve_seconds,
                static_cast<long long>(dr.floating));
  }
  std::printf("               elastic energy %.6g J vs platen work F delta %.6g J (ratio %.5f)\n", res.elastic_energy,
              res.work, res.elastic_energy / res.work);
  return res;
}

}  // namespace job
