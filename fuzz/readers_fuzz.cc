// Every reader of other solvers' result files (validation/readers/formats.h). The input's first
// line names the format (fuzz/seeds/readers/ has one sample of each); the rest is the file.
#include "fuzz/harness.h"
#include "validation/readers/formats.h"

BIOFID_FUZZ_HARNESS(readers) {
  using namespace biofid;
  const size_t eol = text.find('\n');
  if (eol == std::string_view::npos) return;
  const std::string_view name = text.substr(0, eol);
  for (const readers::Format& format : readers::AllFormats()) {
    if (format.name != name) continue;
    const readers::ChannelTable t = format.read_text(text.substr(eol + 1), "input");
    Diagnostics diag;
    if (!t.channels.empty()) t.Find(t.channels.front().entity, t.channels.front().component, &diag);
    t.Find("no such entity", "", &diag);
  }
}
