// tests/odr: two units of one program built with different -march (portable.cpp with
// -march=x86-64, native.cpp with -march=native; tests/CMakeLists.txt) must see one
// definition of the bond loop (issue #33): the same detail::batch_width, and bond loads
// equal bit for bit. main.cpp builds one bonded cluster and hands it to both.
#pragma once

#include <beamdem/effects/bond_forces.hpp>
#include <beamdem/laws/cohesive_beam.hpp>

#include <vector>

namespace beamdem::odr_test {

using Sp = space<3, double>;
using law = cohesive_beam<Sp>;

/// What one unit saw: its batch widths and two sets of loads (f, m_i, m_j of every bond):
/// bond_forces::compute_bond_loads (an inline function the linker may keep from either
/// unit) and a loop of this unit's own (internal linkage, the lane code always inlined
/// into it, so compiled for this unit's -march).
struct unit_result {
  int width_float = 0, width_double = 0;
  std::vector<double> bond_forces_loads, own_loads;
};

unit_result run_portable(const bond_forces<law>& bf, const particles<Sp>& p);
unit_result run_native(const bond_forces<law>& bf, const particles<Sp>& p);

#ifdef BEAMDEM_ODR_UNIT
namespace {

void append(std::vector<double>& out, const bond_load<Sp>& l) {
  for (int a = 0; a < 3; ++a) out.push_back(l.f(a));
  for (int a = 0; a < 3; ++a) out.push_back(l.mi(a));
  for (int a = 0; a < 3; ++a) out.push_back(l.mj(a));
}

/// The bond loop of bond_forces (undamped, unbreakable), written out in this unit.
std::vector<double> own_loads(const bonds<Sp, law>& b, const particles<Sp>& p) {
  constexpr int W = detail::batch_width<double>;
  std::vector<double> out;
  const auto scalar = [&](std::size_t k) {
    const auto [i, j] = b.ends[k];
    return law::loads(b.state[k], law::deform_chord(b.state[k], p.chord(i, j), p.q.col(i), p.q.col(j)));
  };
  const std::size_t n = static_cast<std::size_t>(b.size()), batched = n / W * W;
  for (std::size_t k0 = 0; k0 < batched; k0 += W) {
    bond_load<Sp> l[W];
    double nL[W][4];
    const unsigned rest = law::batch_loads<W>(&b.state[k0], &b.ends[k0], p.x.data(), p.q.data(), l, nL);
    for (int k = 0; k < W; ++k) append(out, rest >> k & 1u ? scalar(k0 + k) : l[k]);
  }
  for (std::size_t k = batched; k < n; ++k) append(out, scalar(k));
  return out;
}

}  // namespace

unit_result BEAMDEM_ODR_UNIT(const bond_forces<law>& bf, const particles<Sp>& p) {
  unit_result r;
  r.width_float = detail::batch_width<float>;
  r.width_double = detail::batch_width<double>;
  bond_forces<law> mine = bf;
  mine.compute_bond_loads<false>(p);
  for (const auto& l : mine.b.load) append(r.bond_forces_loads, l);
  r.own_loads = own_loads(bf.b, p);
  return r;
}
#endif

}  // namespace beamdem::odr_test
