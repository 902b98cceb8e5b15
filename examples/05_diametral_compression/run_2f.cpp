// examples/05_diametral_compression: the run in 2D, float, on beams, its own translation unit.
#include "run.hpp"

template int job::run<job::beam_test<2, float>>(const args&);
