// examples/05_diametral_compression: packing and solve in 2D, float, on beams, its own translation unit.
#include "scene.hpp"

template std::unique_ptr<job::beam_test<2, float>> job::pack<job::beam_test<2, float>>(const args&, bd::presets::build_report<float>&);
template job::bd::diametral_compression_result job::solve(job::beam_test<2, float>&, const std::string&);
