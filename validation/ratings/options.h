// Rating options as they arrive from the catalog or the command line: key -> text value, read
// strictly into a method's options struct through its `Serialize(Archive*)` visitor (the same
// visitor core/yaml_archive.h reads from YAML), and written back as canonical text for the
// parameter hash.
//
//   OptionMap given{{"k_z", "2"}, {"a_0", "0.05"}};
//   Diagnostics diag;
//   Iso18571Options o = ReadOptions<Iso18571Options>(given, "iso18571", "catalog/x.yaml", &diag);
//   diag.ThrowIfAny();           // unknown keys, bad numbers, out-of-range values
//   std::string text = CanonicalOptions(o);  // "a_0=0.05\nb_0=0.5\n..."
//
// Unknown keys are errors with a "did you mean"; numbers are finite; a Field with a unit takes
// "<number> <unit>" and stores SI; a bare number is accepted for dimensionless fields.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <type_traits>

#include <fmt/format.h>

#include "core/diagnostics.h"
#include "core/field.h"

namespace biofid::validation {

using OptionMap = std::map<std::string, std::string>;

class OptionMapReader {
 public:
  OptionMapReader(const OptionMap& values,
                  std::string method,
                  std::string origin,
                  Diagnostics* diag)
      : values_(values), method_(std::move(method)), origin_(std::move(origin)), diag_(diag) {}

  template <class T>
  void Visit(const char* key, T* value, const Field& field = {}) {
    visited_.insert(key);
    const auto it = values_.find(key);
    if (it == values_.end()) return;  // options keep their defaults
    if constexpr (IsOptional<T>::value) {
      typename T::value_type v{};
      if (Read(key, it->second, &v, field)) *value = v;
    } else {
      Read(key, it->second, value, field);
    }
  }

  // Reports keys that no Visit() asked for.
  void Finish();

 private:
  bool Read(const char* key, const std::string& text, double* value, const Field& field);
  bool Read(const char* key, const std::string& text, int* value, const Field& field);
  bool Read(const char* key, const std::string& text, bool* value, const Field& field);
  bool Read(const char* key, const std::string& text, std::string* value, const Field& field);
  void Report(const std::string& key,
              const std::string& value,
              const std::string& rule,
              const std::string& fix = "");
  void CheckBounds(const char* key, const std::string& text, double si, const Field& field);

  const OptionMap& values_;
  std::string method_;
  std::string origin_;
  Diagnostics* diag_;
  std::set<std::string> visited_;
};

class CanonicalWriter {
 public:
  template <class T>
  void Visit(const char* key, T* value, const Field& = {}) {
    if constexpr (IsOptional<T>::value) {
      if (value->has_value())
        Write(key, **value);
      else
        text_ += fmt::format("{}=default\n", key);
    } else {
      Write(key, *value);
    }
  }
  const std::string& text() const { return text_; }

 private:
  void Write(const char* key, double v) { text_ += fmt::format("{}={}\n", key, v); }
  void Write(const char* key, int v) { text_ += fmt::format("{}={}\n", key, v); }
  void Write(const char* key, bool v) { text_ += fmt::format("{}={}\n", key, v); }
  void Write(const char* key, const std::string& v) { text_ += fmt::format("{}={}\n", key, v); }
  std::string text_;
};

template <class T>
T ReadOptions(const OptionMap& values,
              const std::string& method,
              const std::string& origin,
              Diagnostics* diag) {
  T options{};
  OptionMapReader reader(values, method, origin, diag);
  options.Serialize(&reader);
  reader.Finish();
  return options;
}

// Every option of `options` as "key=value" lines in declaration order (doubles in the shortest
// form that reads back to the same value).
template <class T>
std::string CanonicalOptions(T options) {
  CanonicalWriter writer;
  options.Serialize(&writer);
  return writer.text();
}

}  // namespace biofid::validation
