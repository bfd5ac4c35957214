#pragma once
// The "profile" object of timing.json and summary.json. Internal to run_folder.

#include <string>

#include "json_reader.h"
#include "run_folder/profile.h"

namespace run_folder::detail {

// {"setup_s": ..., "localizers": {"<name>": {"setup_s", "update_s"}}, ..., "total_s"};
// `indent` is the indentation of the line the object starts on.
std::string profile_json(const RunProfile& profile, const std::string& indent);
RunProfile read_profile(const JsonField& field);

}  // namespace run_folder::detail
