# report.html (one self-contained file: tables and inline SVG plots) and report.json.
target_sources(puppet_trainer PRIVATE
  src/report/html.cpp
  src/report/svg_plot.cpp
  src/report/report_json.cpp
  src/report/report_html.cpp)
