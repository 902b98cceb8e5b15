// examples/05_diametral_compression: packing in 3D on parallel bonds (--law bpm), its own translation unit.
#include "scene.hpp"

template std::unique_ptr<job::bpm_test<3>> job::pack<job::bpm_test<3>>(const args&, bd::presets::build_report<double>&);
