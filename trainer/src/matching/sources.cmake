# Joint matching (docs/matching.md): similarity terms, assignment, body-plan constraints,
# automatic weights.
target_sources(puppet_trainer PRIVATE
  src/matching/hungarian.cpp
  src/matching/betweenness.cpp
  src/matching/part_positions.cpp
  src/matching/bone_directions.cpp
  src/matching/similarity.cpp
  src/matching/joint_features.cpp
  src/matching/chain_alignment.cpp
  src/matching/constraints.cpp
  src/matching/assemble_result.cpp
  src/matching/paper_matching.cpp
  src/matching/constrained_assignment.cpp
  src/matching/auto_weights.cpp
  src/matching/matcher.cpp
  src/matching/match_report.cpp
  src/matching/project_options.cpp
)
