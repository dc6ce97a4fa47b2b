#include "commands/CommandTable.h"

#include "commands/Commands.h"

namespace mvcs::commands {

const std::vector<CommandInfo>& command_table() {
  static const std::vector<CommandInfo> table = {
    {"init", cmd_init, "Create an empty repository"},
    {"add", cmd_add, "Stage file contents (meshes are parsed and stored as face deltas)"},
    {"rm", cmd_rm, "Remove files from the work tree and the index"},
    {"clean", cmd_clean, "Remove untracked files from the work tree"},
    {"status", cmd_status, "Show staged, unstaged and untracked changes"},
    {"commit", cmd_commit, "Record the staged changes"},
    {"log", cmd_log, "Show the commit history"},
    {"show", cmd_show, "Show a commit and what it changed"},
    {"restore", cmd_restore, "Restore work-tree or staged files"},
    {"checkout", cmd_checkout, "Switch to a branch or commit, or restore paths from one"},
    {"switch", cmd_switch, "Switch branches"},
    {"branch", cmd_branch, "List, create or delete branches"},
    {"tag", cmd_tag, "List, create or delete tags"},
    {"fsck", cmd_fsck, "Verify every object, delta chain and ref"},
    {"gc", cmd_gc, "Drop unreachable objects, refresh keyframes, compact"},
    {"salvage", cmd_salvage, "Copy what is readable out of a damaged store"},
    {"cat-object", cmd_cat_object, "Print a stored object (plumbing)"},
    {"config", cmd_config, "Get and set options"},
    {"diff", cmd_diff, "Show changes between meshes, element by element"},
    {"reset", cmd_reset, "Move the branch, and reset the index and work tree"},
    {"mv", cmd_mv, "Rename a tracked file, keeping its history"},
    {"blame", cmd_blame, "Show which commit added each face of a mesh"},
    {"merge", cmd_merge, "Join another branch's history into the current one"},
    {"resolve", cmd_resolve, "Settle an unmerged path of a merge in progress"},
    {"revert", cmd_revert, "Make a commit that undoes an earlier one"},
    {"cherry-pick", cmd_cherry_pick, "Apply the changes of existing commits, meshes region by region"},
    {"bisect", cmd_bisect, "Find the commit that broke something, by binary search"},
    {"reflog", cmd_reflog, "Show where HEAD and branches have been (HEAD@{N}); expire entries"},
    {"stash", cmd_stash, "Set local changes aside and bring them back"},
    {"lint", cmd_lint, "Check meshes for NaN, non-manifold edges, degenerate faces (plumbing)"},
    {"summarize", cmd_summarize, "Summarize a mesh's history as steps (3DFlow) or its operations (MeshFlow)"},
    {"import-sequence", cmd_import_sequence, "Commit a recorded modelling session (steps.jsonl)"},
    {"compare", cmd_compare, "Compare workflows of one task (CrossComp): distances, closest snapshots"},
    {"render", cmd_render, "Render a mesh (a file or PATH@REV) to a PNG image"},
    {"clone", cmd_clone, "Clone a repository into a new directory"},
    {"remote", cmd_remote, "Manage the remotes (add, remove, -v)"},
    {"fetch", cmd_fetch, "Download objects and refs from a remote"},
    {"pull", cmd_pull, "Fetch and merge the upstream into the current branch"},
    {"push", cmd_push, "Send branches and tags to a remote"},
    {"serve", cmd_serve, "Serve one client on stdin/stdout (run by ssh)"},
    {"daemon", cmd_daemon, "Serve repositories over TCP (mvcs://)"},
    {"merge-file", cmd_merge_file, "Three-way merge of mesh files; also a git merge driver"},
    {"help", cmd_help, "Print a command's help (mvcs help merge)"},
    {"completion", cmd_completion, "Print the bash completion script"},
};
  return table;
}

const CommandInfo* find_command(std::string_view name) {
  for (const auto& c : command_table())
    if (name == c.name) return &c;
  return nullptr;
}

void describe_command(const CommandInfo& command, const std::function<void(CLI::App&)>& see) {
  char* argv[] = {const_cast<char*>(command.name), nullptr};
  Args args{1, argv, {}};
  args.describe = &see;
  command.run(args);
}

void print_usage(FILE* out) {
  std::fprintf(out, "usage: mvcs <command> [<args>]\n\nVersion control for polygonal meshes.\n\nCommands:\n");
  for (const auto& c : command_table()) std::fprintf(out, "  %-16s %s\n", c.name, c.summary);
  std::fprintf(out, "\nRun 'mvcs help <command>' or 'mvcs <command> --help' for a command's options.\n");
}

}  // namespace mvcs::commands
