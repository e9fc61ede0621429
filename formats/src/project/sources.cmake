# The project file (TOML, docs/formats/project.md) and the joint map (kinect = source lines).
target_sources(puppet_formats PRIVATE
  src/project/project.cpp
  src/project/project_names.cpp
  src/project/toml_schema.cpp
  src/project/project_reader.cpp
  src/project/tracker_recipe.cpp
  src/project/project_writer.cpp
  src/project/joint_map.cpp)
target_link_libraries(puppet_formats PRIVATE tomlplusplus::tomlplusplus)
