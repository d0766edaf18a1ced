# Report speed: `biofid report` (read results.json, write HTML, Markdown + plots, JUnit) for the
# shipped catalog and for synthetic catalogs of 120 and 360 tests (target: < 1 s, HTML < 5 MB).
add_executable(bench_reports report_bench.cc)
target_link_libraries(bench_reports PRIVATE biofid_options biofid_reports benchmark::benchmark)
target_include_directories(bench_reports PRIVATE ${PROJECT_SOURCE_DIR})

# Several models side by side: 5 models x 50 tests (target: < 1 s, index.html < 10 MB).
add_executable(bench_model_report model_report_bench.cc)
target_link_libraries(bench_model_report PRIVATE biofid_options biofid_reports benchmark::benchmark)
target_include_directories(bench_model_report PRIVATE ${PROJECT_SOURCE_DIR})
