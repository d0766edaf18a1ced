// The readers' common result: a file's channels, named the way the file names them.
//
// Every reader (CSV, ISO-MME, LS-DYNA ASCII, Dynasaur, OpenRadioss; see formats.h) turns a
// file into a ChannelTable of RawChannels. A channel is addressed by entity and component as
// the file has them: an LS-DYNA node id and "x_acceleration", a contact id (or its title) and
// "surfa_x_force", an ISO-MME channel code, a CSV column header, a Dynasaur object and channel.
// Values stay in the file's units; the unit strings are the file's own (empty where the file
// states none, as in LS-DYNA ASCII, whose units are the model's). Converting to SI, choosing
// signs and offsets is the response set's job (core/units.h), not the reader's.
//
//   ChannelTable table = ReadChannels("run/nodout", "lsdyna-nodout");
//   Diagnostics diag;
//   const RawChannel* head = table.Find("HEAD_CG", "x_acceleration", &diag);
//   if (head == nullptr) diag.ThrowIfAny();  // names the file, what was asked, did-you-mean
//   for (const Diagnostic& w : table.warnings) std::cerr << w.Format() << "\n";
//
// Invariants every reader keeps: time and value have the same length, every number is finite,
// time strictly increases within a channel.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostics.h"

namespace biofid::readers {

struct RawChannel {
  std::string entity;         // id or name as the file writes it, e.g. "1001", "11HEAD0000H3ACXP"
  std::string entity_title;   // a second name the file gives the entity (LS-DYNA legend), or ""
  std::string component;      // e.g. "x_displacement", "resultant_force"; "" if one per entity
  std::string unit;           // as the file states it, e.g. "kN", "g"; "" when it states none
  std::string time_unit;      // as the file states it, e.g. "ms", "s"; "" when it states none
  std::vector<double> time;   // in time_unit (or the model's), strictly increasing
  std::vector<double> value;  // in unit (or the model's), same length as time
  std::string file;           // where the channel's data start ...
  int line = 0;               // ... (1-based; 0 when unknown)

  size_t size() const { return time.size(); }
  // "file:line", for messages.
  std::string where() const;
  // "entity/component" (or "entity" when the component is empty).
  std::string label() const;
};

struct ChannelTable {
  std::string file;    // the file (or folder) read
  std::string format;  // registry name, e.g. "lsdyna-nodout"
  std::vector<RawChannel> channels;
  std::vector<Diagnostic> warnings;  // things the user must see that did not stop the read
  // the file ends inside a record or holds fewer samples than it declares (a run that stopped
  // early, a copy cut short): what was read is a prefix, the warnings say where it stops
  bool truncated = false;

  // The channel of `entity` (matched against entity or entity_title) and `component`; nullptr
  // after adding one diagnostic to `diag` that names the file, what was asked, the rule broken,
  // and a "did you mean" or the list of what the file has. Two channels that match (a title
  // shared by two entities) are a diagnostic too: the caller must use the id.
  const RawChannel* Find(std::string_view entity,
                         std::string_view component,
                         Diagnostics* diag) const;
  // Find, throwing InputError when the channel is missing.
  const RawChannel& Get(std::string_view entity, std::string_view component) const;

  // The distinct entities in order of first appearance.
  std::vector<std::string> entities() const;
  void AddWarning(int line, std::string rule, std::string fix = "");
};

}  // namespace biofid::readers
