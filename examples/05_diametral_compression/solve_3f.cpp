// examples/05_diametral_compression: the quasi-static solve in 3D, float, its own translation unit.
#include "scene.hpp"

template job::bd::diametral_compression_result job::solve(bd::diametral_compression<bd::space<3, float>>&, const std::string&);
