// The progress of `biofid run`: a status line rewritten on a terminal, plain lines elsewhere.
#include <cstdio>

#include <catch2/catch.hpp>

#include "reports/progress_line.h"
#include "tests/reports/sample_run.h"

namespace biofid::reports {
namespace {

using Catch::Matchers::Contains;
using validation::ProgressEvent;

std::string Capture(bool terminal, const std::function<void(ProgressLine&)>& f) {
  std::FILE* file = std::tmpfile();
  REQUIRE(file != nullptr);
  {
    ProgressLine line(file, terminal, 100);
    f(line);
  }
  std::fflush(file);
  std::rewind(file);
  std::string out;
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), file)) > 0) out.append(buffer, n);
  std::fclose(file);
  return out;
}

void Events(ProgressLine& p, const validation::CaseResult& ok, const validation::CaseResult& bad) {
  p.Update({.kind = ProgressEvent::kStarted,
            .id = ok.id,
            .result = nullptr,
            .done = 0,
            .running = 1,
            .failed = 0,
            .total = 2});
  p.Update({.kind = ProgressEvent::kStarted,
            .id = bad.id,
            .result = nullptr,
            .done = 0,
            .running = 2,
            .failed = 0,
            .total = 2});
  p.Update({.kind = ProgressEvent::kFinished,
            .id = ok.id,
            .result = &ok,
            .done = 1,
            .running = 1,
            .failed = 0,
            .total = 2});
  p.Tick();
  p.Update({.kind = ProgressEvent::kFinished,
            .id = bad.id,
            .result = &bad,
            .done = 2,
            .running = 0,
            .failed = 1,
            .total = 2});
  p.Finish();
}

TEST_CASE("not on a terminal: one plain line per finished test, nothing rewritten") {
  const auto run = testing::MakeSampleRun();
  const std::string out =
      Capture(false, [&](ProgressLine& p) { Events(p, run.tests[0], run.tests[4]); });
  CHECK(out.find('\r') == std::string::npos);
  CHECK(out.find('\x1b') == std::string::npos);
  CHECK_THAT(out, Contains("[1/2] sample_time_band_000: passed 0.860 (0 failed, 1 running, "));
  CHECK_THAT(out, Contains("[2/2] sample_errored_000: errored: simulation failed at t = 42 ms"));
  CHECK(std::count(out.begin(), out.end(), '\n') == 2);
}

TEST_CASE("on a terminal: a status line rewritten in place, failures kept above it") {
  const auto run = testing::MakeSampleRun();
  const std::string out =
      Capture(true, [&](ProgressLine& p) { Events(p, run.tests[0], run.tests[4]); });
  CHECK_THAT(out, Contains("\r\x1b[K[0/2] 0 done · 2 running · 0 failed · "));
  CHECK_THAT(out, Contains("running sample_errored_000, sample_time_band_000"));
  CHECK_THAT(out, Contains("\r\x1b[K[1/2] 1 done · 1 running · 0 failed"));
  CHECK_THAT(out, Contains("\r\x1b[Ksample_errored_000: errored: simulation failed at t = 42 ms"));
  CHECK_THAT(out, Contains("[2/2] 2 done · 0 running · 1 failed"));
  CHECK(out.size() >= 6);
  CHECK(out.substr(out.size() - 4) == "\r\x1b[K");       // the status line is cleared at the end
  CHECK(std::count(out.begin(), out.end(), '\n') == 1);  // only the failure is a line of its own
}

TEST_CASE("the status line fits the terminal") {
  ProgressState s{.done = 3,
                  .running = 2,
                  .failed = 1,
                  .total = 120,
                  .running_ids = {"a_very_long_test_identifier_number_one",
                                  "a_very_long_test_identifier_number_two"}};
  const std::string full = FormatProgressStatus(s, 12.34, 1000);
  CHECK(full ==
        "[  3/120] 3 done · 2 running · 1 failed · 12.3 s · running "
        "a_very_long_test_identifier_number_one, "
        "a_very_long_test_identifier_number_two");
  const std::string cut = FormatProgressStatus(s, 12.34, 60);
  size_t chars = 0;
  for (unsigned char c : cut) chars += (c & 0xC0) != 0x80;
  CHECK(chars == 60);
  CHECK(cut.substr(cut.size() - 3) == "…");
}

}  // namespace
}  // namespace biofid::reports
