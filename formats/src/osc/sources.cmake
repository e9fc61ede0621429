# Which joint names an OSC address takes (the trainer checks at fit, puppet-run before --osc).
target_sources(puppet_formats PRIVATE
  src/osc/osc_names.cpp
)
