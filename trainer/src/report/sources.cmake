# report.html (one self-contained file: tables and inline SVG plots) and report.json; the
# match picture (`match --svg` and the report's matching section).
target_sources(puppet_trainer PRIVATE
  src/report/html.cpp
  src/report/svg_plot.cpp
  src/report/rig_view.cpp
  src/report/name_placement.cpp
  src/report/match_picture.cpp
  src/report/report_json.cpp
  src/report/report_html.cpp
  src/report/motion_sheet.cpp)
