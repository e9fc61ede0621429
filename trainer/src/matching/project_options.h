// The project file's [matching] section (formats::ProjectMatching) as matcher options.
#pragma once

#include "matching/match_types.h"
#include "project/project.h"

namespace puppet::trainer {

MatchOptions match_options_from_project(const formats::ProjectMatching& matching);

}  // namespace puppet::trainer
