#include "python/observation.h"

#include "tracking/types.h"

namespace standoff::python {
namespace py = pybind11;

namespace {

py::list stateList(const guidance::UavState& x) {
  py::list out(5);
  for (int i = 0; i < 5; ++i) out[i] = x(i);
  return out;
}

// The fused track in the observation's order: position then velocity, (x, y, vx, vy).
py::dict trackDict(const tracking::Track& track) {
  constexpr int kIndex[4] = {tracking::kPosX, tracking::kPosY, tracking::kPosX + 1,
                             tracking::kPosY + 1};
  py::list cov(4);
  for (int i = 0; i < 4; ++i) {
    py::list row(4);
    for (int j = 0; j < 4; ++j) row[j] = track.P(kIndex[i], kIndex[j]);
    cov[i] = row;
  }
  py::dict d;
  d["x"] = track.x(kIndex[0]);
  d["y"] = track.x(kIndex[1]);
  d["vx"] = track.x(kIndex[2]);
  d["vy"] = track.x(kIndex[3]);
  d["cov"] = cov;
  return d;
}

}  // namespace

py::dict observationDict(const cosim::LawInput& in, double t, bool has_track) {
  py::dict obs;
  obs["t"] = t;
  obs["slot"] = in.view.self();
  obs["state"] = stateList(in.own);
  obs["track"] = has_track ? py::object(trackDict(in.fused)) : py::object(py::none());
  if (in.measurement) {
    py::dict m;
    m["range"] = in.measurement->range_m;
    m["azimuth"] = in.measurement->azimuth_rad;
    obs["measurement"] = m;
  } else {
    obs["measurement"] = py::none();
  }
  py::list partners;
  for (size_t slot = 0; slot < in.partners.size(); ++slot) {
    const cosim::AgentMessage* m = in.partners[slot];
    if (!m) continue;
    py::dict p;
    p["slot"] = static_cast<int>(slot);
    p["state"] = stateList(m->state);
    p["age_steps"] = in.step - m->sent_step;
    partners.append(p);
  }
  obs["partners"] = partners;
  // What the aircraft makes of the wind (zero with wind.compensation off), never the true wind.
  py::list wind(2);
  const Eigen::Vector2d now = in.wind.now();
  wind[0] = now.x();
  wind[1] = now.y();
  obs["wind"] = wind;
  return obs;
}

}  // namespace standoff::python
