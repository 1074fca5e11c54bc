// The exact JSON form of a LEO solve's task and result (papers/leo_reproduction.h), by which
// worker processes hand their results back: every double is written with the digits that
// read back to the same double (NaN and infinities as the strings "nan", "inf", "-inf"),
// and the trajectory as its pieces' sample times and values, from which the same
// interpolation is rebuilt (core/trajectory.h), so that a result read back is the result
// the worker computed, bit for bit.  (The reproduction's own JSON output is another form,
// made for reading.)
#pragma once

#include <nlohmann/json.hpp>

#include "ocplab/papers/leo_reproduction.h"

namespace ocplab::papers {

/// {"case", "problem", "method"}.
nlohmann::json LeoTaskToJson(const LeoTask& task);
/// The task of LeoTaskToJson; throws std::exception (nlohmann::json::exception,
/// std::runtime_error) on another object.
LeoTask LeoTaskFromJson(const nlohmann::json& json);

/// Every field of the result, the trajectory included.
nlohmann::json LeoCaseResultToJson(const LeoCaseResult& result);
/// The result of LeoCaseResultToJson; throws std::exception (nlohmann::json::exception,
/// std::runtime_error) on another object.
LeoCaseResult LeoCaseResultFromJson(const nlohmann::json& json);

}  // namespace ocplab::papers
