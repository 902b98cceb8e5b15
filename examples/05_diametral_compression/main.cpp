// examples/05_diametral_compression: THE MAIN JOB. The diametral compression (Brazilian)
// test of a tablet, with or without a central hole: pack, bond, load quasi-statically,
// read the stress field through the Michell fit and the halo, and compare with the closed
// forms. Times on 2 threads of the 2-core machine the docs were measured on:
//
//   diametral_compression                 2D disc of 100,000 discs, no hole (about 15 s)
//   diametral_compression --lambda 0.4    with a hole: K0, K1 against the ring (about 20 s)
//   diametral_compression --dim 3         3D tablet of 20,000 spheres on FIRE
//   diametral_compression --law bpm       the 2D test on parallel bonds, calibrated first
//   diametral_compression --full          the paper's reference tablet: 1.38 million
//                                         spheres, about 11 minutes and 2.1 GB
//
// Output folder (--out): summary.json, profile_x.csv, profile_y.csv, stress.vtp, plots via
// scripts/plot_diametral.py; with --to-failure also fracture_curve.csv, broken_bonds.csv and
// fracture.pvd (docs/outputs.md). docs/diametral-compression.md explains the test. This file
// is the command line over the library's presets and readings (scenes/presets.hpp,
// scenes/readings.hpp); run.hpp and fracture.hpp do the run.
#include "common/cli.hpp"
#include "job.hpp"

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include <unistd.h>

