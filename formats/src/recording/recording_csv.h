// puppet's recording format, CSV form: the same recording as the binary form
// (recording_format.h), for spreadsheets, plotting and hand-made test inputs.
// Spec: docs/formats/recording.md, "CSV form".
//
//   # puppet-recording-csv 1.0
//   # joint-set builtin kinect-v1            (or: # joint-set custom <name> <count>,
//   # metadata <key> <value>                      then # joint <index> <name> <parent> <mirror>)
//   # segment <first_frame> <last_frame> <label>
//   time_s,HipCenter.x_mm,HipCenter.y_mm,HipCenter.z_mm,HipCenter.state,...
//   0.5,12.25,-3,2104.5,2,...
//
// Numbers are written in the shortest form that reads back to the same double, so
// recording -> CSV -> recording is exact.
#pragma once

#include <string>
#include <string_view>

#include "model/recording.h"

namespace puppet::formats {

// Throws FormatError (file, line) on anything malformed.
Recording parse_recording_csv(std::string_view text, const std::string& file_for_errors);
Recording read_recording_csv(const std::string& path);
// True when `head` (the first bytes of a file) starts like this CSV form, so a .csv file is
// told apart from the datasets' CSV files without parsing it.
bool looks_like_recording_csv(std::string_view head);

// Throws std::invalid_argument when the recording breaks a rule of the format (as
// encode_recording). write_recording_csv replaces `path` atomically.
std::string format_recording_csv(const Recording& recording);
void write_recording_csv(const std::string& path, const Recording& recording);

}  // namespace puppet::formats
