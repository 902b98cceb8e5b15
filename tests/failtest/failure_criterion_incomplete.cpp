// expect: FailureCriterion<Failure, typename Sp::scalar>.*no operand of the disjunction is satisfied
// An enabled failure criterion without check() (or check_local()) must not make a law.
#include <beamdem/laws/cohesive_beam.hpp>

namespace {
struct never_checked {
  static constexpr bool enabled = true;
  double sigma_f = 1e6;
};
}  // namespace

int main() {
  beamdem::cohesive_beam<beamdem::space<3, double>, never_checked> law(2e9, 0.5);
  return static_cast<int>(law.r_mu());
}
