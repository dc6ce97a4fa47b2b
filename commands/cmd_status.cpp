#include <iostream>

#include "commands/ChangeFormat.h"
#include "commands/Commands.h"
#include "commands/JsonWriter.h"
#include "commands/MergeReport.h"
#include "commands/ShortStatus.h"
#include "commands/StatusReport.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "objects/Hex.h"
#include "vcs/ops/Status.h"

namespace mvcs::commands {

int cmd_status(Args& a) {
  CLI::App app{"Show the branch, staged changes, unstaged changes and untracked files. Mesh face "
               "counts are by exact face identity. -s, --porcelain[=v2] and -z print git's short "
               "forms exactly, without face counts.", "status"};
  bool quiet = false, json = false, short_form = false, nul = false, branch = false;
  std::string porcelain;
  app.add_flag("--json", json, "Print the machine-readable form (docs/json.md)");
  app.add_flag("-s,--short", short_form, "git's short form: XY PATH per path, ?? PATH per untracked file");
  app.add_option("--porcelain", porcelain, "git's stable forms for scripts: v1 (the default) or v2")->expected(0, 1);
  app.add_flag("-z", nul, "End entries with NUL, paths unquoted (alone: --porcelain)");
  app.add_flag("-b,--branch", branch, "In the short forms, the branch first (## main; v2: # branch.head)");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    std::optional<ShortStatusOptions> brief;
    if (app.count("--porcelain")) {
      if (porcelain != "" && porcelain != "v1" && porcelain != "1" && porcelain != "v2" && porcelain != "2")
        throw CLI::ValidationError("--porcelain", "unsupported porcelain version '" + porcelain + "' (v1 or v2)");
      brief = ShortStatusOptions{porcelain == "v2" || porcelain == "2" ? 2 : 1, nul, branch};
    } else if (short_form || nul) {
      brief = ShortStatusOptions{1, nul, branch};
    }
    auto repo = open_here();
    TerminalProgress progress(quiet || brief.has_value());
    vcs::Status s = vcs::status(repo, progress.get());
    if (brief && !json) {
      print_short_status(std::cout, s, *brief);
      return kOk;
    }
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
    print_status(std::cout, s);
    return kOk;
  });
}

}  // namespace mvcs::commands
