// tools/platen_bias.cpp: is the low centre of the 2D Brazilian disc the platens' doing?
//
// The scene (scenes/diametral_compression.hpp) drives its contact zones rigidly and
// stuck. The closed form it is compared with (Hondros with arc) loads the arc by a uniform
// pressure. This tool puts the same packing, bonds and calibrated beams under both
// boundary conditions and reads the centre through the Michell fit (stress/michell_fit.hpp,
// the main job's defaults), each beside the closed form through the same fit:
//   * rigid:  the zones held rigid and stuck, moved by +-strain R (the scene's platens),
//             relaxed by FIRE;
//   * sprung: the zones free, pulled by driven_groups::add_sprung (a spring of
//             K_FACTOR x zone particles x the mean axial beam stiffness on the zone's
//             radius-weighted mean position): a uniform traction, as in the closed form.
//             Relaxed by FIRE. (The scene now offers the same platens itself,
//             options.platens = sprung, main job --sprung-platens, on both solvers.)
// The packing is deflated (compress_phi 0.835) at Z = 6 unless COMPRESS_PHI or Z say
// otherwise, the setting whose scatter is smallest (docs/diametral-compression.md, "One
// run's centre: the platens' bias and the packing").
//
// A diagnostic, not built by CMake. From the repository root:
//   g++ -std=c++20 -O2 -fopenmp -Iinclude -I/usr/include/eigen3 tools/platen_bias.cpp -o build/platen_bias
//   [COMPRESS_PHI=0.835] [Z=6] [K_FACTOR=1] OMP_NUM_THREADS=1 build/platen_bias N SEED ALPHA rigid|sprung
// At 20,000 discs and alpha 0.1, each mode takes about a minute on one thread (2,600 to
// 5,900 FIRE steps, seeds 1 to 8), after the scene's own direct solve, which sets the
// force scale.
#include <beamdem/analytic/brazilian_disc.hpp>
#include <beamdem/calibration/reference_table.hpp>
#include <beamdem/integrate/relax.hpp>
#include <beamdem/scenes/diametral_compression.hpp>
#include <beamdem/stress/michell_fit.hpp>
#include <beamdem/stress/zhou.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>

namespace bd = beamdem;
using Sp = bd::space<2, double>;
using law = bd::cohesive_beam<Sp>;

static double env(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v ? std::atof(v) : fallback;
}

int main(int argc, char** argv) {
  if (argc != 5 || (std::strcmp(argv[4], "rigid") != 0 && std::strcmp(argv[4], "sprung") != 0)) {
    std::fprintf(stderr, "usage: platen_bias N SEED ALPHA rigid|sprung (see the file's head)\n");
    return 2;
  }
  const bool sprung = std::strcmp(argv[4], "sprung") == 0;
  bd::diametral_compression_options o;
  o.particles = std::atol(argv[1]);
  o.seed = std::strtoull(argv[2], nullptr, 10);
  o.alpha = std::atof(argv[3]);
  // 0 would silently mean "the scene's defaults" (240 um particles, alpha from d): refuse
  if (!(o.particles > 0) || !(o.alpha > 0)) {
    std::fprintf(stderr, "platen_bias: N = %s and ALPHA = %s must both be > 0\n", argv[1], argv[3]);
    return 2;
  }
  o.compress_phi = env("COMPRESS_PHI", 0.835);
  o.Z = env("Z", 6);
  const auto bp = bd::calibration::calibrate(5.1e9, 0.24, bd::calibration::reference_table(2));
  o.E_mu = bp.E_mu;
  o.r_mu = bp.r_mu;
  o.solver = bd::diametral_compression_options::solver_kind::direct;
  o.tolerance = 1e-4;
  bd::diametral_compression<Sp> test(o);
  const double R = o.R, h = o.h, delta = o.strain * R;

  const bd::particles<Sp> p_ref = test.reference_particles();
  bd::particles<Sp> p = p_ref;
  bd::bond_forces<law> bf(law(o.E_mu, o.r_mu, o.nu_mu));
  bf.connect(p, test.network().pairs);
  bf.b.build_adjacency(p.size());
  const double kn = bd::mean_axial_stiffness(bf.b);
  const double k = env("K_FACTOR", 1) * double(std::count(p.group.begin(), p.group.end(), 1)) * kn;
  bd::driven_groups<Sp> dg;
  if (sprung) {
    dg.add_sprung(1, Sp::vector::Zero(), k);
    dg.add_sprung(2, Sp::vector::Zero(), k);
  } else {
    dg.add(1, Sp::vector::Zero());
    dg.add(2, Sp::vector::Zero());
  }
  bd::scene<Sp, bd::bond_forces<law>, bd::driven_groups<Sp>> s(std::move(p), std::move(bf), std::move(dg));
  auto& g = s.get<bd::driven_groups<Sp>>();
  // Force scale: F of the scene's own (rigid, direct) solve. Rigid: move the zones by
  // +-delta. Sprung: pull the springs by delta + F / k, so that the zones move by about
  // delta; relax()'s prepare() takes the springs' rest positions as they are now. The
  // rest starts from the affine guess u_x = -delta x / R, as the scene does.
  const double F0 = test.solve().F;
  for (bd::index i = 0; i < s.p.size(); ++i) {
    const auto gr = s.p.group[static_cast<std::size_t>(i)];
    if (gr == 0) s.p.x(0, i) -= delta * p_ref.x(0, i) / R;
    else if (!sprung) s.p.x(0, i) += gr == 1 ? delta : -delta;
  }
  if (sprung) {
    g[1].displacement(0) = delta + F0 / k;
    g[2].displacement(0) = -(delta + F0 / k);
  }
  bd::relax_options<double> ro;
  ro.force_scale = F0;
  ro.tolerance = 1e-5;
  ro.max_steps = 5000000;
  ro.throw_if_not_converged = false;
  const auto r = bd::relax(s, ro);
  s.compute_forces();
  g.measure_all(s);
  const double Fr = g[2].reaction(0), Fl = g[1].reaction(0), F = 0.5 * (Fr - Fl);
  const double res = double(bd::residual_force(s)) / F;
  if (!r.converged || !(res <= 2e-5)) {
    std::fprintf(stderr, "platen_bias: no equilibrium after %lld FIRE steps: residual %g F (limit 2e-5)\n",
                 static_cast<long long>(r.steps), res);
    return 1;
  }
  const auto M = bd::zhou_tensors(s.p, s.get<bd::bond_forces<law>>().b);
  bd::michell_fit_options fo;
  fo.thickness = h;
  const auto fit = bd::fit_michell_field(test.body(), p_ref, M, fo);
  const bd::analytic::brazilian_disc<double> disc_arc(R, h, F, test.alpha());
  const auto fit_th = bd::fit_michell_field(disc_arc, R, 0.0, fo);
  const double pu = F / (std::numbers::pi * R * h);
  const auto sf = (1 / pu) * fit.stress(0, 0), st = (1 / pu) * fit_th.stress(0, 0);
  std::printf(
      "N %lld seed %s alpha %.3f %s: FIRE steps %lld, residual %.1e F, balance %.1e | centre fit %.4f / %.4f, "
      "closed form through the fit %.4f / %.4f, ratio %.4f / %.4f\n",
      static_cast<long long>(s.p.size()), argv[2], test.alpha(), argv[4], static_cast<long long>(r.steps), res,
      std::abs(Fr + Fl) / F, sf.xx, sf.yy, st.xx, st.yy, sf.xx / st.xx, sf.yy / st.yy);
}
