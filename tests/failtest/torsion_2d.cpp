// expect: torsion needs D == 3
// Asking a 2D beam for its torsion stiffness must not compile.
#include <beamdem/laws/cohesive_beam.hpp>

int main() {
  using Sp = beamdem::space<2, double>;
  beamdem::cohesive_beam_state<Sp> s{};
  return static_cast<int>(beamdem::cohesive_beam<Sp>::torsion_stiffness(s));
}
