#include "validation/readers/split_run.h"

#include <algorithm>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "validation/readers/channel_builder.h"

namespace biofid::readers {

ChannelTable JoinParts(std::vector<ChannelTable> parts) {
  if (parts.empty()) ThrowInputError({.rule = "a split run needs at least one file"});
  ChannelTable joined;
  joined.file = parts.front().file;
  joined.format = parts.front().format;
  std::map<std::pair<std::string, std::string>, size_t> index;
  for (size_t p = 0; p < parts.size(); ++p) {
    ChannelTable& part = parts[p];
    if (part.format != joined.format) {
      ThrowInputError({.file = part.file,
                       .rule = fmt::format("a split run's parts must share one format: '{}' "
                                           "after '{}'",
                                           part.format,
                                           joined.format)});
    }
    for (Diagnostic& w : part.warnings) joined.warnings.push_back(std::move(w));
    // an earlier part cut short is what a restart continues; the last part's end counts
    joined.truncated = part.truncated;
    size_t overlapping = 0;       // channels of this part that start before the earlier ended
    size_t replaced_samples = 0;  // earlier samples they replace
    double restart_time = std::numeric_limits<double>::infinity();
    if (p > 0) joined.file += " + " + part.file;
    for (RawChannel& c : part.channels) {
      const auto key = std::make_pair(c.entity, c.component);
      const auto it = index.find(key);
      if (it == index.end()) {
        index.emplace(key, joined.channels.size());
        joined.channels.push_back(std::move(c));
        continue;
      }
      RawChannel& into = joined.channels[it->second];
      if (into.unit != c.unit || into.time_unit != c.time_unit) {
        FailAt(c.file,
               c.line,
               fmt::format("{}: unit '{}' (time '{}') here, '{}' (time '{}') in {}",
                           c.label(),
                           c.unit,
                           c.time_unit,
                           into.unit,
                           into.time_unit,
                           into.file));
      }
      if (c.time.empty()) continue;
      if (!into.time.empty() && c.time.front() <= into.time.back()) {
        const auto from = std::lower_bound(into.time.begin(), into.time.end(), c.time.front());
        const size_t keep = static_cast<size_t>(from - into.time.begin());
        replaced_samples += into.time.size() - keep;
        ++overlapping;
        restart_time = std::min(restart_time, c.time.front());
        into.time.resize(keep);
        into.value.resize(keep);
      }
      if (into.entity_title.empty()) into.entity_title = c.entity_title;
      into.time.insert(into.time.end(), c.time.begin(), c.time.end());
      into.value.insert(into.value.end(), c.value.begin(), c.value.end());
    }
    if (overlapping > 0) {
      joined.warnings.push_back(
          {.file = part.file,
           .rule = fmt::format("this part starts (at time {}) before the earlier part(s) ended: "
                               "for {} channel(s), {} earlier sample(s) from that time on are "
                               "replaced by this part's (a restart)",
                               restart_time,
                               overlapping,
                               replaced_samples)});
    }
  }
  return joined;
}

}  // namespace biofid::readers
