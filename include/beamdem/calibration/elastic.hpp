// beamdem/calibration/elastic.hpp: macroscopic elastic constants (E_M, nu_M) of a bonded
// packing from the beam parameters (E_mu, r_mu) by a virtual tension test, the fitted
// relations r_mu = f(nu_M), E_mu = g(r_mu) E_M of the paper (section 2.3), and their
// inverse calibrate(E_M, nu_M) -> (E_mu, r_mu) (those in calibration/table.hpp).
// docs/calibration.md shows the curves, the scatter over seeds and what accuracy costs.
// The virtual test takes any bond law on space<D, S>, S float or double
// (elastic_test_with; elastic_test for the beam, elastic_test_bpm for the parallel bond,
// docs/laws.md): the particles and the relaxation in S, the strain fit and the stresses
// in double.
//
// Virtual test (elastic_test). A box sample (make_sample: pack + exact-Z bond network) is
// stretched along one axis a by a small strain eps (1e-4: geometrically linear):
//   * the particles whose centres lie within `end_layer` mean diameters of the two faces
//     normal to a are the platens. Their coordinate along a is held at the affine value
//     X_a + eps (X_a - c_a); they move freely in the other directions and rotate freely
//     (smooth platens: the homogeneous uniaxial stress state is a solution, no end
//     confinement of the lateral contraction);
//   * every particle starts from the affine guess u = eps (X_a - c_a) e_a - 0.25 eps
//     (lateral), then relax() (FIRE) finds the equilibrium. The residual is compared with
//     the platen reaction: relax_options.force_scale = |F|, measured on the affine guess;
//   * the reaction F is the sum over a platen of the bond forces along a (they balance
//     between the two platens at equilibrium); sigma_R = F / A with A the nominal
//     cross-section of the box (3D: the product of the two lateral edges; 2D: width times
//     the thickness t, t = one mean diameter by default, the thickness of the monolayer);
//   * the interior stress sigma_I = -1/V sum_b f_a l_a (Love-Weber, f the force on j,
//     l = x_j - x_i) over the bonds whose midpoint lies in the fit region of volume V;
//   * strains come from a least-squares fit of the affine field u = c + G (X - X_c) to the
//     displacements of the interior particles (farther than `interior_margin` mean
//     diameters from every face, the core of make_sample): eps_a = G_aa, lateral strains
//     G_bb; neither the platen layers nor the loose wall layers bias them, and the noise
//     of one particle averages out over thousands;
//   * E_M = sigma_I / eps_a by default (the bulk modulus of the material, what a large
//     tablet sees); sigma_R / eps_a is reported too (E_M_reaction): it includes the loose
//     lateral skin of the small box, is 10 to 13 % lower at 5,000 to 20,000 particles and
//     converges to sigma_I as the box grows (docs/calibration.md);
//   * E_M = sigma / eps_a, nu_M = -mean_b(G_bb) / G_aa.
// 2D is plane stress: the disc monolayer is a sheet free to contract out of its plane,
// and the reported nu_M is -eps_yy / eps_xx under uniaxial in-plane stress, which is the
// plane-stress (E, nu) pair that the 2D analytic solutions (analytic/brazilian_disc.hpp)
// take. A plane-strain reading of the same sample would be nu' = nu / (1 + nu),
// E' = E (1 - nu'^2) (docs/calibration.md).
//
// Quasi-static checks reported with every test: the relaxation residual (free-particle
// force norm / |F|), the kinetic over elastic energy K / U left by the relaxation, the
// balance of the two platen reactions, and the energy balance
// U / W with U the strain energy of the bonds and W = 1/2 sum F_ext . u the work of the
// platens, which equals U exactly at equilibrium of a linear elastic body; |U / W - 1|
// small means the field is static.
//
// Masses are scaled for the relaxation only (m_i proportional to R_i, I_i = 2/5 m_i R_i^2),
// which equalises the bond frequencies of small and large particles; the equilibrium does
// not depend on the masses.
//
// Linearity: every bond stiffness is proportional to E_mu (E_c), so at eps = 1e-4 E_M / E_mu
// and nu_M depend on r_mu (and nu_mu, the beam's torsion Poisson ratio, fixed at 0.3; for
// the parallel bond on lambda and k_n / k_s) and on the packing only; the tests check
// E_M proportional to E_mu (E_c) numerically.
#pragma once

