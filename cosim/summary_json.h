#pragma once
// The JSON of summary.json's per-law objects (docs/contract.md).
#include <nlohmann/json.hpp>

#include "cosim/fault_metrics.h"
#include "cosim/metrics.h"

namespace standoff::cosim {

nlohmann::json lawJson(const LawMetrics& m);
nlohmann::json faultJson(const FaultReport& f, const FaultOptions& o);

}  // namespace standoff::cosim
