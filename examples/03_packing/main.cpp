// examples/03_packing: pack a tablet (3D) or a disc (2D), optionally with a central hole,
// bond it to a target cardinal number, print the statistics and write files.
//
//   packing --dim 2 --particles 20000 --lambda 0.2 --out out2d --json out2d/stats.json
//   packing --dim 3 --radius 0.02 --height 0.016          (the reference tablet)
//
// Files in --out: packing.vtk (ParaView: particles with radius, Z; bonds as lines),
// packing.bmdp (binary packing, io/packing_file.hpp), packing.txt (text export, read by
// scripts/plot_packing.py).
#include "common/cli.hpp"

#include <beamdem/io/packing_file.hpp>
#include <beamdem/io/vtk.hpp>
#include <beamdem/packing/bond_network.hpp>
#include <beamdem/packing/pack.hpp>
#include <beamdem/packing/stats.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace {

struct args {
  int dim = 3;
  long particles = 0;  // 0: 20000 (2D), 100000 (3D)
  double lambda = 0, cv = 0.3, phi = 0, Z = 0, mean_diameter = 240e-6;
  double radius = 0, height = 0;  // body size (m); 0: from --particles
  double thickness = 0;           // 3D height in mean diameters; 0: h = 0.8 R (R = 2 cm, h = 1.6 cm)
  unsigned long long seed = 1;
  int min_bonds = beamdem::default_min_bonds;  // densification: bonds every particle takes first (0: by gap only)
  std::string out = "packing_out", json;
  bool verbose = false;
};

const char* usage =
    "usage: packing [options]\n"
    "  --dim 2|3          2D disc or 3D tablet (default 2)\n"
    "  --particles N      about N particles, in [1, 1e8]; sets the body size (default 20000 in 2D, 100000 in 3D)\n"
    "  --radius R         body radius in m, > 0 (overrides --particles)\n"
    "  --height h         3D tablet height in m, > 0 (default 0.8 R)\n"
    "  --thickness t      3D tablet height in mean diameters, > 0 (with --particles)\n"
    "  --lambda L         central hole radius / body radius, in [0, 1) (default 0)\n"
    "  --cv C             coefficient of variation of the radii, in [0, 1] (default 0.3)\n"
    "  --diameter d       mean particle diameter in m, > 0 (default 240e-6)\n"
    "  --phi F            target volume (area) fraction, in (0, 1) (default 0.64 in 3D, 0.82 in 2D)\n"
    "  --Z Z              target mean cardinal number, > 0 (default 7.5 in 3D, 5.0 in 2D)\n"
    "  --seed S           random seed, in [0, 2^64 - 1] (default 1)\n"
    "  --min-bonds K      every particle first takes its K nearest candidates, in [0, 64] (default 3; 0: bonds by gap only)\n"
    "  --out DIR          output folder (default packing_out)\n"
    "  --json FILE        write the statistics as JSON\n"
    "  --verbose          one line per packing stage\n"
    "  --version          print the library version\n"
    "  --help";

// Every value is checked here, before any packing: a bad one exits with status 2.
args parse(int argc, char** argv) {
  const examples::cli c(argc, argv, usage);
  args a;
  a.dim = int(c.get_int("dim", 2, 2, 3));
  // the 0 defaults are sentinels ("from the other options"): a typed 0 is refused
  a.particles = long(c.get_int("particles", 0, 1, 100000000));
  a.radius = c.get_positive("radius", 0);
  a.height = c.get_positive("height", 0);
  a.thickness = c.get_positive("thickness", 0);
  a.lambda = c.get("lambda", 0.0, examples::range::half_open(0, 1));
  a.cv = c.get("cv", a.cv, 0, 1);
  a.mean_diameter = c.get_positive("diameter", a.mean_diameter);
  a.phi = c.get("phi", 0.0, examples::range::open(0, 1));
  a.Z = c.get_positive("Z", 0);
  a.seed = c.get_uint64("seed", a.seed);
  a.min_bonds = int(c.get_int("min-bonds", a.min_bonds, 0, 64));
  a.out = c.get_output_dir("out", a.out);
  a.json = c.get_output_file("json", a.json, true);  // its folder is created with --out's
  a.verbose = c.flag("verbose");
  c.check_unknown();
  if (a.height > 0 && a.dim == 2) c.fail("option --height is for the 3D tablet (--dim 3)");
  if (a.thickness > 0 && (a.dim == 2 || a.radius > 0))
    c.fail("option --thickness sets the 3D height with --particles (--dim 3, no --radius); use --height with --radius");
  if (a.particles == 0) a.particles = a.dim == 2 ? 20000 : 100000;
  return a;
}

