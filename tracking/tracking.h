#pragma once
// Umbrella header of the tracking module.
#include "tracking/angles.h"
#include "tracking/ekf.h"
#include "tracking/ekf_tracker.h"
#include "tracking/radar.h"
#include "tracking/singer_model.h"
#include "tracking/target_prediction.h"
#include "tracking/target_tracker.h"
#include "tracking/track_fusion.h"
#include "tracking/types.h"
