#include <iostream>

#include "commands/ChangeFormat.h"
#include "commands/Commands.h"
#include "commands/JsonWriter.h"
#include "commands/MergeReport.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "objects/Hex.h"
#include "vcs/ops/Status.h"

namespace mvcs::commands {
namespace {

void print_section(const char* title, const char* hint, const std::vector<vcs::PathChange>& changes) {
  if (changes.empty()) return;
  std::cout << title << "\n  " << hint << "\n";
  for (const auto& c : changes) {
    std::string word = change_word(c) + ":";
    std::cout << "\t" << word << std::string(12 - std::min<size_t>(12, word.size()), ' ') << c.path;
    if (!c.unreadable.empty()) std::cout << " (does not parse: " << c.unreadable << ")";
    else if (c.mesh) std::cout << " (" << face_counts(c) << ")";
    std::cout << "\n";
  }
  std::cout << "\n";
}

}  // namespace

int cmd_status(Args& a) {
  CLI::App app{"Show the branch, staged changes, unstaged changes and untracked files. Mesh face "
               "counts are by exact face identity.", "status"};
  bool quiet = false, json = false;
  app.add_flag("--json", json, "Print the machine-readable form (docs/json.md)");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    TerminalProgress progress(quiet);
    vcs::Status s = vcs::status(repo, progress.get());
    if (json) {
      JsonWriter w;
      w.begin_object().key("branch");
      s.branch ? w.value(*s.branch) : w.null();
      w.key("head");
      s.head ? w.value(s.head->hex()) : w.null();
      w.key("staged").begin_array();
      for (const auto& c : s.staged) write_change(w, c);
      w.end_array().key("unstaged").begin_array();
      for (const auto& c : s.unstaged) write_change(w, c);
      w.end_array().key("untracked").begin_array();
      bool all_utf8 = true;
      for (const auto& p : s.untracked) {
        w.value(p);
        all_utf8 &= JsonWriter::is_utf8(p);
      }
      w.end_array();
      if (!all_utf8) {  // the raw bytes, in step with `untracked`
        w.key("untracked_hex").begin_array();
        for (const auto& p : s.untracked) JsonWriter::is_utf8(p) ? w.null() : w.value(objects::to_hex(p));
        w.end_array();
      }
      w.key("merge");
      if (s.merge) {
        w.begin_object().field("theirs", s.merge->theirs.hex()).field("label", s.merge->label).key("unmerged").begin_array();
        for (const auto& u : s.merge->unmerged) write_unmerged(w, u);
        w.end_array().end_object();
      } else {
        w.null();
      }
      w.end_object();
      std::cout << w.str() << "\n";
      return kOk;
    }
    if (quiet) return kOk;
    if (s.branch) std::cout << "On branch " << *s.branch << "\n";
    else if (s.head) std::cout << "HEAD detached at " << s.head->short_hex() << "\n";
    else std::cout << "HEAD is missing (run mvcs fsck)\n";
    if (!s.head) std::cout << "\nNo commits yet\n";
    std::cout << "\n";
    if (s.merge) print_unmerged(*s.merge);
    print_section("Changes to be committed:", "(use \"mvcs restore --staged <file>...\" to unstage)", s.staged);
    print_section("Changes not staged for commit:",
                  "(use \"mvcs add <file>...\" to stage, \"mvcs restore <file>...\" to discard)", s.unstaged);
    if (!s.untracked.empty()) {
      std::cout << "Untracked files:\n  (use \"mvcs add <file>...\" to track)\n";
      for (const auto& p : s.untracked) std::cout << "\t" << p << "\n";
      std::cout << "\n";
    }
    if (any_mesh(s.staged) || any_mesh(s.unstaged)) std::cout << kExactIdentityNote << "\n";
    if (s.merge) return kOk;  // the merge block above says what is left
    if (s.clean()) std::cout << "nothing to commit, working tree clean\n";
    else if (s.staged.empty()) std::cout << "no changes added to commit\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
