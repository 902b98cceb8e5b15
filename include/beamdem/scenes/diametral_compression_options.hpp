// beamdem/scenes/diametral_compression_options.hpp: the parameters of the diametral
// compression test (scenes/diametral_compression.hpp), the state it returns and its
// progress report; scenes/presets.hpp fills them with the main job's defaults.
#pragma once

#include <beamdem/core/error.hpp>
#include <beamdem/integrate/direct_static_options.hpp>
#include <beamdem/packing/bond_network.hpp>
#include <beamdem/packing/pack_options.hpp>
#include <beamdem/packing/sizes.hpp>

#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <string>

namespace beamdem {

/// Parameters of the test. Defaults: the reference tablet of the paper (section 3.1), with
/// the paper's E_mu, r_mu; the main job (examples/05_diametral_compression) replaces them
/// by calibrate(E_M, nu_M) from calibration/.
struct diametral_compression_options {
  double R = 0.02;           ///< tablet radius (m)
  double h = 0.016;          ///< tablet height (m); 2D: thickness for normalisation only
  double lambda = 0;         ///< hole ratio a / R in [0, 1)
  long particles = 0;        ///< > 0: about this many particles (sets the mean diameter)
  double mean_diameter = 240e-6;  ///< m, used when particles == 0
  double cv = 0.3;           ///< coefficient of variation of the radii
  double phi = 0;            ///< target solid fraction; 0: default_target_phi<D>
  double compress_phi = 0;   ///< > phi: pack to this fraction, then deflate (pack_options)
  double Z = 0;              ///< target cardinal number; 0: default_target_Z<D>
  int min_bonds = default_min_bonds;  ///< bonds every particle takes first (bond_network_options)
  double bond_reach = bond_network_options<double>{}.reach;  ///< largest gap g of a bond taken for min_bonds
  double density = 1515;     ///< kg/m^3
  double E_mu = 2.469e9;     ///< beam Young's modulus (Pa)
  double r_mu = 0.5;         ///< dimensionless beam radius
  double nu_mu = 0.3;        ///< beam Poisson ratio (torsion only)
  double alpha = 0;          ///< contact half-angle (rad); 0: max(alpha_min, 3 mean diameters / R)
  double alpha_min = 0.05;   ///< the default half-angle's floor (rad), used when alpha = 0
  double strain = 1e-5;      ///< platen displacement / R (each side)
  double tolerance = 1e-6;   ///< relative residual ||f_free|| / F at equilibrium
  double balance_tolerance = 0.01;  ///< |F_1 + F_2| / F allowed
  long max_steps = 2000000;  ///< FIRE step budget
  long stall_steps = 20000;  ///< FIRE: stop when the best residual falls by < 1 % in this many steps (0: never)
  /// Bytes the run may use; 0: the machine's physical memory. A run whose estimate
  /// (memory_estimate) exceeds it is refused before packing.
  double memory_limit = 0;
  bool affine_guess = true;  ///< start from u_x = -delta x / R
  /// The contact zones: rigid and stuck (prescribed particles, moved by strain * R), or
  /// sprung: free particles pulled by a platen moved by 2 strain * R through a spring of
  /// platen_stiffness x (zone particles) x (mean beam axial stiffness) on the zone's
  /// weighted mean position, its force spread as a uniform traction.
  enum class platen_kind { rigid, sprung } platens = platen_kind::rigid;
  double platen_stiffness = 1;  ///< sprung platens: spring stiffness in the units above
  /// With a hole: true packs the whole tablet and removes the particles whose centres lie
  /// in the hole (a drilled hole, packing/carve.hpp); false packs against the hole wall,
  /// whose ordered, softer wall layer lowers K0, K1 (docs/diametral-compression.md).
  bool carve_hole = true;
  /// With a drilled hole: give the particles at the cut the stiffness of the bonds the
  /// drill took (packing/surface_correction.hpp; bonds the uncut tablet too). No effect
  /// without a hole; refused with a packed hole (carve_hole = false), where nothing was cut.
  bool surface_correction = false;
  /// Quasi-static path: fire relaxes (integrate/relax.hpp; memory O(N)); direct runs
  /// Newton iterations on a sparse LDLT factor of the bonds' tangent
  /// (integrate/direct_static.hpp; much faster in 2D, memory grows with the factor's fill).
  enum class solver_kind { fire, direct } solver = solver_kind::fire;
  /// The direct path's backend holds no factor (an iterative one: solvers/petsc.hpp): the
  /// memory estimate counts the tangent and the multigrid hierarchy, O(N), not a factor.
  bool factor_free = false;
  std::uint64_t seed = 1;
  /// Reuse a packing (io/packing_file.hpp): the particles that packing would give, read
  /// from this file instead of packed (for a drilled hole, the whole tablet before
  /// drilling), with their bonds when the file has them (a drilled tablet's are bonded
  /// again after drilling, as when packed). Each particle must lie inside the body and
  /// the mean radius within 5 % of the one `particles` sets; the run then matches the run
  /// that saved the file bit for bit. Empty: pack.
  std::string packing_file;
  /// Save the packing (and the bonds of the particles it bonds) to this file, for
  /// packing_file; empty: none.
  std::string save_packing_file;
  /// Progress of the packing (pack_options::progress: stage, phi against its goal, an
  /// estimated fraction) and of the direct path's phases (direct_static_options::progress:
  /// assembly, analysis, factorisation, each Newton pass's solve). Empty: none, at no cost.
  std::function<void(const beamdem::pack_progress&)> pack_progress;
  std::function<void(const beamdem::static_progress&)> solve_progress;
};

/// The state of the solved test.
struct diametral_compression_result {
  double F = 0;            ///< diametral load (N): mean of the two reactions along x
  double F_left = 0;       ///< x reaction on the group at x = -R (N, < 0 in compression)
  double F_right = 0;      ///< x reaction on the group at x = +R (N, > 0)
  double balance = 0;      ///< |F_left + F_right| / F
  double residual = 0;     ///< ||f_free|| / F at the end of the relaxation
  double elastic_energy = 0;  ///< J
  double work = 0;         ///< F * 2 delta / 2: work of the platens (J), = energy in the linear range
  long steps = 0;          ///< FIRE steps, or Newton iterations of the direct solver
  double seconds = 0;      ///< relaxation wall time (s)
};

/// Progress report of the relaxation: steps so far, current relative residual, estimated
/// fraction done (log residual between start and tolerance) and seconds elapsed.
struct relax_progress {
  long steps;
  double residual;
  double fraction;
  double seconds;
};


/// Mean particle radius of a D-dimensional test (m): from the particle count, N times the
/// mean particle volume = phi V, else half the mean diameter.
template <int D>
double diametral_mean_radius(const diametral_compression_options& o) {
  if (o.particles <= 0) {
    require_positive("diametral_compression: mean particle diameter (m)", o.mean_diameter);
    return o.mean_diameter / 2;
  }
  const radius_distribution<double> unit(1.0, o.cv);
  const double phi = o.phi > 0 ? o.phi : default_target_phi<D>;
  const double area = std::numbers::pi * o.R * o.R * (1 - o.lambda * o.lambda);
  if constexpr (D == 2)
    return std::sqrt(phi * area / (double(o.particles) * std::numbers::pi * unit.moment(2)));
  else
    return std::cbrt(phi * area * o.h / (double(o.particles) * 4.0 / 3.0 * std::numbers::pi * unit.moment(3)));
}

/// The particle count of the body at mean radius mean_r (the inverse of diametral_mean_radius).
template <int D>
double diametral_particle_count(const diametral_compression_options& o, double mean_r) {
  if (o.particles > 0) return double(o.particles);
  const radius_distribution<double> unit(1.0, o.cv);
  const double phi = o.phi > 0 ? o.phi : default_target_phi<D>;
  const double area = std::numbers::pi * o.R * o.R * (1 - o.lambda * o.lambda);
  if constexpr (D == 2)
    return phi * area / (std::numbers::pi * mean_r * mean_r * unit.moment(2));
  else
    return phi * area * o.h / (4.0 / 3.0 * std::numbers::pi * std::pow(mean_r, 3) * unit.moment(3));
}

}  // namespace beamdem
