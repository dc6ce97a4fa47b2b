// The commit message editor, as git picks and runs it: $MVCS_EDITOR, else the config's
// core.editor (the repository's, then the global one), else $VISUAL, else $EDITOR, else
// vi. The command goes through /bin/sh with the file as its argument, so "code --wait"
// and "emacs -nw" work; its terminal is ours.
#pragma once

#include <string>

#include "objects/Commit.h"
#include "vcs/ops/Status.h"
#include "vcs/repo/Repository.h"

namespace mvcs::commands {

// The editor command line for `repo` (see above).
std::string editor_command(vcs::Repository& repo);

// git's commented template for a commit: a blank first line, the instructions, and the
// branch and changes `s` lists, every line after the first starting with '#'. For
// `commit --amend`, `amended` is the amended commit: its message comes first and its
// author date is listed ("# Date:      Fri Dec 18 01:27:27 2026 +0000"), as git does.
std::string commit_template(const vcs::Status& s, const objects::Commit* amended = nullptr);

// `text` without its lines that start with '#' (the whitespace is create_commit's to clean).
std::string strip_comments(const std::string& text);

// Writes `initial` to the repository's COMMIT_EDITMSG, runs the editor on it and returns
// what it left, without comment lines (blank when the user wrote nothing: git then
// aborts). Raises vcs::Error(BadInput) when the editor fails (exit status not 0), saying
// how to give the message with -m instead.
std::string edit_commit_message(vcs::Repository& repo, const std::string& initial);

}  // namespace mvcs::commands
