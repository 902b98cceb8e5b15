// examples/05_diametral_compression: the run in 2D, double, on beams, its own translation unit.
#include "run.hpp"

template int job::run<job::beam_test<2, double>>(const args&);
