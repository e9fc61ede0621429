# Step 2, per-part regression (docs/fit.md): angle parameters of user and character, pair
# alignment in time, and the per-channel fits (Ceres).
target_sources(puppet_trainer PRIVATE
  src/fit/swing.cpp
  src/fit/torso_frame.cpp
  src/fit/user_angles.cpp
  src/fit/character_angles.cpp
  src/fit/time_warping.cpp
  src/fit/principal_signal.cpp
  src/fit/canonical_pair.cpp
  src/fit/pair_alignment.cpp
  src/fit/regression_forms.cpp
  src/fit/bell_curve_cost.cpp
  src/fit/form_fit.cpp
  src/fit/regression.cpp
  src/fit/driver_choice.cpp
  src/fit/fit_pairs.cpp
)
