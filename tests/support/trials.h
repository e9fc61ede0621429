// How many random trials a sweep runs. A cross build runs its tests under qemu-user, where
// the fixed-point sweeps (millions of calls each) take minutes; there ctest sets
// PUPPET_TEST_TRIALS_DIVISOR and each random sweep runs that many times fewer trials.
// Exhaustive grids, edge cases and the golden hashes always run in full: the goldens are
// what prove a target computes the same bits as the host.
#pragma once

namespace puppet::test {

// `trials` divided by $PUPPET_TEST_TRIALS_DIVISOR (a positive integer; 1 when unset), at
// least 1000 so every sweep still reaches its rare cases' neighbourhoods.
int random_trials(int trials);

}  // namespace puppet::test
