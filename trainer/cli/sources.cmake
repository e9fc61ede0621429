# One file per subcommand, plus the summaries inspect and the report share.
target_sources(puppet-train PRIVATE
  cli/inspect_command.cpp
  cli/convert_command.cpp
  cli/match_command.cpp
  cli/fit_command.cpp
  cli/eval_command.cpp
  cli/render_command.cpp
  cli/progress_line.cpp
  cli/summaries.cpp)
if(PUPPET_SANITIZE)
  target_sources(puppet-train PRIVATE cli/sanitizer_defaults.cpp)
endif()
