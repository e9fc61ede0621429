# puppet-make-sample: writes the sample creature, performers and paired examples.
add_executable(puppet-make-sample
  sample/generator/make_sample.cpp
  sample/generator/creature.cpp
  sample/generator/performer.cpp)
target_link_libraries(puppet-make-sample PRIVATE puppet_formats puppet_desktop_options)
