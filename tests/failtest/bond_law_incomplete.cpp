// expect: BondLaw<Law>.*required expression .+L::loads\(st, d\).+ is invalid
// A bond law without loads(state, deformation) must not make a bond_forces effect: the
// compiler names the concept and the missing requirement.
#include <beamdem/effects/bond_forces.hpp>

namespace {
using Sp = beamdem::space<2, double>;
// a law written against the beam's contract, less its loads()
struct half_law : beamdem::cohesive_beam<Sp> {
  using base = beamdem::cohesive_beam<Sp>;
  using base::base;
  static void loads() = delete;
};
}  // namespace

int main() {
  beamdem::bond_forces<half_law> bf(half_law(2e9, 0.5));
  return static_cast<int>(bf.b.size());
}
