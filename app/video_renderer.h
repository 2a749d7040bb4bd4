#pragma once
// render/ plugged into the run through cosim's seam (cosim/video_seam.h): the live video and the
// figures of `standoff run`.
#include "cosim/video_seam.h"

namespace standoff::app {

cosim::Renderer chaseRenderer();

}  // namespace standoff::app
