#pragma once
// Where a run's wall time went: the run folder's types
// (scenarios/run_folder/include/run_folder/profile.h), under the names the
// runner uses.

#include "run_folder/profile.h"

namespace scenarios {

using run_folder::LocalizerProfile;
using run_folder::RunProfile;

}  // namespace scenarios
