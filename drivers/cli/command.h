// Each puppet-run subcommand lives in its own file: add_<name>(app, exit_code) adds it to the
// CLI and sets exit_code when it runs. Errors are thrown (FormatError, std::exception) and
// reported by main with the program's name.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>

namespace puppet::drivers::cli {

void add_kinect(CLI::App& app, int& exit_code);        // kinect_command.cpp
void add_check(CLI::App& app, int& exit_code);         // check_command.cpp
void add_frames(CLI::App& app, int& exit_code);        // frames_command.cpp
void add_track(CLI::App& app, int& exit_code);         // track_command.cpp
void add_depth_frames(CLI::App& app, int& exit_code);  // depth_frames_command.cpp
// MODEL RECORDING --out OUT: the positional form on the program itself (run_command.cpp).
void add_run(CLI::App& app, int& exit_code);

struct KinectOptions;  // kinect_session.h
// `kinect record`, under `kinect` and sharing its options (kinect_record_command.cpp).
void add_kinect_record(CLI::App& kinect, const std::shared_ptr<KinectOptions>& options,
                       int& exit_code);
// `kinect mimic`, the same way (kinect_mimic_command.cpp).
void add_kinect_mimic(CLI::App& kinect, const std::shared_ptr<KinectOptions>& options,
                      int& exit_code);

}  // namespace puppet::drivers::cli
