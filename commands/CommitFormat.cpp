#include "commands/CommitFormat.h"

#include <sstream>

#include "commands/ChangeFormat.h"
#include "objects/SignatureDate.h"

namespace mvcs::commands {

std::string decoration(const Decorations& d, const objects::ObjectId& id) {
  auto it = d.find(id);
  if (it == d.end() || it->second.empty()) return "";
  std::string s = " (";
  for (size_t i = 0; i < it->second.size(); ++i) s += (i ? ", " : "") + it->second[i];
  return s + ")";
}

void print_commit(std::ostream& out, const vcs::LogEntry& e, const Decorations& d, const std::string& first_prefix,
                  const std::string& prefix, bool stat) {
  const auto& c = e.commit;
  out << first_prefix << "commit " << e.id.hex() << decoration(d, e.id) << "\n";
  if (c.parents.size() > 1) {
    out << prefix << "Merge:";
    for (const auto& p : c.parents) out << " " << p.short_hex(7);
    out << "\n";
  }
  out << prefix << "Author: " << c.author.name << " <" << c.author.email << ">\n";
  out << prefix << "Date:   " << format_date(c.author) << "\n" << prefix << "\n";
  std::istringstream msg(c.message);
  for (std::string line; std::getline(msg, line);) out << prefix << "    " << line << "\n";
  if (!c.operations.empty()) out << prefix << "    (" << c.operations.size() << " recorded operations)\n";
  if (stat && !e.changes.empty()) {
    out << prefix << "\n";
    print_stat(out, e.changes, prefix);
  }
}

void print_stat(std::ostream& out, const std::vector<vcs::PathChange>& changes, const std::string& prefix,
                bool note) {
  std::istringstream block(stat_block(changes));
  for (std::string line; std::getline(block, line);) out << prefix << line << "\n";
  if (note && any_mesh(changes)) out << prefix << " " << kExactIdentityNote << "\n";
}

void print_oneline(std::ostream& out, const vcs::LogEntry& e, const Decorations& d, const std::string& prefix) {
  out << prefix << e.id.short_hex(7) << decoration(d, e.id) << " " << e.commit.message.substr(0, e.commit.message.find('\n'))
      << "\n";
}

void write_signature(JsonWriter& w, const objects::Signature& s) {
  w.begin_object().field("name", s.name).field("email", s.email).field("time", s.time).field("tz", s.tz_minutes).end_object();
}

void write_commit(JsonWriter& w, const vcs::LogEntry& e, bool with_changes) {
  const auto& c = e.commit;
  w.begin_object().field("id", e.id.hex()).field("tree", c.tree.hex()).key("parents").begin_array();
  for (const auto& p : c.parents) w.value(p.hex());
  w.end_array().key("author");
  write_signature(w, c.author);
  w.key("committer");
  write_signature(w, c.committer);
  w.field("message", c.message).key("operations").begin_array();
  for (const auto& op : c.operations) {
    w.begin_object().field("op", op.op).field("tag", op.tag).key("camera");
    if (op.has_camera) {
      w.begin_array();
      for (double x : op.camera) w.value(x);
      w.end_array();
    } else {
      w.null();
    }
    w.key("selection").begin_array();
    for (uint32_t s : op.selection) w.value(uint64_t(s));
    w.end_array().end_object();
  }
  w.end_array();
  if (with_changes) {
    w.key("changes").begin_array();
    for (const auto& ch : e.changes) write_change(w, ch);
    w.end_array();
  }
  w.end_object();
}

}  // namespace mvcs::commands
