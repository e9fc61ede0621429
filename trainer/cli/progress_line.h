// Progress of long steps on a terminal: one line, rewritten in place, on stderr. Quiet when
// stderr is not a terminal (logs, CI, pipes), so scripted runs stay clean.
#pragma once

#include "classify/progress.h"

namespace puppet::trainer::cli {

// A callback for the library's long steps; an empty function when stderr is no terminal.
ProgressFn terminal_progress();
// Clears the progress line if one was drawn.
void end_progress();

}  // namespace puppet::trainer::cli
