# The desktop trainer: skeleton math, matching, fitting, classification, export.
# Depends on the runtime (it writes what the runtime reads), formats, Eigen, Ceres, libsvm.
add_library(puppet_trainer STATIC)
target_include_directories(puppet_trainer PUBLIC src)
target_link_libraries(puppet_trainer PUBLIC puppet_formats puppet_runtime Eigen3::Eigen
                                      nlohmann_json::nlohmann_json
                                      Threads::Threads
                                      PRIVATE Ceres::ceres LibSVM::svm PkgConfig::CAIRO
                                              puppet_desktop_options)
# One folder per step of the method; each lists its files in sources.cmake.
foreach(part skeleton matching fit classify training report export tracker)
  include(src/${part}/sources.cmake OPTIONAL)
endforeach()

add_executable(puppet-train cli/main.cpp)
include(cli/sources.cmake OPTIONAL)
target_link_libraries(puppet-train PRIVATE puppet_trainer CLI11::CLI11 nlohmann_json::nlohmann_json
                                           puppet_desktop_options)
target_compile_definitions(puppet-train PRIVATE PUPPET_VERSION="${PROJECT_VERSION}")
# Its files parse arguments and call the libraries, where the work is done. CLI11 is
# header-only, so each file compiles its parser code again: -O1 (after the build type's -O2)
# cuts that by a third and costs no run time that matters.
target_compile_options(puppet-train PRIVATE -O1)
