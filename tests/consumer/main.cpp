// Consumer of the installed package: a single stretched beam, checked against E S / L.
#include <beamdem/beamdem.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

int main() {
  using Sp = beamdem::space<3, double>;
  using law = beamdem::cohesive_beam<Sp>;
  beamdem::scene<Sp, beamdem::bond_forces<law>> s{beamdem::particles<Sp>{}, beamdem::bond_forces<law>(law(1e9, 0.5))};
  s.p.add(Sp::vector(0, 0, 0), 1e-3, 1000);
  s.p.add(Sp::vector(2e-3, 0, 0), 1e-3, 1000);
  s.get<beamdem::bond_forces<law>>().connect(s.p, {{0, 1}});
  s.p.x(0, 1) += 1e-9;
  s.compute_forces();
  const double a = 0.5e-3, k = 1e9 * std::numbers::pi * a * a / 2e-3;
  const double err = std::abs(-s.p.f(0, 1) - k * 1e-9) / (k * 1e-9);
  std::printf("consumer: axial stiffness relative error %.3g\n", err);
  return err < 1e-6 ? 0 : 1;
}
