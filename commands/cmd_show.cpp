#include <iostream>

#include "commands/CommitFormat.h"
#include "commands/Commands.h"
#include "commands/Identity.h"
#include "commands/RevisionPath.h"
#include "commands/UserPaths.h"
#include "vcs/ops/Branches.h"
#include "vcs/history/Log.h"
#include "vcs/history/ReadMeshAt.h"
#include "objects/SignatureDate.h"

namespace mvcs::commands {

int cmd_show(Args& a) {
  CLI::App app{"Show a commit (default HEAD): its header, message and per-path face counts (an annotated tag: "
               "its tagger and message first); or REV:PATH, the "
               "file's committed bytes (e.g. mvcs show HEAD~2:part.obj > old.obj).", "show"};
  std::string rev = "HEAD";
  bool quiet = false, json = false;
  app.add_option("revision", rev, "The commit to show, or REV:PATH");
  app.add_flag("--json", json, "Print the machine-readable form (docs/json.md)");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here_any();
    if (rev.find(':') != std::string::npos) {
      std::string bytes = read_revision_path(
          repo, rev, [&](const std::string& r, const std::string& path) { return vcs::read_file_at(repo, r, path); },
          false);
      std::cout.write(bytes.data(), std::streamsize(bytes.size()));
      std::cout.flush();
      if (!std::cout) throw vcs::Error(vcs::ErrorCode::Io, "cannot write to standard output");
      return kOk;
    }
    vcs::LogOptions o;
    o.revisions = {rev};
    o.max_count = 1;
    o.with_changes = true;
    auto entries = vcs::log(repo, o);
    if (json) {
      JsonWriter w;
      write_commit(w, entries.at(0), true);
      std::cout << w.str() << "\n";
      return kOk;
    }
    if (quiet) return kOk;
    if (auto tag = vcs::annotated_tag(repo, rev)) {  // git: the tag's header and message first
      std::cout << "tag " << tag->name << "\nTagger: " << tag->tagger.name << " <" << tag->tagger.email << ">\nDate:   "
                << objects::format_date(tag->tagger) << "\n\n" << tag->message;
      if (!tag->message.empty() && tag->message.back() != '\n') std::cout << "\n";
      std::cout << "\n";
    }
    print_commit(std::cout, entries.at(0), vcs::ref_decorations(repo), "", "", true);
    return kOk;
  });
}

}  // namespace mvcs::commands
