// examples/05_diametral_compression: the run in 3D, double, on beams, its own translation unit.
#include "run.hpp"

template int job::run<job::beam_test<3, double>>(const args&);
