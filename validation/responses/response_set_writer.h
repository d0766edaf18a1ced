// ResponseSetWriter: responses written as a response set — a folder with responses.yaml and
// the result files it names, in a reader's format — so that `biofid rate` reads back exactly
// what was written. `biofid run --export-responses DIR` writes the built-in solver's responses
// so (ExportingSource), and an external solver's fake (the next step) will write its outputs so.
//
//   ResponseSetWriter writer("out/responses", "iso-mme", model);   // checks the folder first
//   ExportingSource exporting(solver, &writer);
//   Runner(catalog).Run(options, exporting);                       // each test as it finishes
//   writer.Commit();                                                // responses.yaml, then swap
//
// Formats: "iso-mme" (one ISO-MME test folder per test, isomme_writer.h) and "csv" (one CSV
// per test: a time column in s, or a (time, value) pair per channel where times differ, with
// each channel's catalog unit in its header). Values are written in the catalog's display
// units, in the shortest form that reads back to the same double. The folder is built in a
// staging folder and put in place whole by Commit (core/atomic_file.h); without Commit nothing
// changes. A test whose responses could not be had (a failed simulation) is not written: rated,
// it is then "not run".
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "core/atomic_file.h"
#include "core/diagnostics.h"
#include "validation/loader/catalog.h"
#include "validation/runner/response_source.h"

namespace biofid::validation {

// The formats ResponseSetWriter writes.
const std::vector<std::string>& ExportFormats();

class ResponseSetWriter {
 public:
  // InputError when `format` is not one of ExportFormats() or `dir` cannot be written.
  ResponseSetWriter(std::filesystem::path dir, std::string format, ModelIdentity model);
  // Thread-safe: writes the test's files into the staging folder. Responses not kOk are skipped.
  // A write that fails (a full disk) is kept for Commit, so that the run goes on.
  void Add(const LoadedTestCase& test, const Responses& responses);
  // Writes responses.yaml and puts the folder in place; rethrows the first failed write (then
  // nothing is put in place). Returns the number of tests written.
  size_t Commit();

  const std::filesystem::path& dir() const { return dir_; }

 private:
  void Write(const LoadedTestCase& test, const Responses& responses);

  std::filesystem::path dir_;
  std::string format_;
  ModelIdentity model_;
  std::unique_ptr<AtomicFolder> folder_;
  std::mutex mutex_;
  // per test id: the file (relative) and its channels' entities, for responses.yaml
  struct Written {
    std::string file;
    std::vector<std::pair<std::string, std::string>> channels;  // catalog channel, entity
  };
  std::map<std::string, Written> written_;
  std::optional<InputError> error_;  // the first failed write
};

// A source that hands out another source's responses and writes each test's to a writer.
class ExportingSource final : public ResponseSource {
 public:
  ExportingSource(const ResponseSource& inner, ResponseSetWriter* writer)
      : inner_(inner), writer_(writer) {}
  const ModelIdentity& model() const override { return inner_.model(); }
  void Prepare(const std::vector<const LoadedTestCase*>& tests) const override {
    inner_.Prepare(tests);
  }
  Responses Get(const LoadedTestCase& test) const override;

 private:
  const ResponseSource& inner_;
  ResponseSetWriter* writer_;
};

}  // namespace biofid::validation
