// The summary puppet_tracker_check gives.
#pragma once

#include <stddef.h>

#include "puppet/tracker.h"
#include "tracker/open_tracker.h"

namespace puppet::rt::tracker {

// From a valid file.
void fill_tracker_info(const TrackerView& file, puppet_tracker_info* info);
// From a refused one: what the header could say, and the problem's message.
void fill_refused_tracker_info(const void* bytes, size_t size, const Problem& problem,
                               puppet_tracker_info* info);

}  // namespace puppet::rt::tracker
