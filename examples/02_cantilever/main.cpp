// Lesson 2: a chain cantilever, relaxed quasi-statically.
//
// N + 1 spheres in a straight line, each bonded to the next, make a cantilever of
// length L = 2 R N. The first sphere is clamped (its motion is prescribed: it neither
// moves nor turns), the last carries a transverse tip load P. Beam theory says the tip
// deflects w = P L^3 / (3 E I); the chain's beams are exact cubic elements, so it should
// reproduce this up to the relaxation tolerance. The quasi-static path is FIRE
// (integrate/relax.hpp): damped-like dynamics that stop at the force equilibrium.
//
//   cantilever [--dim 2|3] [--beams N] [--tolerance value] [--json FILE]
#include "common/cli.hpp"

#include <beamdem/beamdem.hpp>
#include <beamdem/io/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

using namespace beamdem;

template <int D>
int lesson(int beams, double tolerance, io::json_object& out) {
  using Sp = space<D, double>;
  using law = cohesive_beam<Sp>;
  // The scene names what it needs: bonds and a constant external load. Nothing else.
  using chain_scene = scene<Sp, bond_forces<law>, external_loads<Sp>>;
  const double R = 1e-3, E_mu = 2.469e9, r_mu = 0.5;
  chain_scene s{particles<Sp>{}, bond_forces<law>(law(E_mu, r_mu)), external_loads<Sp>{}};

  // 1. The chain: particles first (resize + set is the fast way to build many), then bonds.
  s.p.resize(beams + 1);
  std::vector<bond_pair> pairs;
  for (int k = 0; k <= beams; ++k) {
    typename Sp::vector x = Sp::vector::Zero();
    x(0) = 2 * R * k;
    s.p.set(k, x, R, 1515);
    if (k > 0) pairs.push_back({k - 1, k});
  }
  s.template get<bond_forces<law>>().connect(s.p, pairs);

  // 2. Clamp the root: a prescribed particle keeps its (zero) velocity whatever the forces.
  s.p.prescribe(0);

  // 3. Tip load, sized for a deflection of 1e-4 L so the response is geometrically linear.
  const double L = 2 * R * beams, I = std::numbers::pi * std::pow(r_mu * R, 4) / 4;
  const double w_theory = 1e-4 * L, P = 3 * E_mu * I * w_theory / (L * L * L);
  const int dir = D - 1;  // y in 2D, z in 3D
  typename Sp::vector F = Sp::vector::Zero();
  F(dir) = P;
  s.template get<external_loads<Sp>>().add(beams, F);

  // 4. Relax to equilibrium: residual force below tolerance * P.
  relax_options<double> o;
  o.force_scale = P;
  o.tolerance = tolerance;
  o.max_steps = 5000000;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = relax(s, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const double w = s.p.x(dir, beams);
  const double err = std::abs(w - w_theory) / w_theory;
  std::printf("%dD chain of %d beams, L = %g m: tip deflection %.9g m, P L^3/(3 E I) = %.9g m, rel. err %.2e\n", D,
              beams, L, w, w_theory, err);
  std::printf("   relaxed in %lld FIRE steps (%.3f s), residual %.2e of P\n", (long long)r.steps, seconds, r.residual);
  // 5. The deflected shape against the cubic w(x) = P x^2 (3 L - x) / (6 E I).
  double worst_shape = 0;
  for (int k = 1; k <= beams; ++k) {
    const double x = 2 * R * k, wx = P * x * x * (3 * L - x) / (6 * E_mu * I);
    worst_shape = std::max(worst_shape, std::abs(s.p.x(dir, k) - wx) / w_theory);
  }
  std::printf("   worst deviation from the cubic along the chain: %.2e of the tip deflection\n", worst_shape);
  out.set(D == 2 ? "2d" : "3d", io::json_object()
                                    .set("beams", beams)
                                    .set("tip_deflection", w)
                                    .set("tip_deflection_theory", w_theory)
                                    .set("relative_error", err)
                                    .set("shape_error", worst_shape)
                                    .set("relax_steps", (long long)r.steps)
                                    .set("wall_seconds", seconds));
  return err < 0.01 ? 0 : 1;
}

int main(int argc, char** argv) {
  examples::cli args(argc, argv,
                     "cantilever: chain cantilever under a tip load vs P L^3 / (3 E I)\n"
                     "  --dim 2|3|both   dimension (default both)\n"
                     "  --beams N        number of beams, in [1, 1000] (default 20)\n"
                     "  --tolerance t    relative residual force at equilibrium, in [4e-7, 0.1] (default 1e-6;\n"
                     "                   4e-7 is the round-off floor of 20 beams; it rises with N)\n"
                     "  --json FILE      write a JSON summary\n"
                     "  --version        print the library version");
  const std::string dim = args.get_choice("dim", "both", {"2", "3", "both"});
  // FIRE's steps grow fast with the chain: 20 beams relax in 0.2 s, 40 at 1e-5 in 0.8 s,
  // 100 take more than 100 s (2026-12-21, Release); beyond 1000 a run would look hung
  const int beams = int(args.get_int("beams", 20, 1, 1000));
  // 20 beams reach 4e-7 in 48,907 steps and never reach 1e-7 (5M steps, 75 s): below the
  // round-off floor FIRE only runs to its budget; above 0.1 "equilibrium" says nothing (a
  // tolerance of 1 is met after 0 steps)
  const double tol = args.get("tolerance", 1e-6, 4e-7, 0.1);
  const std::string json = args.get_output_file("json", std::string());
  args.check_unknown();
  try {
    io::json_object out;
    int rc = 0;
    if (dim == "2" || dim == "both") rc |= lesson<2>(beams, tol, out);
    if (dim == "3" || dim == "both") rc |= lesson<3>(beams, tol, out);
    if (!json.empty()) out.write(json);
    return rc;
  } catch (const std::exception& e) {
    return examples::exit_status(e);
  }
}
