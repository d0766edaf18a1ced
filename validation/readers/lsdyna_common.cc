#include "validation/readers/lsdyna_common.h"

#include <fmt/format.h>

#include "validation/readers/text_scan.h"

namespace biofid::readers {

Legend ReadLegend(std::string_view text) {
  Legend legend;
  const size_t begin = text.find("{BEGIN LEGEND");
  if (begin == std::string_view::npos) return legend;
  const size_t end = text.find("{END LEGEND", begin);
  const std::string_view block =
      text.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin);
  LineReader lines(block);
  std::string_view line;
  lines.Next(&line);  // {BEGIN LEGEND}
  while (lines.Next(&line)) {
    const char* p = line.data();
    const char* e = line.data() + line.size();
    long long id = 0;
    const char* after = ScanInteger(p, e, &id);
    if (after == nullptr) continue;  // " Entity #        Title"
    const std::string_view title =
        TrimView(std::string_view(after, static_cast<size_t>(e - after)));
    if (!title.empty()) legend[std::to_string(id)] = std::string(title);
  }
  return legend;
}

void ApplyLegend(const Legend& legend, ChannelTable* table) {
  if (legend.empty()) return;
  for (RawChannel& c : table->channels) {
    const auto it = legend.find(c.entity);
    if (it != legend.end()) c.entity_title = it->second;
  }
}

std::string_view DropPartialLastLine(std::string_view text, ChannelTable* table) {
  if (text.empty() || text.back() == '\n') return text;
  const size_t last_newline = text.rfind('\n');
  const std::string_view kept = last_newline == std::string_view::npos
                                    ? std::string_view()
                                    : text.substr(0, last_newline + 1);
  int line = 1;
  for (char c : kept) line += c == '\n';
  table->truncated = true;
  table->AddWarning(line,
                    "the file ends in the middle of this line (the run stopped while writing "
                    "it); the line is not read",
                    "data up to the last complete record are kept");
  return kept;
}

void RequireSomeData(const ChannelTable& table, std::string_view rule, std::string_view fix) {
  if (!table.channels.empty()) return;
  if (!table.warnings.empty()) {
    ThrowInputError({.file = table.file,
                     .line = table.warnings.back().line,
                     .rule = "the file ends before its first complete record",
                     .fix = std::string(fix)});
  }
  ThrowInputError({.file = table.file, .rule = std::string(rule), .fix = std::string(fix)});
}

void WarnIncompleteRecord(ChannelTable* table, int line, std::string_view what) {
  table->truncated = true;
  table->AddWarning(line,
                    fmt::format("the file ends inside {} (a run that stopped early); that "
                                "record is dropped, the complete ones before it are kept",
                                what));
}

}  // namespace biofid::readers
