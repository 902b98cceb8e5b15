// examples/05_diametral_compression: the parallel bond's calibration in 3D (bpm.hpp), its own translation unit.
#include "bpm.hpp"

template void job::calibrate_bpm_in<3>(args&);
