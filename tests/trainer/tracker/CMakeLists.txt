# The tracker's training side: synthetic depth, its sensor model, scenes and pictures.
puppet_add_test(test_synthetic_geometry SOURCES test_synthetic_geometry.cpp LIBS puppet_trainer)
puppet_add_test(test_synthetic_sensor SOURCES test_synthetic_sensor.cpp LIBS puppet_trainer)
puppet_add_test(test_synthetic_poses SOURCES test_synthetic_poses.cpp LIBS puppet_trainer)
puppet_add_test(test_synthetic_frames SOURCES test_synthetic_frames.cpp LIBS puppet_trainer)
puppet_add_test(test_synthetic_scene SOURCES test_synthetic_scene.cpp LIBS puppet_trainer)
puppet_add_test(test_synthetic_realdata SOURCES test_synthetic_realdata.cpp LIBS puppet_trainer REALDATA)
# The calibration figures (and the bounds the realdata test holds them to) printed in full.
add_executable(measure_synthetic measure_synthetic.cpp)
target_link_libraries(measure_synthetic PRIVATE puppet_trainer puppet_test_main puppet_desktop_options)
# The whole tracker pipeline on synthetic data: train, export, check, the runtime on a room.
puppet_add_test(test_tracker_pipeline SOURCES test_tracker_pipeline.cpp LIBS puppet_trainer puppet_tracker_file)
# A small tracker from real depth, scored on people it never saw (tracker eval's figures).
puppet_add_test(test_tracker_realdata SOURCES test_tracker_realdata.cpp LIBS puppet_trainer puppet_tracker_file REALDATA)
