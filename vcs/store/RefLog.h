// Reflogs: for each logged ref, every value it had, oldest first, with who moved it, when
// and why (git's logs/HEAD, logs/refs/heads/NAME), kept in the store's RefLogs table so
// that an entry is written in the same transaction as the ref move it records: a command
// that fails leaves no entry.
//
// Refs (vcs/store/Refs.h) appends the entries; this class reads and edits them. Logged
// refs are git's (core.logAllRefUpdates = true): HEAD, refs/heads/*, refs/remotes/*.
// Tags are not logged; refs/stash is not either (the stash stack is the stash commits'
// third parents, vcs/ops/Stash.h). Entries stay until `reflog expire` or `reflog delete`
// removes them, or their ref is deleted; they are roots for gc and fsck
// (vcs/store/ObjectGraph.h). gc packs them into one compressed record (pack()). Stored
// form: docs/format.md, "Reflogs".
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "objects/ObjectId.h"
#include "objects/Signature.h"
#include "vcs/store/Backend.h"

namespace mvcs::vcs {

struct RefLogEntry {
  std::optional<objects::ObjectId> old_id;  // nullopt: the ref did not exist (or was unborn)
  objects::ObjectId new_id;
  objects::Signature who;  // who moved it, and when
  std::string message;     // git's reason: "commit: Add a leg", "reset: moving to HEAD~1"
  bool operator==(const RefLogEntry&) const = default;
};

// Whether git (and so mvcs) keeps a log for `ref`: HEAD, refs/heads/*, refs/remotes/*.
bool ref_is_logged(std::string_view ref);

// git's one-line reason for a commit message: its first line ("commit: " + this).
std::string reflog_subject(std::string_view commit_message);

// git's line for an entry: "OLD NEW NAME <EMAIL> TIME TZ\tMESSAGE" (OLD 64 zeros for
// none); the message has no newline. parse raises Error(BadInput) for a malformed line.
std::string format_ref_log_line(const RefLogEntry& e);
RefLogEntry parse_ref_log_line(std::string_view line);

class RefLog {
 public:
  explicit RefLog(Transaction& txn) : txn_(txn) {}

  // Appends to `ref`'s log (write transactions only).
  void append(std::string_view ref, const RefLogEntry& e);
  // `ref`'s entries, newest first (entries[N] is ref@{N}); empty when it has no log.
  // Raises Error(BadInput) naming the ref for an entry that does not parse.
  std::vector<RefLogEntry> read(std::string_view ref) const;
  bool exists(std::string_view ref) const;
  // The refs that have a log, in key order.
  std::vector<std::string> names() const;
  // Deletes `ref`'s whole log (a deleted branch's, as git does).
  void remove(std::string_view ref);
  // Moves `from`'s log to `to` (branch -m), replacing any log `to` had.
  void rename(std::string_view from, std::string_view to);
  // Removes the entries (indices as read() numbers them, newest first) for which `drop`
  // is true; returns how many it removed. A log left empty is deleted.
  size_t drop(std::string_view ref, const std::function<bool(size_t n, const RefLogEntry&)>& drop);
  // Visits every entry of every log (for gc and fsck roots) with its ref and index,
  // unparseable ones as nullopt with their raw line, until `visit` returns false.
  void for_each(const std::function<bool(std::string_view ref, size_t n, const std::optional<RefLogEntry>&,
                                         std::string_view line)>& visit) const;
  // gc: moves every log's entries into one zstd frame at `level` (with those packed
  // before), keeping their keys; reads see them as before, and the first command that
  // removes, drops or renames entries puts them back as records first. Returns how many
  // entries are packed.
  size_t pack(int level);

 private:
  // Every (key, line) of the packed frame; Error(BadInput) if it does not decode.
  std::vector<std::pair<std::string, std::string>> packed() const;
  // `ref`'s (key, line) pairs, loose and among `packed_entries` (packed()'s, sorted by
  // key), oldest first.
  std::vector<std::pair<std::string, std::string>> entries(
      std::string_view ref, const std::vector<std::pair<std::string, std::string>>& packed_entries) const;
  void unpack();

  Transaction& txn_;
};

}  // namespace mvcs::vcs