template <int D, class Domain>
int run(const args& a, const Domain& body, double t0) {
  using Sp = beamdem::space<D, double>;
  namespace bd = beamdem;
  const bd::radius_distribution<double> sizes(a.mean_diameter / 2, a.cv);
  bd::pack_options<double> po;
  po.target_phi = a.phi;
  po.seed = a.seed;
  po.verbose = a.verbose;
  bd::pack_report<double> rep;
  const bd::particles<Sp> p = bd::pack(body, sizes, po, &rep);
  const auto t1 = std::chrono::steady_clock::now();
  bd::bond_network_options<double> bo;
  bo.target_Z = a.Z;
  bo.min_bonds = a.min_bonds;
  const auto net = bd::bond_network(p, body, bo);
  const double bond_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count() - t0;

  const auto sz = bd::size_statistics(p);
  const auto ov = bd::overlap_statistics(p);
  const auto fab = bd::fabric(p, net.pairs);
  const double phi = bd::volume_fraction(p, body);
  const auto prof = bd::wall_profile(p, body, 0.25 * a.mean_diameter, 12);
  bool inside = true;
  for (bd::index_t i = 0; i < p.size(); ++i) inside = inside && body.contains(p.x.col(i), p.radius(i));
  int threads = 1;
#ifdef _OPENMP
  threads = omp_get_max_threads();
#endif

  std::printf("packing %dD: %d particles, %zu bonds, body volume %.6g m^%d, %d threads\n", D, p.size(),
              net.pairs.size(), double(body.volume()), D, threads);
  std::printf("  phi            %.5f (target %.5f)\n", phi, a.phi > 0 ? a.phi : bd::default_target_phi<D>);
  std::printf("  Z              %.4f (target %.4f), gap g = %.4f (bond if |xi - xj| <= (Ri + Rj)(1 + g))\n", double(net.Z),
              a.Z > 0 ? a.Z : bd::default_target_Z<D>, double(net.gap));
  std::printf("  below 3 bonds  %.4f %%\n", 100 * double(net.fraction_below_3));
  std::printf("  radii          mean %.5g m, cv %.4f (target %.4f), min %.4g, max %.4g\n", sz.mean, sz.cv, a.cv, sz.min, sz.max);
  std::printf("  overlaps       mean %.3g, max %.3g mean diameters over %d contacts\n", ov.mean, ov.max, ov.contacts);
  std::printf("  fabric         anisotropy %.4f\n", fab.anisotropy);
  std::printf("  inside body    %s\n", inside ? "all particles" : "NO");
  std::printf("  Z histogram   ");
  for (std::size_t k = 0; k < net.histogram.size(); ++k) std::printf(" %zu:%d", k, net.histogram[k]);
  std::printf("\n  phi vs wall distance (mean diameters):");
  for (std::size_t k = 0; k < prof.phi.size(); ++k) std::printf(" %.3g:%.3f", prof.distance[k] / a.mean_diameter, prof.phi[k]);
  std::printf("\n  time           pack %.2f s (%ld iterations, %d stages), bonds %.2f s, total %.2f s\n", rep.seconds,
              rep.iterations, rep.stages, bond_seconds, wall);

  std::filesystem::create_directories(a.out);
  bd::write_vtk(a.out + "/packing.vtk", p, net.pairs);
  bd::save_packing(a.out + "/packing.bmdp", p, net.pairs);
  if (p.size() <= 200000) bd::write_packing_text(a.out + "/packing.txt", p, net.pairs);
  std::printf("  wrote          %s/packing.vtk, packing.bmdp%s\n", a.out.c_str(), p.size() <= 200000 ? ", packing.txt" : "");

  if (!a.json.empty()) {
    if (const auto dir = std::filesystem::path(a.json).parent_path(); !dir.empty()) std::filesystem::create_directories(dir);
    std::ofstream j(a.json);
    j.precision(10);
    j << "{\n  \"dim\": " << D << ",\n  \"particles\": " << p.size() << ",\n  \"bonds\": " << net.pairs.size()
      << ",\n  \"phi\": " << phi << ",\n  \"Z\": " << double(net.Z) << ",\n  \"cv\": " << sz.cv
      << ",\n  \"fraction_below_3\": " << double(net.fraction_below_3) << ",\n  \"max_overlap\": " << ov.max
      << ",\n  \"mean_overlap\": " << ov.mean << ",\n  \"anisotropy\": " << fab.anisotropy << ",\n  \"gap\": " << double(net.gap)
      << ",\n  \"lambda\": " << a.lambda << ",\n  \"seed\": " << a.seed << ",\n  \"mean_radius\": " << sz.mean
      << ",\n  \"body_radius\": " << body.radius() << ",\n  \"hole_radius\": " << body.hole_radius()
      << ",\n  \"all_inside\": " << (inside ? "true" : "false") << ",\n  \"threads\": " << threads
      << ",\n  \"pack_seconds\": " << rep.seconds << ",\n  \"pack_iterations\": " << rep.iterations
      << ",\n  \"bond_seconds\": " << bond_seconds << ",\n  \"wall_seconds\": " << wall << ",\n  \"Z_histogram\": [";
    for (std::size_t k = 0; k < net.histogram.size(); ++k) j << (k ? ", " : "") << net.histogram[k];
    j << "],\n  \"wall_profile\": [";
    for (std::size_t k = 0; k < prof.phi.size(); ++k)
      j << (k ? ", " : "") << "[" << prof.distance[k] / a.mean_diameter << ", " << prof.phi[k] << "]";
    j << "]\n}\n";
    if (!j) throw beamdem::error("packing: cannot write " + a.json);
  }
  return inside ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const double t0 = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  const args a = parse(argc, argv);  // exits with status 2 on a bad option
  try {
    const beamdem::radius_distribution<double> sizes(a.mean_diameter / 2, a.cv);
    const double phi = a.phi > 0 ? a.phi : (a.dim == 3 ? 0.64 : 0.82);
    const double hole = 1 - a.lambda * a.lambda;
    if (a.dim == 2) {
      // area pi R^2 (1 - lambda^2) holds N discs of mean area pi E[r^2] at fraction phi
      const double R = a.radius > 0 ? a.radius : std::sqrt(double(a.particles) * sizes.moment(2) / phi / hole);
      return run<2>(a, beamdem::disc<double>(R, a.lambda), t0);
    }
    const double v = 4.0 / 3.0 * std::numbers::pi * sizes.moment(3);
    double R = a.radius, h = a.height;
    if (R <= 0) {
      const double V = double(a.particles) * v / phi;
      if (a.thickness > 0) {
        h = a.thickness * a.mean_diameter;
        R = std::sqrt(V / (std::numbers::pi * h * hole));
      } else {
        R = std::cbrt(V / (std::numbers::pi * 0.8 * hole));
      }
    }
    if (h <= 0) h = 0.8 * R;
    return run<3>(a, beamdem::cylinder<beamdem::space<3, double>>(R, h, a.lambda), t0);
  } catch (const std::exception& e) {
    return examples::exit_status(e);
  }
}
