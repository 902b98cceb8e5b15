// expect: beamdem::effect: member `accumulate` is not the hook void accumulate\(Scene&\)
// An accumulate hook taking a const Scene& (or a copy) could add no force: it must not
// compile, though the effect has another, correct hook.
#include <beamdem/scene/scene.hpp>

namespace {
struct push {
  template <class Scene>
  void accumulate(const Scene&) {}
  template <class Scene>
  double energy(const Scene&) const {
    return 0;
  }
};
}  // namespace

int main() {
  beamdem::scene<beamdem::space<3, float>, push> s;
  return static_cast<int>(s.p.size());
}
