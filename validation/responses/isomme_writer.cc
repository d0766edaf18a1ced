#include "validation/responses/isomme_writer.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include <fmt/format.h>

#include "core/check.h"
#include "core/diagnostics.h"
#include "core/units.h"

namespace biofid::validation {
namespace {

// Samples whose times lie within this fraction of the interval of t0 + k dt are uniform.
constexpr double kUniformTime = 1e-9;

// "<key padded to 28> :<value>", the ISO-MME header line.
std::string Line(std::string key, const std::string& value) {
  key.resize(std::max<size_t>(key.size(), 28), ' ');
  return key + ":" + value + "\n";
}

bool Uniform(const std::vector<double>& t, double* dt) {
  *dt = t[1] - t[0];
  if (!(*dt > 0)) return false;
  for (size_t i = 0; i < t.size(); ++i) {
    if (std::abs(t[i] - (t[0] + static_cast<double>(i) * *dt)) > kUniformTime * *dt) return false;
  }
  return true;
}

std::string Samples(const std::vector<double>& values, double factor) {
  std::string out;
  out.reserve(values.size() * 24);
  for (double v : values) {
    const double shown = v / factor;
    BIOFID_CHECK(std::isfinite(shown)) << "a non-finite sample written to ISO-MME";
    fmt::format_to(std::back_inserter(out), "{}\n", shown);
  }
  return out;
}

std::string Code(size_t number) { return fmt::format("BIOFID{:010d}", number); }

// The files of a test folder are written plainly, not each flushed: the caller puts the whole
// folder in place as one unit (core/atomic_file.h AtomicFolder).
void WritePlainFile(const std::filesystem::path& path, const std::string& text) {
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    ThrowInputError({.file = path.string(),
                     .rule = fmt::format("cannot write the file: {}", std::strerror(errno))});
  }
}

}  // namespace

std::string IsoMmeTestNumber(const std::string& id) {
  std::string out = id;
  for (char& c : out) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  }
  return out;
}

void WriteIsoMmeTest(const std::filesystem::path& dir, const IsoMmeTest& test) {
  BIOFID_CHECK(!test.channels.empty()) << "an ISO-MME test of no channel";
  const std::string& n = test.number;
  WritePlainFile(dir / (n + ".mme"),
                 Line("Data format", "ISO-MME") + Line("Version", "1.6") + Line("Test number", n) +
                     Line("Title", test.title) + Line("Laboratory name", "biofid") +
                     Line("Number of test objects", "1") + Line("Comments", test.comment));
  // an explicit time channel where any channel is not uniformly sampled
  bool all_uniform = true;
  for (const auto& c : test.channels) {
    BIOFID_CHECK(c.signal.size() >= 2) << "channel " << c.name << " has fewer than two samples";
    double dt = 0;
    all_uniform = all_uniform && Uniform(c.signal.time, &dt);
  }
  const std::vector<double>& shared_time = test.channels.front().signal.time;
  bool shared = true;
  for (const auto& c : test.channels) shared = shared && c.signal.time == shared_time;
  BIOFID_CHECK(all_uniform || shared)
      << "non-uniform channels on different times: one explicit time channel cannot serve them";
  std::string list = Line("Instrumentation standard", "NOVALUE");
  std::vector<std::string> files;
  // codes follow the file numbers: the time channel, when there is one, is 1
  const size_t shift = all_uniform ? 1 : 2;
  const std::string time_code = Code(1);
  if (!all_uniform) {
    files.push_back(Line("Name of the channel", "time") + Line("Channel code", time_code) +
                    Line("Laboratory channel code", "time") +
                    Line("Reference channel", "implicit") +
                    Line("Reference channel name", "NOVALUE") + Line("Unit", "s") +
                    Line("Number of samples", std::to_string(shared_time.size())) +
                    Line("Data source", "calculation") + Samples(shared_time, 1.0));
  }
  for (size_t i = 0; i < test.channels.size(); ++i) {
    const IsoMmeChannel& c = test.channels[i];
    const UnitParse unit = ParseUnit(c.unit, c.signal.dimension);
    BIOFID_CHECK(unit.ok()) << "channel " << c.name << ": unit '" << c.unit << "': " << unit.error;
    std::string text = Line("Name of the channel", c.name) + Line("Channel code", Code(i + shift)) +
                       Line("Laboratory channel code", c.name);
    double dt = 0;
    if (all_uniform && Uniform(c.signal.time, &dt)) {
      text += Line("Reference channel", "implicit") + Line("Reference channel name", "NOVALUE") +
              Line("Unit", c.unit) +
              Line("Time of first sample", fmt::format("{}", c.signal.time[0])) +
              Line("Sampling interval", fmt::format("{}", dt));
    } else {
      text += Line("Reference channel", "explicit") + Line("Reference channel name", time_code) +
              Line("Unit", c.unit);
    }
    text += Line("Number of samples", std::to_string(c.signal.size())) +
            Line("Data source", "calculation") + Samples(c.signal.value, unit.unit->factor);
    files.push_back(std::move(text));
  }
  list += Line("Number of channels", std::to_string(files.size()));
  for (size_t k = 0; k < files.size(); ++k) {
    const size_t number = k + 1;  // ISO-MME numbers channels from 001; a time channel is first
    const std::string name =
        all_uniform ? test.channels[k].name : (k == 0 ? "time" : test.channels[k - 1].name);
    list += Line(fmt::format("Name of channel {:03d}", number), Code(number) + " / " + name);
    WritePlainFile(dir / "Channel" / fmt::format("{}.{:03d}", n, number), files[k]);
  }
  WritePlainFile(dir / "Channel" / (n + ".chn"), list);
}

}  // namespace biofid::validation
