#include "cosim/law_registry.h"

#include <stdexcept>
#include <string>

#include "cosim/lvfg_law.h"
#include "cosim/nmpc_law.h"

namespace standoff::cosim {
namespace {

template <class L>
std::unique_ptr<GuidanceLaw> make(const AgentConfig& config) {
  return std::make_unique<L>(config);
}

struct Registration {
  Law key;
  const char* name;
  std::unique_ptr<GuidanceLaw> (*factory)(const AgentConfig&);
};

// One line per law.
constexpr Registration kLaws[] = {
    {Law::Nmpc, "nmpc", &make<NmpcLaw>},
    {Law::Lvfg, "lvfg", &make<LvfgLaw>},
};

const Registration* find(Law law) {
  for (const Registration& r : kLaws)
    if (r.key == law) return &r;
  return nullptr;
}

}  // namespace

const char* lawName(Law law) {
  if (law == Law::External) return "external";
  const Registration* r = find(law);
  return r ? r->name : "?";
}

std::unique_ptr<GuidanceLaw> makeGuidanceLaw(const AgentConfig& config) {
  if (config.law == Law::External) {
    if (!config.law_factory) throw std::invalid_argument("an external law without a factory");
    return config.law_factory(config);
  }
  const Registration* r = find(config.law);
  if (!r)
    throw std::invalid_argument("no guidance law registered for key " +
                                std::to_string(static_cast<int>(config.law)));
  return r->factory(config);
}

}  // namespace standoff::cosim
