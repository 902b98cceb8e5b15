// examples/05_diametral_compression: packing and solve in 2D, float, its own translation unit.
#include "scene.hpp"

template std::unique_ptr<job::bd::diametral_compression<job::bd::space<2, float>>> job::pack<job::bd::space<2, float>>(const args&, bd::presets::build_report<float>&);
template job::bd::diametral_compression_result job::solve(bd::diametral_compression<bd::space<2, float>>&, const std::string&);
