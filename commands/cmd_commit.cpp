#include <iostream>

#include "commands/ChangeFormat.h"
#include "commands/Commands.h"
#include "commands/Editor.h"
#include "commands/HookEnvironment.h"
#include "commands/Identity.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "vcs/ops/CreateCommit.h"
#include "vcs/history/Log.h"
#include "vcs/base/Error.h"
#include "vcs/ops/Status.h"

namespace mvcs::commands {
namespace {

// git's wording and exit code when the editor leaves no message.
int aborted_if_empty(const std::string& message) {
  if (message.find_first_not_of(" \t\n") != std::string::npos) return kOk;
  std::cerr << "Aborting commit due to empty commit message.\n";
  return kNo;
}

int nothing_to_commit(vcs::Repository& repo, bool quiet) {
  if (quiet) return kNo;
  vcs::Status s = vcs::status(repo);
  if (!s.unstaged.empty()) std::cout << "no changes added to commit (use \"mvcs add\" and/or \"mvcs commit -a\")\n";
  else if (!s.untracked.empty()) std::cout << "nothing added to commit but untracked files present (use \"mvcs add\" to track)\n";
  else std::cout << "nothing to commit, working tree clean\n";
  return kNo;
}

}  // namespace

int cmd_commit(Args& a) {
  CLI::App app{"Record the staged changes as a new commit on the current branch. Without -m, the editor "
               "($MVCS_EDITOR, core.editor, $VISUAL, $EDITOR, else vi) opens git's commented template (with "
               "--amend, pre-filled with the old message); an empty message aborts (exit 1).", "commit"};
  std::vector<std::string> messages;
  vcs::CommitOptions o;
  bool quiet = false;
  bool no_verify = false;
  app.add_option("-m,--message", messages, "The commit message (several -m make paragraphs); without it "
                                           "the editor opens")
      ->allow_extra_args(false);  // `-m msg path` must not swallow `path`
  bool no_edit = false;
  app.add_flag("--amend", o.amend, "Replace the last commit (same parents); the editor opens on its message unless -m or --no-edit");
  app.add_flag("--no-edit", no_edit, "With --amend: keep the old message, without opening the editor");
  app.add_flag("--reset-author", o.reset_author, "With --amend: make the committer the author too");
  app.add_flag("-n,--no-verify", no_verify, "Skip the pre-commit and commit-msg hooks");
  app.add_flag("-a,--all", o.all, "First stage every modified or deleted tracked file");
  app.add_flag("--allow-empty", o.allow_empty, "Commit even when nothing changed");
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    o.verify = !no_verify;
    o.hook_env = hook_environment();
    for (size_t i = 0; i < messages.size(); ++i) o.message += (i ? "\n\n" : "") + messages[i];
    if (messages.empty() && o.amend && !no_edit) {
      vcs::Status s = vcs::status(repo, nullptr, true);
      if (s.head) {  // else create_commit says there is nothing to amend
        vcs::LogOptions last;
        last.max_count = 1;
        std::vector<vcs::LogEntry> head = vcs::log(repo, last);
        o.message = edit_commit_message(repo, commit_template(s, &head.at(0).commit));
        if (aborted_if_empty(o.message)) return kNo;
      }
    } else if (messages.empty() && !o.amend) {
      vcs::Status s = vcs::status(repo);
      // As git: nothing to commit is said before any editor opens.
      const bool something = !s.staged.empty() || o.allow_empty || (o.all && !s.unstaged.empty());
      if (something) {
        o.message = edit_commit_message(repo, commit_template(s));
        if (aborted_if_empty(o.message)) return kNo;
      } else {
        return nothing_to_commit(repo, quiet);
      }
    }
    o.author = o.committer = current_identity(repo);
    TerminalProgress progress(quiet, progress_choice);
    vcs::CommitResult r = vcs::create_commit(repo, o, progress.get());
    if (r.nothing_to_commit) return nothing_to_commit(repo, quiet);
    if (quiet) return kOk;
    std::string first_line = r.message.substr(0, r.message.find('\n'));
    std::cout << "[" << (r.branch ? *r.branch : "detached HEAD") << (r.parent ? "" : " (root-commit)") << " "
              << r.id.short_hex(7) << "] " << first_line << "\n";
    std::cout << stat_block(r.changes);
    if (any_mesh(r.changes)) std::cout << " " << kExactIdentityNote << "\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