#include <beamdem/beamdem.hpp>
#include <beamdem/calibration/table.hpp>
#include <beamdem/calibration/tension_rig.hpp>
#include <beamdem/core/error.hpp>
#include <beamdem/packing/bond_network.hpp>
#include <beamdem/packing/domain.hpp>
#include <beamdem/packing/pack.hpp>
#include <beamdem/packing/sizes.hpp>
#include <beamdem/packing/stats.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace beamdem::calibration {

// ------------------------------------------------------------------------------ sample

/// A bonded box sample: particles (mean radius 1 m: elastic ratios do not depend on the
/// length scale), the bond pairs and the box.
template <int D>
struct sample {
  using Sp = space<D, double>;
  particles<Sp> p;
  std::vector<bond_pair> pairs;
  typename Sp::vector lo, hi;  ///< box corners (m)
  double mean_radius = 1;      ///< m
  double phi = 0, Z = 0;       ///< realised in the core (make_sample)
  double phi_global = 0, Z_global = 0;  ///< realised over the whole box
  std::uint64_t seed = 0;
  double seconds = 0;          ///< packing + bonding wall time (s)
  int packings = 0;            ///< packer runs needed to hit the core fraction
  packing_description packing;
};

namespace detail {

/// Particles whose centres lie farther than `margin` (m) from every face of [lo, hi].
template <int D>
std::vector<char> core_mask(const particles<space<D, double>>& p, const typename space<D, double>::vector& lo,
                            const typename space<D, double>::vector& hi, double margin) {
  std::vector<char> in(static_cast<std::size_t>(p.size()), 1);
  for (index_t i = 0; i < p.size(); ++i)
    for (int d = 0; d < D; ++d)
      if (p.x(d, i) - lo(d) < margin || hi(d) - p.x(d, i) < margin) in[i] = 0;
  return in;
}

/// Volume fraction of the core: particle volumes with centres in the core / core volume.
template <int D>
double core_phi(const particles<space<D, double>>& p, const typename space<D, double>::vector& lo,
                const typename space<D, double>::vector& hi, double margin) {
  const auto in = core_mask<D>(p, lo, hi, margin);
  double v = 0, V = 1;
  for (index_t i = 0; i < p.size(); ++i)
    if (in[i]) v += particle_volume<space<D, double>>(p.radius(i));
  for (int d = 0; d < D; ++d) V *= hi(d) - lo(d) - 2 * margin;
  return v / V;
}

}  // namespace detail

