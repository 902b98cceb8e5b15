// beamdem/effects/gravity.hpp: uniform body force m g on the free particles.
#pragma once

#include <beamdem/core/space.hpp>
#include <beamdem/detail/parallel.hpp>

namespace beamdem {

template <Space Sp>
struct gravity {
  using space_type = Sp;
  using S = typename Sp::scalar;
  using vector = typename Sp::vector;

  vector g = vector::Zero();  ///< acceleration (m/s^2)
  static constexpr bool stateless = true;  ///< nothing evolves (io/checkpoint.hpp)

  gravity() = default;
  explicit gravity(const vector& g_) : g(g_) {}

  template <class Scene>
  void accumulate(Scene& s) const {
    auto& p = s.p;
    detail::parallel_for(p.size(), [&](std::int64_t i) {
      if (p.inv_mass(i) > S(0)) p.f.col(i) += p.mass(i) * g;
    });
  }

  /// Potential energy -m g . x of the free particles (J).
  template <class Scene>
  S energy(const Scene& s) const {
    const auto& p = s.p;
    return detail::ordered_sum<S>(p.size(), S(0), [&](std::int64_t i) {
      return p.inv_mass(i) > S(0) ? -p.mass(i) * g.dot(p.x.col(i)) : S(0);
    });
  }
};

}  // namespace beamdem
