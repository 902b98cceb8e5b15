// expect: beamdem::effect: this effect has none of the scene's hooks
// An effect whose only hook is misspelt (acumulate) would never be called: it must not compile.
#include <beamdem/scene/scene.hpp>

namespace {
struct push {
  template <class Scene>
  void acumulate(Scene& s) {
    s.p.f.col(0).x() += 1;
  }
};
}  // namespace

int main() {
  beamdem::scene<beamdem::space<2, double>, push> s;
  return static_cast<int>(s.p.size());
}
