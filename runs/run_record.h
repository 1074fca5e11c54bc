// The record of a resumable run in its directory: a JSON file (a sweep's sweep.json, a LEO
// reproduction's tasks.json) of what the run is to do, which a resumed run must find there
// unchanged.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace ocplab::runs {

/// Throws InvalidInput("--resume", directory, ...) unless the JSON file `path` holds
/// `record`: what the message asks for is `same` when the file records something else,
/// `holding` when there is no such file.
void CheckResumedRecord(const std::string& directory, const std::string& path,
                        const nlohmann::json& record, const std::string& same,
                        const std::string& holding);

}  // namespace ocplab::runs
