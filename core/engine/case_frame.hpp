// [frame] of a case: the track-following frame's start position and speed profile
// (railflex/frame_profile.hpp), every key checked (file, line, key, expected, found). Private to the engine
// (case.cpp).
#pragma once
#include "railflex/case.hpp"

namespace rf {

void read_frame(TableReader &t, FrameProfile &f);

} // namespace rf
