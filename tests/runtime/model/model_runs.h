// Runs a model that opened: an instance on a workspace of exactly the size asked for, every
// accessor, and frames of every kind (a user standing, joints lost, impossible values, the
// user leaving). Used by the damage tests: a damaged model that opens must run as safely as
// a good one. Fails the current test on anything wrong.
#pragma once

#include "tiny_model.h"

namespace puppet::test {

void run_frames(const ModelBytes& model, int frames = 12);

}  // namespace puppet::test
