# The export (trainer/src/export/, docs/export.md) on the real Husky project: quantised,
# checked against the trainer by running the runtime, written only when the check passes.
puppet_add_test(test_export_husky_realdata SOURCES test_export_husky_realdata.cpp
                LIBS puppet_training_fixtures REALDATA)
