// Results compared run to run without their timing fields, which vary: every member of an
// object whose name is one of the given keys is left out, at any depth.
#pragma once

#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace ocplab::test {

inline nlohmann::json WithoutTiming(const nlohmann::json& value,
                                    const std::set<std::string>& keys = {"time_s", "total_s"}) {
  if (value.is_object()) {
    nlohmann::json kept = nlohmann::json::object();
    for (const auto& [key, item] : value.items()) {
      if (!keys.count(key)) kept[key] = WithoutTiming(item, keys);
    }
    return kept;
  }
  if (value.is_array()) {
    nlohmann::json kept = nlohmann::json::array();
    for (const auto& item : value) kept.push_back(WithoutTiming(item, keys));
    return kept;
  }
  return value;
}

}  // namespace ocplab::test
