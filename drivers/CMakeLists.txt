# The deployed edge: Kinect over libusb, recordings, output sinks; builds puppet-run.
# Depends on the runtime and formats; never on the trainer (nor Eigen, Ceres, libsvm).
add_executable(puppet-run cli/main.cpp)
include(cli/sources.cmake OPTIONAL)
target_link_libraries(puppet-run PRIVATE puppet_formats puppet_runtime CLI11::CLI11
                                         puppet_desktop_options)
target_compile_definitions(puppet-run PRIVATE PUPPET_VERSION="${PROJECT_VERSION}")
