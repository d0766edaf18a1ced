biofid_library(biofid_reports
  SOURCES
    corridor_plot.cc
    gate.cc
    history.cc
    history_recorder.cc
    html_report.cc
    html_test_section.cc
    junit_xml.cc
    markdown_report.cc
    model_comparison.cc
    overview.cc
    progress_line.cc
    report_files.cc
    report_text.cc
    results_json.cc
    results_reader.cc
    run_result.cc
    run_session.cc
    sqlite_db.cc
    svg_plot.cc
    test_plots.cc
  DEPENDS biofid_validation biofid_core nlohmann_json::nlohmann_json SQLite::SQLite3 Threads::Threads
  PRIVATE_DEPENDS simdjson::simdjson)
target_compile_definitions(biofid_reports PRIVATE BIOFID_VERSION="${PROJECT_VERSION}")
