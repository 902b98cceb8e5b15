// examples/05_diametral_compression: the run in 2D on parallel bonds (--law bpm), its own translation unit.
#include "run.hpp"

template int job::run<job::bpm_test<2>>(const args&);
