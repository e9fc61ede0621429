# One file per subcommand, plus the summaries inspect and the report share.
target_sources(puppet-train PRIVATE
  cli/inspect_command.cpp
  cli/convert_command.cpp
  cli/match_command.cpp
  cli/fit_command.cpp
  cli/eval_command.cpp
  cli/render_command.cpp
  cli/tracker_command.cpp
  cli/progress_line.cpp
  cli/summaries.cpp)
if(PUPPET_SANITIZE)
  target_sources(puppet-train PRIVATE cli/sanitizer_defaults.cpp)
endif()
# The tracker command hands the fitted records (runtime/src/tracker/tracker_format.h) from the
# fit to the file's writer, so it sees that private header's folder.
set_source_files_properties(cli/tracker_command.cpp PROPERTIES
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/runtime/src)
