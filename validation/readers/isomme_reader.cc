#include "validation/readers/isomme_reader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "validation/readers/channel_builder.h"
#include "validation/readers/text_scan.h"

namespace biofid::readers {
namespace {

namespace fs = std::filesystem;

// A channel file as read, before its time is known.
struct ChannelFile {
  std::string file;
  std::map<std::string, std::string> header;  // name -> value (trimmed), first occurrence
  std::map<std::string, int> header_line;
  std::vector<double> samples;  // NaN marks NOVALUE
  int first_data_line = 0;
  int declared = -1;  // "Number of samples"
  bool short_read = false;
  int cut_line = 0;  // a last line without '\n', not read

  std::optional<std::string> Get(const std::string& key) const {
    const auto it = header.find(key);
    if (it == header.end() || it->second.empty() || EqualsNoCase(it->second, "NOVALUE")) {
      return std::nullopt;
    }
    return it->second;
  }
  int LineOf(const std::string& key) const {
    const auto it = header_line.find(key);
    return it == header_line.end() ? 0 : it->second;
  }
};

bool IsNoValue(std::string_view s) { return EqualsNoCase(s, "NOVALUE"); }

std::string Require(const ChannelFile& c, const std::string& key) {
  const auto v = c.Get(key);
  if (!v) {
    FailAt(c.file,
           0,
           fmt::format("the channel file has no '{}' line", key),
           "",
           "an ISO-MME channel file names its channel code, unit and number of samples");
  }
  return *v;
}

double RequireNumber(const ChannelFile& c, const std::string& key) {
  const std::string text = Require(c, key);
  double v = 0.0;
  if (!ParseNumber(text, &v) || !std::isfinite(v)) {
    FailAt(c.file, c.LineOf(key), fmt::format("'{}' must be a finite number", key), text);
  }
  return v;
}

ChannelFile ParseChannelFile(std::string_view text, std::string name) {
  ChannelFile c;
  c.file = std::move(name);
  LineReader lines(text);
  std::string_view line;
  // Header: every line with a ':' up to the first sample.
  while (lines.Next(&line)) {
    const std::string_view trimmed = TrimView(line);
    if (trimmed.empty()) continue;
    const size_t colon = line.find(':');
    double probe = 0.0;
    if (colon == std::string_view::npos || ParseNumber(trimmed, &probe) || IsNoValue(trimmed)) {
      lines.Unread();
      break;
    }
    const std::string key(TrimView(line.substr(0, colon)));
    const std::string value(TrimView(line.substr(colon + 1)));
    if (c.header.emplace(key, value).second) c.header_line.emplace(key, lines.line_number());
  }
  const std::string count_text = Require(c, "Number of samples");
  double count = 0.0;
  if (!ParseNumber(count_text, &count) || count < 0 || count != std::floor(count) || count > 1e9) {
    FailAt(c.file,
           c.LineOf("Number of samples"),
           "'Number of samples' must be a whole number >= 0",
           count_text);
  }
  c.declared = static_cast<int>(count);
  // a header may declare more than the file can hold: reserve no more than it could
  c.samples.reserve(std::min(static_cast<size_t>(c.declared), text.size() / 2 + 1));
  bool last_complete = true;
  while (lines.Next(&line)) {
    const std::string_view trimmed = TrimView(line);
    if (trimmed.empty()) continue;
    if (c.first_data_line == 0) c.first_data_line = lines.line_number();
    last_complete = lines.line_complete();
    // A last line without its '\n' may be cut inside its number ("1.906760E+01" -> "1.906"):
    // it is not read, and the short read is reported.
    if (!last_complete) {
      c.cut_line = lines.line_number();
      break;
    }
    double v = 0.0;
    if (IsNoValue(trimmed)) {
      v = std::nan("");
    } else if (!ParseNumber(trimmed, &v)) {
      FailAt(c.file,
             lines.line_number(),
             fmt::format("sample {}: expected a number or NOVALUE", c.samples.size() + 1),
             std::string(trimmed));
    } else if (!std::isfinite(v)) {
      FailAt(c.file,
             lines.line_number(),
             fmt::format("sample {}: must be a finite number (NaN and infinity are not data; "
                         "ISO-MME writes NOVALUE for a missing sample)",
                         c.samples.size() + 1),
             std::string(trimmed));
    }
    if (static_cast<int>(c.samples.size()) == c.declared) {
      FailAt(c.file,
             lines.line_number(),
             fmt::format("more samples than 'Number of samples' = {}", c.declared),
             std::string(trimmed));
    }
    c.samples.push_back(v);
  }
  if (static_cast<int>(c.samples.size()) < c.declared || c.cut_line > 0) c.short_read = true;
  return c;
}

// Turns a parsed file into its channel, with `time` (implicit when null).
void AddChannel(const ChannelFile& c,
                const std::vector<double>* explicit_time,
                const std::string& time_unit,
                ChannelTable* table) {
  RawChannel raw;
  raw.entity = Require(c, "Channel code");
  raw.entity_title = c.Get("Name of the channel").value_or("");
  raw.unit = c.Get("Unit").value_or("");
  raw.time_unit = time_unit;
  raw.file = c.file;
  raw.line = c.first_data_line;
  if (c.short_read) {
    table->truncated = true;
    table->warnings.push_back(
        {.file = c.file,
         .line = c.first_data_line,
         .rule = fmt::format("the file holds {} of the {} samples its header declares (a copy "
                             "cut short?){}; the samples it holds are kept",
                             c.samples.size(),
                             c.declared,
                             c.cut_line > 0 ? fmt::format("; its last line ({}) has no line end "
                                                          "and is not read",
                                                          c.cut_line)
                                            : "")});
  }
  double t0 = 0.0, dt = 0.0;
  if (explicit_time == nullptr) {
    t0 = RequireNumber(c, "Time of first sample");
    dt = RequireNumber(c, "Sampling interval");
    if (!(dt > 0.0)) {
      FailAt(c.file,
             c.LineOf("Sampling interval"),
             "'Sampling interval' must be > 0",
             Require(c, "Sampling interval"));
    }
  } else if (explicit_time->size() < c.samples.size()) {
    FailAt(c.file,
           c.first_data_line,
           fmt::format("the time reference holds {} samples, this channel {}",
                       explicit_time->size(),
                       c.samples.size()));
  }
  size_t missing = 0;
  raw.time.reserve(c.samples.size());
  raw.value.reserve(c.samples.size());
  for (size_t i = 0; i < c.samples.size(); ++i) {
    // computed, not accumulated: no drift over long channels
    const double t = explicit_time ? (*explicit_time)[i] : t0 + static_cast<double>(i) * dt;
    if (std::isnan(c.samples[i])) {
      ++missing;
      continue;
    }
    if (!std::isfinite(t) || (!raw.time.empty() && !(t > raw.time.back()))) {
      FailAt(c.file,
             c.first_data_line + static_cast<int>(i),
             fmt::format("sample {}: time {} does not increase", i + 1, t));
    }
    raw.time.push_back(t);
    raw.value.push_back(c.samples[i]);
  }
  if (missing > 0) {
    table->warnings.push_back(
        {.file = c.file,
         .line = c.first_data_line,
         .rule = fmt::format("{} of {} samples are NOVALUE; they are left out (with their "
                             "times), the channel is no longer uniformly sampled there",
                             missing,
                             c.samples.size())});
  }
  table->channels.push_back(std::move(raw));
}

bool IsExplicit(const ChannelFile& c) {
  const auto ref = c.Get("Reference channel");
  return ref && EqualsNoCase(*ref, "explicit");
}

// Channel files next to `dir`/<stem>.NNN, in number order.
std::vector<fs::path> ChannelFilesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string ext = entry.path().extension().string();
    if (ext.size() == 4 &&
        std::all_of(ext.begin() + 1, ext.end(), [](char ch) { return ch >= '0' && ch <= '9'; })) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Builds the table of `files` (parsed), resolving explicit time references among them.
ChannelTable Assemble(std::vector<ChannelFile> files,
                      std::string table_file,
                      const std::vector<size_t>& wanted) {
  ChannelTable table{.file = std::move(table_file), .format = "iso-mme"};
  std::map<std::string, size_t> by_code;
  for (size_t i = 0; i < files.size(); ++i) {
    if (const auto code = files[i].Get("Channel code")) by_code.emplace(*code, i);
  }
  std::vector<std::string> references;
  for (const ChannelFile& c : files) {
    if (IsExplicit(c)) references.push_back(c.Get("Reference channel name").value_or(""));
  }
  for (size_t i : wanted) {
    const ChannelFile& c = files[i];
    // A time channel without its own sampling is only the others' time, not a channel.
    const std::string code = c.Get("Channel code").value_or("");
    const bool is_reference =
        std::find(references.begin(), references.end(), code) != references.end();
    if (is_reference && !IsExplicit(c) &&
        (!c.Get("Time of first sample") || !c.Get("Sampling interval"))) {
      continue;
    }
    if (!IsExplicit(c)) {
      AddChannel(c, nullptr, "s", &table);
      continue;
    }
    const auto ref = c.Get("Reference channel name");
    if (!ref) {
      FailAt(c.file,
             c.LineOf("Reference channel"),
             "'Reference channel' is explicit but 'Reference channel name' names no channel");
    }
    const auto it = by_code.find(*ref);
    if (it == by_code.end() || it->second == i) {
      std::vector<std::string> codes;
      for (const auto& [known, index] : by_code) codes.push_back(known);
      const std::string guess = DidYouMean(*ref, codes);
      FailAt(
          c.file,
          c.LineOf("Reference channel name"),
          "the explicit time reference is not a channel of this test",
          *ref,
          guess.empty() ? "read the whole test folder" : fmt::format("did you mean '{}'?", guess));
    }
    const ChannelFile& time_channel = files[it->second];
    if (std::any_of(time_channel.samples.begin(), time_channel.samples.end(), [](double v) {
          return std::isnan(v);
        })) {
      FailAt(time_channel.file,
             time_channel.first_data_line,
             "a time reference channel must not hold NOVALUE samples");
    }
    AddChannel(c, &time_channel.samples, time_channel.Get("Unit").value_or("s"), &table);
  }
  return table;
}

}  // namespace

ChannelTable ReadIsoMmeChannelText(std::string_view text, std::string name) {
  std::vector<ChannelFile> files;
  files.push_back(ParseChannelFile(text, name));
  if (IsExplicit(files.front())) {
    FailAt(files.front().file,
           files.front().LineOf("Reference channel"),
           "the channel's time is explicit (another channel of the test); it cannot be read "
           "alone",
           "",
           "read the test folder or the channel file within it");
  }
  return Assemble(std::move(files), std::move(name), {0});
}

ChannelTable ReadIsoMmeChannelFile(const fs::path& path) {
  std::vector<ChannelFile> files;
  files.push_back(ParseChannelFile(ReadWholeFile(path), path.string()));
  if (IsExplicit(files.front())) {
    for (const fs::path& sibling : ChannelFilesIn(path.parent_path())) {
      if (sibling == path) continue;
      files.push_back(ParseChannelFile(ReadWholeFile(sibling), sibling.string()));
    }
  }
  return Assemble(std::move(files), path.string(), {0});
}

ChannelTable ReadIsoMmeTest(const fs::path& path) {
  std::error_code ec;
  fs::path dir = path;
  if (!fs::is_directory(path, ec)) dir = path.parent_path();
  if (!fs::is_directory(dir, ec)) {
    FailAt(path.string(),
           0,
           "no such test folder",
           "",
           "name the ISO-MME test folder or its .mme file");
  }
  std::vector<fs::path> mme;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (EqualsNoCase(entry.path().extension().string(), ".mme")) mme.push_back(entry.path());
  }
  if (mme.empty()) {
    FailAt(dir.string(),
           0,
           "the folder holds no .mme test file",
           "",
           "an ISO-MME test folder holds <test>.mme and Channel/<test>.chn");
  }
  const fs::path channel_dir = dir / "Channel";
  std::vector<fs::path> chn;
  for (const auto& entry : fs::directory_iterator(channel_dir, ec)) {
    if (EqualsNoCase(entry.path().extension().string(), ".chn")) chn.push_back(entry.path());
  }
  if (chn.size() != 1) {
    FailAt(channel_dir.string(),
           0,
           chn.empty() ? "no channel list (.chn) in the Channel folder"
                       : "more than one channel list (.chn) in the Channel folder");
  }
  // The channel list: "Name of channel 001 :11HEAD0000H3ACXP / Head CG X acceleration".
  const std::string list_text = ReadWholeFile(chn.front());
  LineReader lines(list_text);
  std::string_view line;
  std::vector<std::pair<int, int>> listed;  // channel number, line
  int declared = -1;
  while (lines.Next(&line)) {
    const size_t colon = line.find(':');
    if (colon == std::string_view::npos) continue;
    const std::string_view key = TrimView(line.substr(0, colon));
    if (key == "Number of channels") {
      double n = 0.0;
      if (ParseNumber(TrimView(line.substr(colon + 1)), &n)) declared = static_cast<int>(n);
    } else if (key.substr(0, 16) == "Name of channel ") {
      long long number = 0;
      const std::string_view digits = key.substr(16);
      if (ScanInteger(digits.data(), digits.data() + digits.size(), &number) == nullptr ||
          number < 1 || number > 999) {
        FailAt(chn.front().string(),
               lines.line_number(),
               "expected 'Name of channel NNN'",
               std::string(key));
      }
      listed.emplace_back(static_cast<int>(number), lines.line_number());
    }
  }
  if (declared >= 0 && declared != static_cast<int>(listed.size())) {
    FailAt(chn.front().string(),
           0,
           fmt::format(
               "'Number of channels' is {} but {} channels are listed", declared, listed.size()));
  }
  std::vector<ChannelFile> files;
  std::vector<size_t> wanted;
  const std::string stem = chn.front().stem().string();
  for (const auto& [number, list_line] : listed) {
    const fs::path file = channel_dir / fmt::format("{}.{:03d}", stem, number);
    if (!fs::exists(file, ec)) {
      FailAt(chn.front().string(),
             list_line,
             fmt::format("channel {:03d} is listed but its file is missing", number),
             file.filename().string());
    }
    wanted.push_back(files.size());
    files.push_back(ParseChannelFile(ReadWholeFile(file), file.string()));
  }
  return Assemble(std::move(files), dir.string(), wanted);
}

ChannelTable ReadIsoMme(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec) || EqualsNoCase(path.extension().string(), ".mme")) {
    return ReadIsoMmeTest(path);
  }
  return ReadIsoMmeChannelFile(path);
}

}  // namespace biofid::readers
