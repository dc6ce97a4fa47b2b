// How commands print commits: git's medium and oneline forms, and the JSON form.
#pragma once

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "commands/JsonWriter.h"
#include "vcs/history/Log.h"

namespace mvcs::commands {

using Decorations = std::map<objects::ObjectId, std::vector<std::string>>;

std::string decoration(const Decorations& d, const objects::ObjectId& id);  // " (HEAD -> main)" or ""

// The medium form (commit/Merge/Author/Date/message), every line after `prefix`.
void print_commit(std::ostream& out, const vcs::LogEntry& e, const Decorations& d, const std::string& first_prefix,
                  const std::string& prefix, bool stat);
// The --stat block and (with `note`, when a mesh changed) the identity note, each line
// after `prefix`. `log` prints the note once, under the last commit.
void print_stat(std::ostream& out, const std::vector<vcs::PathChange>& changes, const std::string& prefix,
                bool note = true);
void print_oneline(std::ostream& out, const vcs::LogEntry& e, const Decorations& d, const std::string& prefix);

// {"name","email","time":UNIX_SECONDS,"tz":MINUTES_EAST_OF_UTC}
void write_signature(JsonWriter& w, const objects::Signature& s);

// {"id","parents","author":{name,email,time,tz},"committer":{..},"message","operations":[..]
//  [,"changes":[..]]}
void write_commit(JsonWriter& w, const vcs::LogEntry& e, bool with_changes);

}  // namespace mvcs::commands
