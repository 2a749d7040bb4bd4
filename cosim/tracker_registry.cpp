#include "cosim/tracker_registry.h"

#include <stdexcept>
#include <string>

#include "tracking/ekf_tracker.h"

namespace standoff::cosim {
namespace {

using Factory = std::unique_ptr<tracking::TargetTracker> (*)(const AgentConfig&);

struct Registration {
  TrackerModel key;
  const char* name;
  Factory factory;
};

std::unique_ptr<tracking::TargetTracker> makeSinger(const AgentConfig& c) {
  // One fusion takes at most the team's other members.
  return std::make_unique<tracking::EkfTracker>(c.ekf, c.team_size - 1);
}

// One line per estimator.
constexpr Registration kTrackers[] = {
    {TrackerModel::Singer, "singer", &makeSinger},
};

// Built once from the table, so the list in messages cannot drift from the registrations.
const std::string& namesText() {
  static const std::string names = [] {
    std::string text;
    for (const Registration& r : kTrackers)
      text += (text.empty() ? "" : ", ") + std::string(r.name);
    return text;
  }();
  return names;
}

const Registration* find(TrackerModel model) {
  for (const Registration& r : kTrackers)
    if (r.key == model) return &r;
  return nullptr;
}

}  // namespace

const char* trackerModelName(TrackerModel model) {
  const Registration* r = find(model);
  return r ? r->name : "?";
}

std::optional<TrackerModel> parseTrackerModel(std::string_view name) {
  for (const Registration& r : kTrackers)
    if (name == r.name) return r.key;
  return std::nullopt;
}

const char* trackerModelNames() { return namesText().c_str(); }

std::unique_ptr<tracking::TargetTracker> makeTargetTracker(const AgentConfig& config) {
  const Registration* r = find(config.tracker);
  if (!r)
    throw std::invalid_argument("no target tracker registered for key " +
                                std::to_string(static_cast<int>(config.tracker)));
  return r->factory(config);
}

}  // namespace standoff::cosim