namespace {

namespace bd = beamdem;
using job::args;

const char* usage =
    "usage: diametral_compression [options]\n"
    "  --dim 2|3        2D disc of discs or 3D tablet (default 2)\n"
    "  --radius R       tablet radius in m (default 0.02)\n"
    "  --height h       tablet height in m (default 0.016; 2D: thickness for normalisation)\n"
    "  --lambda L       hole radius / tablet radius in [0, 1) (default 0)\n"
    "  --particles N    about N particles, sets the mean diameter (default 100000 2D, 20000 3D)\n"
    "  --halo X         halo radius R_h = X R without hole (default 0.08), X a with (0.1)\n"
    "  --halo-height Y  3D halo height h_h = Y h (default 0.8)\n"
    "  --halo-sweep X,Y,...  also read the centre (or K0, K1) with these halo ratios beside\n"
    "                   the closed form averaged over each halo; JSON keys halo_sweep_*\n"
    "  --halo-height-sweep Y,Z,...  3D: the same with these halo heights h_h / h at the\n"
    "                   default radius (the stress through the thickness); halo_height_sweep_*\n"
    "  --fit-outer X    fit the plane field (Michell series, stress/michell_fit.hpp) over\n"
    "                   r <= X R, read at the centre (JSON sigma_*_center_fit), or with a hole\n"
    "                   over a <= r <= X R, read at its edge (K0_fit, K1_fit), beside the closed\n"
    "                   form through the same fit (default 0.8 in 2D without a hole, else\n"
    "                   lambda + 0.6 (1 - lambda), the library's, also chosen by 0)\n"
    "  --fit-modes N    Michell modes n = 2, 4, ..., 2N of that fit (default 8)\n"
    "  --reading R      what the summary's sigma_*_center, K0 and K1 report: fit (the\n"
    "                   default) or halo; both are always written as *_fit and *_halo\n"
    "                   (docs/diametral-compression.md, \"Which reading\")\n"
    "  --phi F          target solid fraction (default 0.82 in 2D; 3D 0.64, stepping down\n"
    "                   to 0.62 and 0.60 where a small tablet jams before 0.64)\n"
    "  --compress-phi C pack to C > phi, then shrink the radii to phi (docs/packing.md,\n"
    "                   \"Compress, then deflate\"; default 0.835 in 2D without --phi, whose\n"
    "                   calibration is shipped; 0: off, the 3D default)\n"
    "  --Z Z            target mean cardinal number of the bonds (default 5 in 2D, 7.5\n"
    "                   in 3D); calibrations are shipped for the default packings, so\n"
    "                   another Z keeps the normalised stresses but not F (a note says so)\n"
    "  --min-bonds K    every particle first takes its K nearest candidates (default 3)\n"
    "  --bond-reach G   ... each within gap G = distance / (R_i + R_j) - 1 (default 0.3)\n"
    "  --float          run packing, relaxation and stress in single precision (the\n"
    "                   closed forms stay double; --to-failure needs double)\n"
    "  --packed-hole    pack against the hole wall instead of drilling the hole into a\n"
    "                   packed tablet (the default; docs/diametral-compression.md)\n"
    "  --surface-correction  drilled hole: give the particles at the cut the stiffness of\n"
    "                   the bonds the drill took (energy-based surface correction, docs/\n"
    "                   model.md; bonds the undrilled tablet too); JSON surface_correction_*\n"
    "  --alpha A        contact half-angle in rad (default max(A0, 3 mean diameters / R),\n"
    "                   A0 = 0.025 in 2D, 0.05 in 3D)\n"
    "  --alpha-min A0   that floor A0 in rad\n"
    "  --strain E       platen displacement / R on each side (default 1e-5)\n"
    "  --tolerance T    equilibrium: residual force / F (default 1e-4)\n"
    "  --max-steps N    FIRE step budget; beyond it the run fails (default 2000000)\n"
    "  --solver S       direct (Newton on a sparse LDLT factor of the bonds' tangent,\n"
    "                   integrate/direct_static.hpp; JSON direct_*; the 2D default), cholmod\n"
    "                   (the same on CHOLMOD, solvers/cholmod.hpp), gamg (on PETSc's CG with\n"
    "                   algebraic multigrid, solvers/petsc.hpp: memory O(N)), each when built\n"
    "                   with it, or fire (FIRE relaxation, the 3D default)\n"
    "  --E_M E          material Young's modulus in Pa (default 5.1e9, lactose)\n"
    "  --nu_M nu        material Poisson ratio (default 0.24)\n"
    "  --E_mu E, --r_mu r  beam modulus (Pa) and radius ratio (default: calibrated)\n"
    "  --law L          bond law: beam (the cohesive beam, default) or bpm (the parallel bond\n"
    "                   of Potyondy and Cundall, double only, not --to-failure; docs/laws.md)\n"
    "  --E_c E, --kn_over_ks K  its modulus (Pa) and k_n / k_s (default: calibrated for E_M,\n"
    "                   nu_M on a sample of the run's packing); --bond-lambda B (default 1)\n"
    "  --seed S         packing seed (default 1)\n"
    "  --full           the reference tablet of the paper: 3D, R = 2 cm, h = 1.6 cm, mean\n"
    "                   diameter 240 um (1.38 million spheres at phi 0.64: about 12 minutes\n"
    "                   and 2 GB on 2 cores; the paper quotes 2 million)\n"
    "  --out DIR        output folder (default out/diametral_compression)\n"
    "  --json FILE      also write the summary to FILE\n"
    "  --no-plot        do not run scripts/plot_diametral.py\n"
    "  --no-vtk         do not write the VTK XML files (stress.vtp, fracture.pvd)\n"
    "  --vtk-halo       write the halo stress at every particle into them at any size (by\n"
    "                   default up to 500000 particles; above, summary.json's vtk_omitted)\n"
    "  --to-failure     then load the tablet dynamically until it breaks (docs/strength.md):\n"
    "                   F_max, sigma_t = F_max / (pi R h), the loading curve\n"
    "                   (fracture_curve.csv) and the broken beams (broken_bonds.csv)\n"
    "  --sigma_f S      beam tensile strength in Pa for --to-failure (default 2e7;\n"
    "                   illustrative, not calibrated)\n"
    "  --weibull-m M    per-beam strengths from a unit-mean Weibull law of modulus M\n"
    "                   (default 0: all beams equal)\n"
    "  --criterion C    beam failure criterion for --to-failure: beam (the beam's own\n"
    "                   N/S + |M| a/I, default) or local (the local stress across the beam,\n"
    "                   n . sigma . n, over --smoothing bond rings; docs/model.md)\n"
    "  --smoothing K    bond rings of the local criterion's stress halo (default 3)\n"
    "  --rate X         platen displacement / R per wave transit (default 2e-5)\n"
    "  --stop-after N   with --to-failure: stop once N beams broke (initiation studies)\n"
    "  --snapshots K    with --to-failure: a fracture.pvd snapshot (fracture_NNNNNN.vtp)\n"
    "                   every K points of the loading curve (2 points per wave transit;\n"
    "                   default 10), the first and the last state always; 0: none\n"
    "  --checkpoint K   with --to-failure: OUT/checkpoint.bmds every K points of the curve\n"
    "  --resume FILE    continue --to-failure from that checkpoint, with the same options:\n"
    "                   it ends bit for bit as the run never stopped (not with --contacts)\n"
    "  --packing FILE   the packed tablet and its bonds from FILE (--save-packing FILE)\n"
    "  --contacts       broken pairs that touch interact by contact (k_n of a mean beam,\n"
    "                   k_t = 0.5 k_n, friction mu = 0.5)\n"
    "  --sprung-platens push the zones through springs as a uniform traction (the closed\n"
    "                   form's load), not rigid, stuck zones (docs/diametral-compression.md,\n"
    "                   \"Sprung platens\"); with --to-failure it needs --contacts\n"
    "  --progress       progress on stderr also when it is not a terminal (a line per\n"
    "                   10 %, or per 10 s of bonding); on a terminal it is always drawn\n"
    "  --help";

/// The preset of --dim, --lambda and --full with the options that shape the packing, the
/// beams and the reading; 0, or the exit status of a refused --dim or --solver.
int parse_preset(examples::cli& cl, bd::presets::preset& p, bool full) {
  const int dim = static_cast<int>(cl.get_int("dim", full ? 3 : 2, 2, 3));
  using examples::range;
  const double R = cl.get_positive("radius", 0.02), h = cl.get_positive("height", 0.016);
  const double lambda = cl.get("lambda", 0.0, range::half_open(0, 1));
  p = dim == 2 ? bd::presets::plane_disc(lambda) : bd::presets::tablet_3d(lambda);
  if (full) p = bd::presets::reference_tablet(p);
  auto& o = p.options;
  o.R = R, o.h = h;
  o.particles = cl.get_int("particles", o.particles, 1, 100000000);
  p.reading.halo = cl.get("halo", 0.0, range::above(0));  // 0 (absent): the preset's
  p.reading.halo_height = cl.get("halo-height", p.reading.halo_height, range{0, 1, true, false});
  p.reading.fit_outer = cl.get("fit-outer", p.reading.fit_outer);
  o.alpha_min = cl.get("alpha-min", o.alpha_min);
  p.reading.fit_modes = static_cast<int>(cl.get_int("fit-modes", p.reading.fit_modes, 1, 64));
  o.alpha = cl.get("alpha", 0.0, range::open(0, 1.5));  // 0 (absent): max(alpha_min, 3 d / R)
  o.phi = cl.get("phi", 0.0, range::open(0, 1));  // 0 (absent): the preset's
  o.compress_phi = cl.get("compress-phi", cl.has("phi") ? 0.0 : o.compress_phi, range::half_open(0, 1));
  p.jam_fallback = p.jam_fallback && !cl.has("compress-phi");  // the preset's deflated packing only
  o.Z = cl.get("Z", 0.0, range::above(0));  // 0 (absent): the preset's
  o.min_bonds = static_cast<int>(cl.get_int("min-bonds", o.min_bonds));
  o.bond_reach = cl.get("bond-reach", o.bond_reach);
  o.carve_hole = !cl.has("packed-hole");
  o.surface_correction = cl.has("surface-correction");
  o.strain = cl.get("strain", o.strain, range::open(0, 0.1));
  o.tolerance = cl.get("tolerance", o.tolerance, range::open(0, 0.1));
  o.max_steps = cl.get_int("max-steps", o.max_steps, 1, 1000000000000LL);
  using solver = bd::diametral_compression_options::solver_kind;
  const std::string sv = cl.get("solver", std::string(o.solver == solver::direct ? "direct" : "fire"));
  if (sv != "direct" && sv != "fire" && sv != "cholmod" && sv != "gamg") {
    std::fprintf(stderr, "error: --solver %s: must be fire, direct, cholmod or gamg\n", sv.c_str());
    return 2;
  }
  o.solver = sv == "fire" ? solver::fire : solver::direct;
  o.factor_free = sv == "gamg";
  p.beams.E_M = cl.get_positive("E_M", p.beams.E_M), p.beams.nu_M = cl.get("nu_M", p.beams.nu_M, range::open(-1, 0.5));
  if (cl.has("E_mu")) p.beams.E_mu = cl.get_positive("E_mu", 0.0);
  if (cl.has("r_mu")) p.beams.r_mu = cl.get_positive("r_mu", 0.0);
  return 0;
}

/// The options of the run itself (outputs, sweeps, the run to failure).
void parse_run(examples::cli& cl, args& a) {
  auto& o = a.plan.p.options;
  a.halo_sweep = cl.get_list("halo-sweep");
  a.halo_height_sweep = cl.get_list("halo-height-sweep");
  a.reading = cl.get("reading", a.reading);
  o.seed = cl.get_uint64("seed", 1);
  a.out = cl.get_output_dir("out", a.out);
  a.json = cl.get_output_file("json", std::string(), true);  // its folder is made before writing
  a.plot = !cl.has("no-plot");
  a.vtk = !cl.has("no-vtk");
  a.vtk_halo = cl.has("vtk-halo");
  a.snapshots = static_cast<long>(cl.get_int("snapshots", a.snapshots, 0, 1000000000));
  a.to_failure = cl.has("to-failure");
  if (cl.has("sprung-platens")) o.platens = bd::diametral_compression_options::platen_kind::sprung;
  a.sigma_f = cl.get_positive("sigma_f", a.sigma_f);
  a.weibull_m = cl.get_nonnegative("weibull-m", a.weibull_m);
  a.rate = cl.get_positive("rate", a.rate);
  a.criterion = cl.get("criterion", a.criterion);
  a.stop_after = static_cast<long>(cl.get_int("stop-after", 0));
  a.smoothing = static_cast<int>(cl.get_int("smoothing", a.smoothing));
  a.contacts = cl.has("contacts");
  a.single = cl.has("float");
  a.checkpoint_every = static_cast<long>(cl.get_int("checkpoint", 0, 0, 1000000000));
  a.resume = cl.get("resume", std::string());
  a.law = cl.get("law", a.law);
  a.bpm.E_c = cl.get("E_c", 0.0, examples::range::above(0));
  a.bpm.kn_over_ks = cl.get("kn_over_ks", 0.0, examples::range::above(0));
  a.bpm.lambda = cl.get_positive("bond-lambda", a.bpm.lambda);
  o.packing_file = cl.get("packing", std::string());
  o.save_packing_file = cl.get_output_file("save-packing", std::string(), true);
}

/// An error naming the value and its limit; false (the run is refused).
template <class... V>
bool refuse(const char* fmt, V... v) {
  std::fprintf(stderr, fmt, v...);
  return false;
}

/// Checks everything before any work; false after printing the error.
bool valid(const examples::cli& cl, const args& a) {
  const auto& o = a.o();
  const int dim = a.plan.p.dim, modes = a.ro().fit_modes;
  const double fit_outer = a.ro().fit_outer;
  for (const double x : a.halo_sweep) {  // sweeps are checked before the relaxation, not after it
    const double base = o.lambda > 0 ? o.lambda * o.R : o.R;
    if (!(x > 0) || !(x * base < o.R))
      return refuse("error: --halo-sweep %g gives R_h = %g m; it must be > 0 and smaller than R = %g m\n", x, x * base, o.R);
  }
  if (a.reading != "fit" && a.reading != "halo") return refuse("error: --reading %s: must be fit or halo\n", a.reading.c_str());
  if (cl.has("fit-outer") && fit_outer != 0 && !(fit_outer > o.lambda && fit_outer < 1))
    return refuse("error: --fit-outer %g: r_out / R must lie in (lambda, 1) = (%g, 1), or be 0 (the library's region)\n",
                  fit_outer, o.lambda);
  if (!(o.alpha_min > 0 && o.alpha_min < 1.5))
    return refuse("error: --alpha-min %g: the half-angle floor must lie in (0, 1.5) rad\n", o.alpha_min);
  if (modes < 1 || modes > 64) return refuse("error: --fit-modes %d: must lie in [1, 64]\n", modes);
  if (o.platens == bd::diametral_compression_options::platen_kind::sprung && a.to_failure && !a.contacts)
    return refuse("error: --sprung-platens with --to-failure needs --contacts (a loaded particle that loses its "
                  "beams would otherwise be pushed through the tablet)\n");
  if (a.stop_after < 0) return refuse("error: --stop-after %ld: must be >= 0\n", a.stop_after);
  if (a.smoothing < 0 || a.smoothing > 8)
    return refuse("error: --smoothing %d: the local criterion's bond rings must lie in [0, 8]\n", a.smoothing);
  if (a.criterion != "beam" && a.criterion != "local")
    return refuse("error: --criterion %s: must be beam or local\n", a.criterion.c_str());
  if ((a.checkpoint_every > 0 || !a.resume.empty()) && !a.to_failure)
    return refuse("error: --checkpoint and --resume need --to-failure (the static solve is not resumed: it is redone)\n");
  if ((a.checkpoint_every > 0 || !a.resume.empty()) && a.contacts)
    return refuse("error: --checkpoint and --resume do not work with --contacts yet: the contacts' neighbour lists and "
                  "tangential springs are not archived (io/checkpoint.hpp)\n");
  if (!a.resume.empty() && access(a.resume.c_str(), R_OK) != 0)
    return refuse("error: --resume %s: the checkpoint cannot be read\n", a.resume.c_str());
  if (!o.packing_file.empty() && access(o.packing_file.c_str(), R_OK) != 0)
    return refuse("error: --packing %s: the packing file cannot be read\n", o.packing_file.c_str());
  if (a.single && a.to_failure) return refuse("error: --to-failure runs in double precision only; drop --float\n");
  if (a.law != "beam" && a.law != "bpm") return refuse("error: --law %s: must be beam or bpm\n", a.law.c_str());
  const bool bpm = a.law == "bpm";
  if ((a.bpm.E_c > 0) != (a.bpm.kn_over_ks > 0) || (!bpm && (a.bpm.E_c > 0 || cl.has("bond-lambda"))))
    return refuse("error: --E_c and --kn_over_ks go together (or neither), and with --bond-lambda need --law bpm\n");
  if (bpm && (a.to_failure || a.single || o.surface_correction || a.backend != "eigen" || cl.has("E_mu") || cl.has("r_mu")))
    return refuse("error: --law bpm runs the elastic test in double on --solver direct or fire: not with --to-failure, "
                  "--float, --surface-correction, --solver cholmod or gamg, --E_mu or --r_mu\n");
  for (const double y : a.halo_height_sweep)
    if (!(y > 0 && y <= 1)) return refuse("error: --halo-height-sweep %g: h_h / h must lie in (0, 1]\n", y);
  if (!a.halo_height_sweep.empty() && dim != 3)
    return refuse("error: --halo-height-sweep needs --dim 3 (got --dim %d)\n", dim);
  if (o.Z < 0) return refuse("error: --Z %g: the mean cardinal number must be > 0 (0: the default)\n", o.Z);
  if (o.min_bonds < 0) return refuse("error: --min-bonds %d: must be >= 0\n", o.min_bonds);
  if (o.min_bonds > 0 && !(o.bond_reach > 0))
    return refuse("error: --bond-reach %g: must be > 0 with --min-bonds %d\n", o.bond_reach, o.min_bonds);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  examples::cli cl(argc, argv, usage);
  args a;
  a.full = cl.has("full");
  bd::presets::preset p;
  if (const int rc = parse_preset(cl, p, a.full)) return rc;
  const std::string backend = cl.get("solver", std::string());
  a.backend = backend == "cholmod" || backend == "gamg" ? backend : "eigen";
  // beam parameters from the shipped calibration of this run's packing, else of the
  // nearest shipped packing with a note (presets::calibrate; docs/calibration.md), unless given
  try {
    a.plan = bd::presets::calibrate(p);
  } catch (const bd::error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  parse_run(cl, a);
  for (int k = 0; k < argc; ++k) a.command_line += (k ? " " : "") + std::string(argv[k]);
  job::progress_forced = cl.has("progress");
  cl.check_unknown();
  if (!valid(cl, a)) return 2;
  for (const auto& n : a.plan.notes) std::fprintf(stderr, "%s\n", n.c_str());
  try {
    if (a.law == "bpm") {
      job::calibrate_bpm(a);
      return p.dim == 2 ? job::run<job::bpm_test<2>>(a) : job::run<job::bpm_test<3>>(a);
    }
    if (p.dim == 2) return a.single ? job::run<job::beam_test<2, float>>(a) : job::run<job::beam_test<2>>(a);
    return a.single ? job::run<job::beam_test<3, float>>(a) : job::run<job::beam_test<3>>(a);
  } catch (const std::exception& e) {
    return examples::exit_status(e);
  }
}
