#include "validation/responses/response_set_writer.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/check.h"
#include "core/diagnostics.h"
#include "validation/responses/isomme_writer.h"

namespace biofid::validation {
namespace {

namespace fs = std::filesystem;

void WriteText(const fs::path& path, const std::string& text) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    ThrowInputError({.file = path.string(),
                     .rule = fmt::format("cannot write the file: {}", std::strerror(errno))});
  }
}

// One CSV of the test's channels: a shared time column, or a (time, value) pair per channel.
std::string CsvText(const std::vector<std::pair<const Channel*, const Signal*>>& channels) {
  bool shared = true;
  for (const auto& [c, s] : channels) shared = shared && s->time == channels.front().second->time;
  std::vector<std::vector<double>> columns;
  std::vector<std::string> header;
  for (const auto& [c, s] : channels) {
    const double factor = ParseUnit(c->unit, s->dimension).unit->factor;  // the catalog checks it
    if (!shared || columns.empty()) {
      header.push_back(shared ? "time [s]" : fmt::format("{}_time [s]", c->name));
      columns.push_back(s->time);
    }
    header.push_back(fmt::format("{} [{}]", c->name, c->unit));
    std::vector<double> v(s->value.size());
    for (size_t i = 0; i < v.size(); ++i) v[i] = s->value[i] / factor;
    columns.push_back(std::move(v));
  }
  std::string out;
  for (size_t j = 0; j < header.size(); ++j) out += (j ? "," : "") + header[j];
  out += "\n";
  size_t rows = 0;
  for (const auto& c : columns) rows = std::max(rows, c.size());
  for (size_t i = 0; i < rows; ++i) {
    for (size_t j = 0; j < columns.size(); ++j) {
      if (j) out += ',';
      if (i < columns[j].size()) fmt::format_to(std::back_inserter(out), "{}", columns[j][i]);
    }
    out += "\n";
  }
  return out;
}

}  // namespace

const std::vector<std::string>& ExportFormats() {
  static const std::vector<std::string> formats = {"iso-mme", "csv"};
  return formats;
}

ResponseSetWriter::ResponseSetWriter(fs::path dir, std::string format, ModelIdentity model)
    : dir_(std::move(dir)), format_(std::move(format)), model_(std::move(model)) {
  const auto& formats = ExportFormats();
  if (std::find(formats.begin(), formats.end(), format_) == formats.end()) {
    const std::string guess = DidYouMean(format_, formats);
    ThrowInputError(
        {.key = "--format",
         .value = format_,
         .rule = "is not a format biofid writes responses in",
         .fix = fmt::format("{}formats: {}",
                            guess.empty() ? "" : fmt::format("did you mean '{}'? ", guess),
                            fmt::join(formats, ", "))});
  }
  CheckWritableFolder(dir_.has_parent_path() ? dir_.parent_path() : fs::path("."));
  folder_ = std::make_unique<AtomicFolder>(dir_);
}

void ResponseSetWriter::Add(const LoadedTestCase& test, const Responses& responses) {
  if (responses.status != Responses::Status::kOk) return;
  try {
    Write(test, responses);
  } catch (const InputError& e) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = e;
  }
}

void ResponseSetWriter::Write(const LoadedTestCase& test, const Responses& responses) {
  std::vector<std::pair<const Channel*, const Signal*>> channels;
  for (size_t i = 0; i < test.spec.channels.size() && i < responses.channels.size(); ++i) {
    if (responses.channels[i].size() < 2) continue;  // a channel the source left out
    channels.emplace_back(&test.spec.channels[i], &responses.channels[i]);
  }
  if (channels.empty()) return;
  const std::string number = IsoMmeTestNumber(test.spec.id);
  Written w;
  if (format_ == "iso-mme") {
    IsoMmeTest t{
        .number = number,
        .title = test.spec.title,
        .comment = fmt::format(
            "{} {}: responses of catalog test {}", model_.name, model_.version, test.spec.id),
        .channels = {}};
    for (const auto& [c, s] : channels) {
      t.channels.push_back({.name = c->name, .unit = c->unit, .signal = *s});
      w.channels.emplace_back(c->name, c->name);
    }
    WriteIsoMmeTest(folder_->staging() / number, t);
    w.file = number;
  } else {
    for (const auto& [c, s] : channels) w.channels.emplace_back(c->name, c->name);
    w.file = number + ".csv";
    WriteText(folder_->staging() / w.file, CsvText(channels));
  }
  std::lock_guard lock(mutex_);
  written_[test.spec.id] = std::move(w);
}

size_t ResponseSetWriter::Commit() {
  if (error_) throw *error_;
  YAML::Emitter y;
  y << YAML::Comment(
      "A response set (docs/responses-format.md), written by biofid: rate it with\n"
      "biofid rate --responses " +
      dir_.filename().string() + " --out OUT");
  y << YAML::BeginMap;
  y << YAML::Key << "model" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << model_.name;
  y << YAML::Key << "version" << YAML::Value << YAML::DoubleQuoted << model_.version;
  y << YAML::Key << "description" << YAML::Value << model_.description;
  y << YAML::EndMap;
  y << YAML::Key << "format" << YAML::Value << format_;
  y << YAML::Key << "tests" << YAML::Value << YAML::BeginMap;
  for (const auto& [id, w] : written_) {
    y << YAML::Key << id << YAML::Value << YAML::BeginMap;
    y << YAML::Key << "file" << YAML::Value << w.file;
    y << YAML::Key << "channels" << YAML::Value << YAML::BeginMap;
    for (const auto& [channel, entity] : w.channels) {
      y << YAML::Key << channel << YAML::Value << YAML::Flow << YAML::BeginMap;
      y << YAML::Key << "entity" << YAML::Value << entity << YAML::EndMap;
    }
    y << YAML::EndMap << YAML::EndMap;
  }
  y << YAML::EndMap << YAML::EndMap;
  BIOFID_CHECK(y.good()) << "responses.yaml: " << y.GetLastError();
  WriteText(folder_->staging() / "responses.yaml", std::string(y.c_str()) + "\n");
  folder_->Commit();
  return written_.size();
}

Responses ExportingSource::Get(const LoadedTestCase& test) const {
  Responses r = inner_.Get(test);
  writer_->Add(test, r);
  return r;
}

}  // namespace biofid::validation
