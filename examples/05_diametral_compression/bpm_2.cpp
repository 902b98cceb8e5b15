// examples/05_diametral_compression: the parallel bond's calibration in 2D (bpm.hpp), its
// own translation unit, with calibrate_bpm, which picks the dimension.
#include "bpm.hpp"

template void job::calibrate_bpm_in<2>(args&);

void job::calibrate_bpm(args& a) {
  if (a.bpm.E_c > 0 && a.bpm.kn_over_ks > 0) return;  // given
  if (a.plan.p.dim == 2) calibrate_bpm_in<2>(a);
  else calibrate_bpm_in<3>(a);
}
