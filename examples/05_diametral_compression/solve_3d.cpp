// examples/05_diametral_compression: the quasi-static solve in 3D, double, on beams, its own translation unit.
#include "scene.hpp"

template job::bd::diametral_compression_result job::solve(job::beam_test<3, double>&, const std::string&);
