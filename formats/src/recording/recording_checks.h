// The rules a recording must satisfy in both of its forms (binary and CSV). Readers and
// writers share them so that whatever a writer accepts its reader reads back, and whatever
// a reader refuses no writer produces. Each check returns "" when all is well, otherwise a
// sentence saying what is wrong; readers turn it into a FormatError at the place in the
// file, writers into std::invalid_argument.
#pragma once

#include <cstddef>
#include <map>
#include <string>

#include "model/recording.h"

namespace puppet::formats::recording_rules {

// The format version, shared by the binary and the CSV form. A reader reads every file of
// its major version; a file of a newer minor version may hold record types (binary) or
// header keywords (CSV) this reader does not know, and those are skipped.
constexpr unsigned kVersionMajor = 1;
constexpr unsigned kVersionMinor = 0;

constexpr std::size_t kMaxJoints = 1024;        // far beyond any tracker's skeleton
constexpr std::size_t kMaxStringBytes = 65535;  // names, metadata keys and values, labels

// "" when a file of version major.minor can be read by this reader; otherwise a message
// naming both the file's version and the one this reader supports.
std::string version_problem(unsigned long long major, unsigned long long minor);

// Names non-empty and unique, parents in [-1, n) without cycles, mirror an involution in
// [0, n); a set named like a built-in one must be that built-in set.
std::string joint_set_problem(const JointSet& joints);

std::string string_problem(const std::string& s, const char* what);
std::string metadata_problem(const std::map<std::string, std::string>& metadata);

// `earliest_time` is the previous frame's time (-infinity for the first): times must not go
// backwards. Values must be finite and within kMaxMagnitude (core/text.h), states 0, 1 or 2.
std::string frame_problem(const UserFrame& frame, std::size_t joints, double earliest_time);

// A segment must lie within the first `frames` frames.
std::string segment_problem(const Segment& segment, std::size_t frames);

// Everything above, for a whole recording (what the writers check before writing a byte).
std::string recording_problem(const Recording& recording);

// Throws std::invalid_argument(problem) unless problem is empty.
void require(const std::string& problem);

}  // namespace puppet::formats::recording_rules
