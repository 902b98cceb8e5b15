// examples/05_diametral_compression: the run in 3D on parallel bonds (--law bpm), its own translation unit.
#include "run.hpp"

template int job::run<job::bpm_test<3>>(const args&);
