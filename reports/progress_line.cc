#include "reports/progress_line.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <fmt/format.h>

namespace biofid::reports {
namespace {

constexpr const char* kClearLine = "\r\x1b[K";  // carriage return, erase to the end of the line

double Since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string Outcome(const validation::CaseResult& r) {
  std::string what = validation::StatusName(r.status);
  if (r.score) what += fmt::format(" {:.3f}", *r.score);
  return what;
}

}  // namespace

std::string FormatProgressStatus(const ProgressState& s, double elapsed_s, size_t width) {
  const int digits = static_cast<int>(std::to_string(s.total).size());
  std::string line = fmt::format("[{:>{}}/{}] {} done · {} running · {} failed · {:.1f} s",
                                 s.done,
                                 digits,
                                 s.total,
                                 s.done,
                                 s.running,
                                 s.failed,
                                 elapsed_s);
  if (!s.running_ids.empty()) {
    line += " · running ";
    bool first = true;
    for (const auto& id : s.running_ids) {
      line += (first ? "" : ", ") + id;
      first = false;
    }
  }
  // cut by characters, not bytes: "·" is two bytes in UTF-8
  size_t chars = 0, cut = line.size();
  for (size_t i = 0; i < line.size(); ++i) {
    if ((static_cast<unsigned char>(line[i]) & 0xC0) == 0x80) continue;  // continuation byte
    if (chars == width - 1 && width > 1) {
      cut = i;
      break;
    }
    ++chars;
  }
  if (cut < line.size()) line = line.substr(0, cut) + "…";
  return line;
}

std::string FormatProgressPlain(const validation::ProgressEvent& e, double elapsed_s) {
  std::string what = e.result ? Outcome(*e.result) : "started";
  if (e.result && e.result->status == validation::CaseStatus::kErrored)
    what += ": " + e.result->error;
  return fmt::format("[{}/{}] {}: {} ({} failed, {} running, {:.1f} s)",
                     e.done,
                     e.total,
                     e.id,
                     what,
                     e.failed,
                     e.running,
                     elapsed_s);
}

size_t TerminalWidth(int fd) {
  winsize w{};
  if (ioctl(fd, TIOCGWINSZ, &w) == 0 && w.ws_col > 20) return w.ws_col;
  return 80;
}

ProgressLine::ProgressLine(std::FILE* out, bool terminal, size_t width)
    : out_(out), terminal_(terminal), width_(width), start_(std::chrono::steady_clock::now()) {}

void ProgressLine::Update(const validation::ProgressEvent& e) {
  std::lock_guard lock(mutex_);
  state_.done = e.done;
  state_.running = e.running;
  state_.failed = e.failed;
  state_.total = e.total;
  if (e.kind == validation::ProgressEvent::kStarted) {
    state_.running_ids.insert(e.id);
  } else {
    state_.running_ids.erase(e.id);
  }
  if (!terminal_) {
    if (e.kind == validation::ProgressEvent::kFinished) {
      std::fprintf(out_, "%s\n", FormatProgressPlain(e, Since(start_)).c_str());
      std::fflush(out_);
    }
    return;
  }
  if (e.kind == validation::ProgressEvent::kFinished && e.result &&
      (e.result->status == validation::CaseStatus::kFailed ||
       e.result->status == validation::CaseStatus::kErrored)) {
    // failures stay on screen above the status line
    std::string what = Outcome(*e.result);
    if (e.result->status == validation::CaseStatus::kErrored) what += ": " + e.result->error;
    std::fprintf(out_, "%s%s: %s\n", kClearLine, e.id.c_str(), what.c_str());
  }
  Draw();
}

void ProgressLine::Tick() {
  std::lock_guard lock(mutex_);
  if (terminal_ && state_.total > 0) Draw();
}

void ProgressLine::Finish() {
  std::lock_guard lock(mutex_);
  if (terminal_ && drawn_) {
    std::fprintf(out_, "%s", kClearLine);
    std::fflush(out_);
  }
  drawn_ = false;
}

void ProgressLine::Draw() {
  std::fprintf(
      out_, "%s%s", kClearLine, FormatProgressStatus(state_, Since(start_), width_).c_str());
  std::fflush(out_);
  drawn_ = true;
}

}  // namespace biofid::reports
