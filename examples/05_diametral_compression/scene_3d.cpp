// examples/05_diametral_compression: packing in 3D, double, on beams, its own translation unit (the
// 3D solve, in solve_3d.cpp, would take the pair over 1.5 GB to compile).
#include "scene.hpp"

template std::unique_ptr<job::beam_test<3, double>> job::pack<job::beam_test<3, double>>(const args&, bd::presets::build_report<double>&);
