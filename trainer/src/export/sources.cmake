# The export (docs/export.md): the fitted project quantised into the model format
# (models/FORMAT.md) through the runtime's own record types and container writer, then
# checked by running the runtime on every training frame. These files include the runtime's
# private headers (records, layout); nothing outside the export does.
target_sources(puppet_trainer PRIVATE
  src/export/quantise.cpp
  src/export/model_contents.cpp
  src/export/export_character.cpp
  src/export/export_clips.cpp
  src/export/export_regression.cpp
  src/export/export_classifier.cpp
  src/export/assemble_contents.cpp
  src/export/check_export.cpp
  src/export/export_model.cpp
)
target_include_directories(puppet_trainer PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)
