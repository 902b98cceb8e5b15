// examples/05_diametral_compression: packing in 3D, float, on beams, its own translation unit (the
// 3D solve, in solve_3f.cpp, would take the pair over 1.5 GB to compile).
#include "scene.hpp"

template std::unique_ptr<job::beam_test<3, float>> job::pack<job::beam_test<3, float>>(const args&, bd::presets::build_report<float>&);
