// A recorded Kinect v1 frame as the runtime takes it, as puppet-run gives it: positions
// rounded to whole mm, the recorded tracking states, the user present when any joint is
// tracked or inferred. For the tests and the benchmark that replay real recordings.
#pragma once

#include "model/recording.h"
#include "puppet/puppet.h"

namespace puppet::test {

puppet_user_frame recorded_frame(const formats::UserFrame& frame);

}  // namespace puppet::test
