// examples/05_diametral_compression: the quasi-static solve in 3D, double, its own translation unit.
#include "scene.hpp"

template job::bd::diametral_compression_result job::solve(bd::diametral_compression<bd::space<3, double>>&, const std::string&);
