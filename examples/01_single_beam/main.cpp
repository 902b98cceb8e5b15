// Lesson 1: one cohesive beam between two particles.
//
// A beam bond is an Euler-Bernoulli beam of radius a = r_mu (R_i + R_j) / 2 between the
// particle centres, made of a material of Young's modulus E_mu (docs/model.md). Here we
// build the smallest scene there is, two spheres and one bond, perturb one degree of
// freedom at a time and print the force or moment the bond answers with, beside the
// textbook beam stiffness. Every line should agree to many digits.
//
//   single_beam [--dim 2|3] [--E_mu Pa] [--r_mu value] [--json FILE]
#include "common/cli.hpp"

#include <beamdem/beamdem.hpp>
#include <beamdem/io/json.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

using namespace beamdem;

template <int D>
int lesson(double E_mu, double r_mu, const std::string& json) {
  // 1. A space fixes the dimension and the scalar type; everything else follows from it.
  using Sp = space<D, double>;
  using law = cohesive_beam<Sp>;
  // 2. A scene names its effects at compile time. This one only has bonds: no damping,
  //    no gravity, no contacts are compiled in.
  scene<Sp, bond_forces<law>> s{particles<Sp>{}, bond_forces<law>(law(E_mu, r_mu))};

  // 3. Two touching spheres of radius R = 1 mm on the x axis, density 1515 kg/m^3.
  const double R = 1e-3, L = 2 * R;
  typename Sp::vector xi = Sp::vector::Zero(), xj = Sp::vector::Zero();
  xj(0) = L;
  s.p.add(xi, R, 1515);
  s.p.add(xj, R, 1515);

  // 4. The bond is created in the current configuration, which becomes its rest state.
  auto& bonds = s.template get<bond_forces<law>>();
  bonds.connect(s.p, {{0, 1}});
  const auto reference = s.p;

  // 5. The closed-form beam: section of radius a, area S, inertia I, polar J = 2 I.
  const double a = r_mu * R, S = std::numbers::pi * a * a, I = std::numbers::pi * std::pow(a, 4) / 4, J = 2 * I;
  const double G = bonds.law.G_mu();
  std::printf("beam: E_mu = %g Pa, r_mu = %g, a = %g m, L = %g m, G_mu = %g Pa (nu_mu = %g)\n\n", E_mu, r_mu, a, L,
              G, bonds.law.nu_mu());
  std::printf("%-36s %14s %14s %10s\n", "load case (perturbation)", "beamdem", "closed form", "rel. err");

  io::json_object cases;
  double worst = 0;
  auto report = [&](const char* name, double got, double expected) {
    const double err = std::abs(got - expected) / std::abs(expected);
    if (!(err <= worst)) worst = err;  // not std::max: a NaN error must show, not be dropped
    std::printf("%-36s %14.8g %14.8g %10.2e\n", name, got, expected, err);
    cases.set(name, io::json_object().set("beamdem", got).set("closed_form", expected).set("relative_error", err));
  };
  const double eps = 1e-6;  // small: the stiffnesses are the linearised response
  auto reset = [&] { s.p = reference; };

  // axial stretch of end j by eps L: N = E S / L * (eps L)
  reset();
  s.p.x(0, 1) += eps * L;
  s.compute_forces();
  report("axial: N / du   [E S / L]", -s.p.f(0, 1) / (eps * L), E_mu * S / L);

  // transverse offset of j: shear 12 E I / L^3 and end moments 6 E I / L^2
  reset();
  s.p.x(1, 1) += eps * L;
  s.compute_forces();
  report("offset: V / dv  [12 E I / L^3]", -s.p.f(1, 1) / (eps * L), 12 * E_mu * I / (L * L * L));
  report("offset: M_i / dv [6 E I / L^2]", s.p.t(D == 2 ? 0 : 2, 0) / (eps * L), 6 * E_mu * I / (L * L));

  // rotation of end i: 4 E I / L on i, 2 E I / L carried over to j, shear 6 E I / L^2
  reset();
  if constexpr (D == 2)
    s.p.set_orientation(0, typename Sp::orientation(eps));
  else
    s.p.set_orientation(0, typename Sp::orientation(Eigen::AngleAxisd(eps, Eigen::Vector3d::UnitZ())));
  s.compute_forces();
  const int z = D == 2 ? 0 : 2;
  report("rotation i: M_i / dth [4 E I / L]", -s.p.t(z, 0) / eps, 4 * E_mu * I / L);
  report("rotation i: M_j / dth [2 E I / L]", -s.p.t(z, 1) / eps, 2 * E_mu * I / L);
  report("rotation i: V / dth  [6 E I / L^2]", s.p.f(1, 1) / eps, 6 * E_mu * I / (L * L));

  if constexpr (D == 3) {
    // twist of end j about the beam axis: torsion G J / L (3D only)
    reset();
    s.p.set_orientation(1, typename Sp::orientation(Eigen::AngleAxisd(eps, Eigen::Vector3d::UnitX())));
    s.compute_forces();
    report("twist j: T / dphi  [G J / L]", -s.p.t(0, 1) / eps, G * J / L);
  }

  // 6. Large rotations are exact: turn the whole stretched pair rigidly by 120 degrees and
  //    the axial force keeps its magnitude (objectivity, docs/model.md).
  reset();
  s.p.x(0, 1) += eps * L;
  s.compute_forces();
  const double N0 = s.p.f.col(1).norm();
  const double turn = 2 * std::numbers::pi / 3;
  for (int k = 0; k < 2; ++k) {
    typename Sp::vector x = s.p.x.col(k);
    if constexpr (D == 2) {
      s.p.x.col(k) = Eigen::Rotation2Dd(turn) * x;
      s.p.set_orientation(k, typename Sp::orientation(turn));
    } else {
      const Eigen::Quaterniond Q(Eigen::AngleAxisd(turn, Eigen::Vector3d(1, 2, 3).normalized()));
      s.p.x.col(k) = Q * x;
      s.p.set_orientation(k, Q);
    }
  }
  s.compute_forces();
  report("120 deg rigid turn: |N| kept", s.p.f.col(1).norm(), N0);

  std::printf("\nworst relative error %.2e\n", worst);
  if (!json.empty())
    io::json_object()
        .set("dim", D)
        .set("E_mu", E_mu)
        .set("r_mu", r_mu)
        .set("cases", cases)
        .set("worst_relative_error", worst)
        .write(json);
  return worst < 1e-6 ? 0 : 1;
}

int main(int argc, char** argv) {
  examples::cli args(argc, argv,
                     "single_beam: one cohesive beam, each load case beside the Euler-Bernoulli stiffness\n"
                     "  --dim 2|3       dimension (default 2)\n"
                     "  --E_mu Pa       beam Young's modulus, > 0 (default 2.469e9)\n"
                     "  --r_mu value    dimensionless beam radius, > 0 (default 0.5)\n"
                     "  --json FILE     write a JSON summary\n"
                     "  --version       print the library version");
  const int dim = int(args.get_int("dim", 2, 2, 3));
  const double E_mu = args.get_positive("E_mu", 2.469e9), r_mu = args.get_positive("r_mu", 0.5);
  const std::string json = args.get_output_file("json", std::string());
  args.check_unknown();
  try {
    return dim == 2 ? lesson<2>(E_mu, r_mu, json) : lesson<3>(E_mu, r_mu, json);
  } catch (const std::exception& e) {
    return examples::exit_status(e);
  }
}
