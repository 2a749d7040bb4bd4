#pragma once
// What a Python controller sees of one UAV at one control step (the observation documented in
// docs/python.md), built from the law's own input, so a Python law and ChaseEnv see exactly what
// a built-in law sees.
#include <pybind11/pybind11.h>

#include "cosim/guidance_law.h"

namespace standoff::python {

// {"t", "slot", "state": [x, y, psi, v, omega], "track": {"x", "y", "vx", "vy", "cov"},
//  "measurement": {"range", "azimuth"} or None, "partners": [{"slot", "state", "age_steps"}]}.
// track is None before the first detection.
pybind11::dict observationDict(const cosim::LawInput& in, double t, bool has_track);

}  // namespace standoff::python