/// Packs about n particles of the description into a cube and bonds them so that the
/// description holds in the core of the sample (farther than core_margin mean diameters
/// from every face), the part that the strain fit reads:
///   * phi: the packer's global target is set (secant iterations, at most 8 packings,
///     the closest kept) so that the core fraction is pd.phi within 0.002. A small box needs a denser core
///     than its global fraction (the wall layers are loose: docs/packing.md), and a
///     5,000-particle cube cannot even be packed at a global 0.64. The reference
///     tablet (2 million particles) has a global 0.64 and a bulk about 0.647;
///   * Z: bonds are the pairs of smallest gap g_ij = |x_i - x_j| / (R_i + R_j) - 1 (the
///     rule of bond_network.hpp), as many as make the mean cardinal number of the core
///     particles pd.Z (the global Z is then lower: wall particles have fewer neighbours).
/// So a small sample and the bulk of a large tablet are the same material, and the
/// calibration converges with sample size from its interior (docs/calibration.md).
template <int D>
sample<D> make_sample(const packing_description& pd, index_t n, std::uint64_t seed, double core_margin = 2.0) {
  using Sp = space<D, double>;
  if (pd.dim != D) beamdem::detail::fail("calibration::make_sample: description dim = ", pd.dim, " but the sample has D = ", D);
  if (n < 100) beamdem::detail::fail("calibration::make_sample: n = ", n, " particles must be >= 100");
  const auto t0 = std::chrono::steady_clock::now();
  const radius_distribution<double> sizes(1.0, pd.cv);
  const double v = D == 3 ? 4.0 / 3.0 * std::numbers::pi * sizes.moment(3) : std::numbers::pi * sizes.moment(2);
  // first guess of the global fraction: the loose wall layers (about half a diameter at
  // about half the bulk density) spread over the body; the body holds n particles at it
  const double side0 = std::pow(double(n) * v / pd.phi, 1.0 / D);
  const double g0 = pd.phi * (1 - double(D) * 0.5 * 2.0 / side0);
  const double side = std::pow(double(n) * v / g0, 1.0 / D);
  const double margin = core_margin * 2.0;  // mean radius 1
  if (side < 4 * margin + 4) beamdem::detail::fail("calibration::make_sample: n = ", n, " particles make a cube too small for a core");
  sample<D> s;
  s.lo = Sp::vector::Zero();
  s.hi = Sp::vector::Constant(side);
  const box<Sp> body(s.lo, s.hi);
  pack_options<double> po;
  po.seed = seed;
  // the core fraction of a small cube scatters by a few 1e-3 between packings (its core
  // holds only about a thousand particles), so a secant step can chase noise: keep the
  // packing closest to the target, and try up to max_packings
  constexpr int max_packings = 8;
  double g_prev = 0, c_prev = 0, best = 1;
  particles<Sp> best_p;
  double g = pd.phi * (1 - double(D) * 0.5 * 2.0 / side);
  if (pd.compress_phi > 0 && !(pd.compress_phi > pd.phi && pd.compress_phi < 1))
    beamdem::detail::fail("calibration::make_sample: compress_phi = ", pd.compress_phi, " must lie in (phi = ", pd.phi, ", 1)");
  for (int it = 0;; ++it) {
    po.target_phi = g;
    // the deflated packing: the same compression ratio compress_phi / phi as the body's
    po.compress_phi = pd.compress_phi > 0 ? g * pd.compress_phi / pd.phi : 0.0;
    auto p = pack(body, sizes, po);
    const double c = detail::core_phi<D>(p, s.lo, s.hi, margin);
    if (std::abs(c - pd.phi) < std::abs(best - pd.phi)) best = c, best_p = std::move(p);
    s.packings = it + 1;
    if (std::abs(best - pd.phi) <= 0.002 || it + 1 == max_packings) {
      if (std::abs(best - pd.phi) > 0.002)
        beamdem::detail::fail("calibration::make_sample: core fraction ", best, " after ", max_packings,
                              " packings, target ", pd.phi, " +- 0.002 (n = ", n, " particles; a larger sample packs more evenly)");
      s.phi = best;
      s.p = std::move(best_p);
      break;
    }
    const double slope = it == 0 ? 1.0 : (c - c_prev) / (g - g_prev);
    g_prev = g, c_prev = c;
    g = g + (pd.phi - c) / (slope > 0.3 && slope < 3 ? slope : 1.0);
  }
  // bonds: candidates from bond_network at a generous Z, kept in increasing gap order
  bond_network_options<double> bo;
  bo.target_Z = pd.Z + 3;
  bo.min_bonds = pd.min_bonds;
  const auto net = bond_network(s.p, body, bo);
  const auto in = detail::core_mask<D>(s.p, s.lo, s.hi, margin);
  index_t n_core = 0;
  for (char c : in) n_core += c;
  struct cand {
    double g;
    bond_pair b;
  };
  std::vector<cand> cs;
  cs.reserve(net.pairs.size());
  for (const auto& b : net.pairs)
    cs.push_back({(s.p.x.col(b[1]) - s.p.x.col(b[0])).norm() / (s.p.radius(b[0]) + s.p.radius(b[1])) - 1, b});
  std::sort(cs.begin(), cs.end(), [](const cand& x, const cand& y) { return x.g != y.g ? x.g < y.g : x.b < y.b; });
  double ends_in_core = 0;
  const double need = pd.Z * double(n_core);
  s.pairs.clear();
  std::vector<char> taken(cs.size(), 0);
  if (pd.min_bonds > 0) {  // the densification of bond_network: pairs with an under-bonded end first
    std::vector<int> deg(static_cast<std::size_t>(s.p.size()), 0);
    for (std::size_t k = 0; k < cs.size(); ++k) {
      const auto [a, b] = cs[k].b;
      if (cs[k].g <= bo.reach && (deg[a] < pd.min_bonds || deg[b] < pd.min_bonds)) {
        ++deg[a], ++deg[b];
        taken[k] = 1;
        ends_in_core += in[a] + in[b];
        s.pairs.push_back(cs[k].b);
      }
    }
  }
  for (std::size_t k = 0; k < cs.size() && ends_in_core < need; ++k) {
    if (taken[k]) continue;
    ends_in_core += in[cs[k].b[0]] + in[cs[k].b[1]];
    s.pairs.push_back(cs[k].b);
  }
  if (ends_in_core < need) beamdem::detail::fail("calibration::make_sample: core Z = ", pd.Z, " not reached");
  std::sort(s.pairs.begin(), s.pairs.end());
  s.Z = ends_in_core / double(n_core);
  s.Z_global = 2.0 * double(s.pairs.size()) / double(s.p.size());
  s.phi_global = volume_fraction(s.p, body);
  s.seed = seed;
  s.packing = pd;
  s.mean_radius = size_statistics(s.p).mean;
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

// ------------------------------------------------------------------------- the test

struct elastic_options {
  int axis = 0;                    ///< tension along x (0), y (1) or z (2)
  double strain = 1e-4;            ///< imposed nominal strain (> 0 tension, < 0 compression)
  double end_layer = 1.0;          ///< platen thickness, mean diameters
  double interior_margin = 2.0;    ///< fit region: farther than this many mean diameters from every face (the core of make_sample)
  double tolerance = 1e-5;         ///< relax residual / |F| (1e-5: E_M, nu_M converged to ~1e-4)
  double nu_mu = 0.3;              ///< beam Poisson ratio (torsion only)
  double thickness_2d = 0;         ///< 2D stress thickness (m); 0: one mean diameter
  bool stress_from_reaction = false; ///< E_M from F / A instead of the interior Love-Weber stress (docs/calibration.md)
  std::int64_t max_steps = 400000;
};

struct elastic_result {
  double E_M = 0, nu_M = 0;      ///< Pa, 1
  double E_ratio = 0;            ///< E_M / E_mu
  double stress = 0;             ///< sigma = F / A (Pa)
  double stress_interior = 0;    ///< sigma_aa = -1/V sum f_a l_a over bonds with midpoint in the fit region (Pa)
  double E_M_reaction = 0;       ///< F / A / eps_a
  double E_M_interior = 0;       ///< stress_interior / eps_a
  double strain_axial = 0;       ///< fitted G_aa
  double strain_nominal = 0;     ///< imposed
  double strain_lateral[2] = {0, 0};
  double nu_lateral[2] = {0, 0}; ///< -G_bb / G_aa for each lateral axis (2D: one)
  double reaction = 0;           ///< |F| (N), mean of the two platens
  double reaction_balance = 0;   ///< |F_lo + F_hi| / |F|
  double residual = 0;           ///< final relax residual / |F|
  double energy_balance = 0;     ///< U / W - 1
  double kinetic_ratio = 0;      ///< K / U at convergence, before relax() zeroes the velocities (relaxation masses)
  std::int64_t steps = 0;
  index_t interior = 0;            ///< particles in the fit
  index_t platen = 0;              ///< particles in the two platens
  double seconds = 0;
  bool converged = false;
};

namespace detail {

inline void check_options(const elastic_options& o, int D) {
  if (o.axis < 0 || o.axis >= D) beamdem::detail::fail("calibration: axis = ", o.axis, " must lie in [0, ", D, ")");
  if (!(std::abs(o.strain) > 0 && std::abs(o.strain) <= 1e-2))
    beamdem::detail::fail("calibration: strain = ", o.strain, " must be nonzero with |strain| <= 0.01 (linear elasticity)");
  require_positive("calibration: end_layer (mean diameters)", o.end_layer);
  if (!(o.interior_margin >= 0)) beamdem::detail::fail("calibration: interior_margin = ", o.interior_margin, " must be >= 0");
  require_positive("calibration: tolerance", o.tolerance);
}

}  // namespace detail

/// Quasi-static uniaxial test of the sample bonded by any bond law (laws/bond_law.hpp) on
/// space<D, S>, S float or double: the sample's particles in S, the strain fit and the
/// stresses in double; see the file comment. E_ratio is left 0 (the law's modulus is the
/// caller's: elastic_test, elastic_test_bpm fill it).
template <BondLaw Law, int D>
elastic_result elastic_test_with(const sample<D>& smp, const Law& law_, const elastic_options& o = {}) {
  using Sp = typename Law::space_type;
  static_assert(Sp::dim == D, "beamdem::calibration::elastic_test_with: the law's dimension must be the sample's");
  using S = typename Sp::scalar;
  using vector = Eigen::Matrix<double, D, 1>;
  using law = Law;
  using platens = detail::smooth_platens<Sp>;
  using sc = scene<Sp, bond_forces<law>, platens>;
  detail::check_options(o, D);
  const auto t0 = std::chrono::steady_clock::now();
  const int a = o.axis;
  const index_t n = smp.p.size();
  const double Rm = smp.mean_radius;
  const vector c = (smp.lo + smp.hi) / 2;
  const vector edge = smp.hi - smp.lo;

  sc s{detail::particles_in<Sp>(smp), bond_forces<law>(law_), platens{}};
  auto& bf = s.template get<bond_forces<law>>();
  bf.connect(s.p, smp.pairs);
  auto& pl = s.template get<platens>();
  detail::set_up_tension(s.p, pl, smp, a, o.end_layer);
  // affine start: eps along a, -0.25 eps laterally
  const double eps = o.strain;
  for (index_t i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) {
      const double X = smp.p.x(d, i) - c(d);
      if constexpr (std::is_same_v<S, double>) s.p.x(d, i) = smp.p.x(d, i) + (d == a ? eps : -0.25 * eps) * X;
    }
  if constexpr (!std::is_same_v<S, double>)
    for (index_t i = 0; i < n; ++i) {
      vector x = smp.p.x.col(i);
      for (int d = 0; d < D; ++d) x(d) += (d == a ? eps : -0.25 * eps) * (smp.p.x(d, i) - c(d));
      detail::set_position(s.p, i, x);
    }
  s.prepare();
  s.compute_forces();
  const double F0 = 0.5 * (std::abs(pl.F_lo) + std::abs(pl.F_hi));
  relax_options<S> ro;
  ro.force_scale = S(F0 > 0 ? F0 : 0.0);  // 0 (no platen load on the affine guess): relative to the start's residual
  ro.tolerance = S(o.tolerance);
  ro.max_steps = o.max_steps;
  ro.throw_if_not_converged = false;
  const auto rr = relax(s, ro);
  s.compute_forces();

  elastic_result r;
  r.steps = rr.steps;
  r.converged = rr.converged;
  r.strain_nominal = eps;
  const double F = 0.5 * (pl.F_lo - pl.F_hi);  // > 0 in tension: bonds pull the hi platen back (-) and lo forward (+)
  r.reaction = std::abs(F);
  r.reaction_balance = std::abs(pl.F_lo + pl.F_hi) / r.reaction;
  r.residual = double(residual_force(s)) / r.reaction;
  r.platen = index_t(pl.lo.size() + pl.hi.size());
  // the bonds pull the hi platen towards -a in tension: the applied (external) force is -f
  double W = 0;
  for (std::size_t k = 0; k < pl.lo.size(); ++k)
    W -= 0.5 * pl.f_lo[k] * (detail::position(s.p, pl.lo[k])(a) - smp.p.x(a, pl.lo[k]));
  for (std::size_t k = 0; k < pl.hi.size(); ++k)
    W -= 0.5 * pl.f_hi[k] * (detail::position(s.p, pl.hi[k])(a) - smp.p.x(a, pl.hi[k]));
  const double U = double(bf.energy(s));
  r.energy_balance = U / W - 1;
  r.kinetic_ratio = double(rr.kinetic) / U;

  // least-squares affine fit of the interior displacements
  Eigen::Matrix<double, D + 1, D + 1> AtA = Eigen::Matrix<double, D + 1, D + 1>::Zero();
  Eigen::Matrix<double, D + 1, D> AtU = Eigen::Matrix<double, D + 1, D>::Zero();
  for (index_t i = 0; i < n; ++i) {
    bool inside = true;
    for (int d = 0; d < D; ++d) {
      const double m = o.interior_margin * 2 * Rm;
      inside = inside && smp.p.x(d, i) - smp.lo(d) >= m && smp.hi(d) - smp.p.x(d, i) >= m;
    }
    if (!inside) continue;
    Eigen::Matrix<double, D + 1, 1> row;
    row(0) = 1;
    for (int d = 0; d < D; ++d) row(d + 1) = (smp.p.x(d, i) - c(d)) / edge(d);  // scaled: well conditioned
    const vector u = detail::position(s.p, i) - smp.p.x.col(i);
    AtA += row * row.transpose();
    AtU += row * u.transpose();
    ++r.interior;
  }
  if (r.interior < 4 * (D + 1))
    beamdem::detail::fail("calibration: only ", r.interior, " interior particles for the strain fit; use a larger sample or a smaller interior_margin");
  const Eigen::Matrix<double, D + 1, D> coef = AtA.ldlt().solve(AtU);  // coef(1 + d, k) = du_k / dX_d * edge(d)
  auto grad = [&](int k, int d) { return coef(1 + d, k) / edge(d); };
  r.strain_axial = grad(a, a);
  double lat = 0;
  int nl = 0;
  for (int b = 0; b < D; ++b) {
    if (b == a) continue;
    r.strain_lateral[nl] = grad(b, b);
    r.nu_lateral[nl] = -grad(b, b) / r.strain_axial;
    lat += grad(b, b);
    ++nl;
  }
  r.nu_M = -(lat / nl) / r.strain_axial;
  double A = 1;
  for (int b = 0; b < D; ++b)
    if (b != a) A *= edge(b);
  if constexpr (D == 2) A *= o.thickness_2d > 0 ? o.thickness_2d : 2 * Rm;
  r.stress = F / A;
  r.E_M_reaction = r.stress / r.strain_axial;
  {
    // Love-Weber stress of the fit region: bonds whose midpoint lies in it
    double sum = 0, V = 1;
    for (int d = 0; d < D; ++d) V *= edge(d) - 4 * o.interior_margin * Rm;
    if constexpr (D == 2) V *= o.thickness_2d > 0 ? o.thickness_2d : 2 * Rm;
    for (index_t k = 0; k < bf.b.size(); ++k) {
      const auto [i, j] = bf.b.ends[k];
      const vector mid = (detail::position(s.p, i) + detail::position(s.p, j)) / 2;
      bool inside = true;
      for (int d = 0; d < D; ++d) {
        const double m = o.interior_margin * 2 * Rm;
        inside = inside && mid(d) - smp.lo(d) >= m && smp.hi(d) - mid(d) >= m;
      }
      if (inside) sum -= double(bf.b.load[k].f(a)) * double(s.p.chord(i, j)(a));
    }
    r.stress_interior = sum / V;
    r.E_M_interior = r.stress_interior / r.strain_axial;
  }
  r.E_M = o.stress_from_reaction ? r.E_M_reaction : r.E_M_interior;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

/// The test with beams (E_mu, r_mu, o.nu_mu) in S (double by default).
template <int D, class S = double>
elastic_result elastic_test(const sample<D>& smp, double E_mu, double r_mu, const elastic_options& o = {}) {
  elastic_result r = elastic_test_with(smp, cohesive_beam<space<D, S>>(S(E_mu), S(r_mu), S(o.nu_mu)), o);
  r.E_ratio = r.E_M / E_mu;
  return r;
}

/// The test with parallel bonds (E_c, lambda, kn_over_ks) in S (double by default);
/// E_ratio = E_M / E_c.
template <int D, class S = double>
elastic_result elastic_test_bpm(const sample<D>& smp, double E_c, double lambda, double kn_over_ks,
                                const elastic_options& o = {}) {
  elastic_result r = elastic_test_with(smp, parallel_bond<space<D, S>>(S(E_c), S(lambda), S(kn_over_ks)), o);
  r.E_ratio = r.E_M / E_c;
  return r;
}

}  // namespace beamdem::calibration
