// mvcs: version control for polygonal meshes. Dispatches `mvcs COMMAND ARGS...`.
#include <cstdio>
#include <cstring>
#include <string_view>

#include "commands/Commands.h"

namespace {

struct CommandInfo {
  const char* name;
  int (*run)(mvcs::commands::Args&);
  const char* summary;
};

constexpr CommandInfo kCommands[] = {
    {"init", mvcs::commands::cmd_init, "Create an empty repository"},
    {"add", mvcs::commands::cmd_add, "Stage file contents (meshes are parsed and stored as face deltas)"},
    {"rm", mvcs::commands::cmd_rm, "Remove files from the work tree and the index"},
    {"status", mvcs::commands::cmd_status, "Show staged, unstaged and untracked changes"},
    {"commit", mvcs::commands::cmd_commit, "Record the staged changes"},
    {"log", mvcs::commands::cmd_log, "Show the commit history"},
    {"show", mvcs::commands::cmd_show, "Show a commit and what it changed"},
    {"restore", mvcs::commands::cmd_restore, "Restore work-tree or staged files"},
    {"checkout", mvcs::commands::cmd_checkout, "Switch to a branch or commit, or restore paths from one"},
    {"switch", mvcs::commands::cmd_switch, "Switch branches"},
    {"branch", mvcs::commands::cmd_branch, "List, create or delete branches"},
    {"tag", mvcs::commands::cmd_tag, "List, create or delete tags"},
    {"fsck", mvcs::commands::cmd_fsck, "Verify every object, delta chain and ref"},
    {"gc", mvcs::commands::cmd_gc, "Drop unreachable objects, refresh keyframes, compact"},
    {"salvage", mvcs::commands::cmd_salvage, "Copy what is readable out of a damaged store"},
    {"cat-object", mvcs::commands::cmd_cat_object, "Print a stored object (plumbing)"},
    {"config", mvcs::commands::cmd_config, "Get and set options"},
    {"diff", mvcs::commands::cmd_diff, "Show changes between meshes, element by element"},
    {"reset", mvcs::commands::cmd_reset, "Move the branch, and reset the index and work tree"},
    {"mv", mvcs::commands::cmd_mv, "Rename a tracked file, keeping its history"},
    {"blame", mvcs::commands::cmd_blame, "Show which commit added each face of a mesh"},
    {"merge", mvcs::commands::cmd_merge, "Join another branch's history into the current one"},
    {"resolve", mvcs::commands::cmd_resolve, "Settle an unmerged path of a merge in progress"},
    {"revert", mvcs::commands::cmd_revert, "Make a commit that undoes an earlier one"},
    {"stash", mvcs::commands::cmd_stash, "Set local changes aside and bring them back"},
    {"lint", mvcs::commands::cmd_lint, "Check meshes for NaN, non-manifold edges, degenerate faces (plumbing)"},
    {"summarize", mvcs::commands::cmd_summarize, "Summarize a mesh's history as steps (3DFlow) or its operations (MeshFlow)"},
    {"import-sequence", mvcs::commands::cmd_import_sequence, "Commit a recorded modelling session (steps.jsonl)"},
    {"compare", mvcs::commands::cmd_compare, "Compare workflows of one task (CrossComp): distances, closest snapshots"},
    {"render", mvcs::commands::cmd_render, "Render a mesh (a file or PATH@REV) to a PNG image"},
    {"clone", mvcs::commands::cmd_clone, "Clone a repository into a new directory"},
    {"remote", mvcs::commands::cmd_remote, "Manage the remotes (add, remove, -v)"},
    {"fetch", mvcs::commands::cmd_fetch, "Download objects and refs from a remote"},
    {"pull", mvcs::commands::cmd_pull, "Fetch and merge the upstream into the current branch"},
    {"push", mvcs::commands::cmd_push, "Send branches and tags to a remote"},
    {"serve", mvcs::commands::cmd_serve, "Serve one client on stdin/stdout (run by ssh)"},
    {"daemon", mvcs::commands::cmd_daemon, "Serve repositories over TCP (mvcs://)"},
    {"merge-file", mvcs::commands::cmd_merge_file, "Three-way merge of mesh files; also a git merge driver"},
};

void usage(FILE* out) {
  std::fprintf(out, "usage: mvcs <command> [<args>]\n\nVersion control for polygonal meshes.\n\nCommands:\n");
  for (const auto& c : kCommands) std::fprintf(out, "  %-16s %s\n", c.name, c.summary);
  std::fprintf(out, "\nRun 'mvcs <command> --help' for a command's options.\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(stderr);
    return mvcs::commands::kError;
  }
  std::string_view cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    usage(stdout);
    return mvcs::commands::kOk;
  }
  if (cmd == "--version") {
    std::printf("mvcs version 0.1.0\n");
    return mvcs::commands::kOk;
  }
  for (const auto& c : kCommands)
    if (cmd == c.name) {
      auto args = mvcs::commands::split_args(argc - 1, argv + 1);
      return c.run(args);
    }
  std::fprintf(stderr, "mvcs: '%s' is not an mvcs command. See 'mvcs --help'.\n", argv[1]);
  return mvcs::commands::kError;
}
