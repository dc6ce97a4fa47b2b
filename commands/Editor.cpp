#include "commands/Editor.h"

#include <cstdlib>
#include <sstream>

#include "commands/ChangeFormat.h"
#include "commands/Identity.h"
#include "objects/SignatureDate.h"
#include "vcs/base/AtomicFile.h"
#include "vcs/base/Error.h"
#include "vcs/base/Subprocess.h"

namespace mvcs::commands {

namespace {

std::optional<std::string> env(const char* name) {
  const char* v = std::getenv(name);
  if (v && *v) return std::string(v);
  return std::nullopt;
}

void list_changes(std::string& out, const char* title, const std::vector<vcs::PathChange>& changes) {
  if (changes.empty()) return;
  out += std::string("# ") + title + "\n";
  for (const auto& c : changes) {
    std::string word = change_word(c) + ":";
    out += "#\t" + word + std::string(word.size() < 12 ? 12 - word.size() : 0, ' ') +
           (c.kind == vcs::PathChange::Kind::Renamed ? c.from + " -> " + c.path : c.path) + "\n";
  }
  out += "#\n";
}

}  // namespace

std::string editor_command(vcs::Repository& repo) {
  if (auto e = env("MVCS_EDITOR")) return *e;
  if (auto e = repo.config().get("core.editor")) return *e;
  if (auto e = global_config().get("core.editor")) return *e;
  if (auto e = env("VISUAL")) return *e;
  if (auto e = env("EDITOR")) return *e;
  return "vi";
}

std::string commit_template(const vcs::Status& s, const objects::Commit* amended) {
  std::string out = amended ? amended->message : std::string();
  out += "\n# Please enter the commit message for your changes. Lines starting\n"
         "# with '#' will be ignored, and an empty message aborts the commit.\n#\n";
  if (amended) out += "# Date:      " + objects::format_date(amended->author) + "\n#\n";
  if (s.branch) out += "# On branch " + *s.branch + "\n";
  else out += "# HEAD detached\n";
  if (!s.head) out += "#\n# Initial commit\n#\n";
  list_changes(out, "Changes to be committed:", s.staged);
  list_changes(out, "Changes not staged for commit:", s.unstaged);
  if (!s.untracked.empty()) {
    out += "# Untracked files:\n";
    for (const auto& p : s.untracked) out += "#\t" + p + "\n";
    out += "#\n";
  }
  return out;
}

std::string strip_comments(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);)
    if (line.empty() || line[0] != '#') out += line + "\n";
  return out;
}

std::string edit_commit_message(vcs::Repository& repo, const std::string& initial) {
  const std::filesystem::path file = repo.dir() / "COMMIT_EDITMSG";
  vcs::write_file_atomic(file, initial);
  const std::string editor = editor_command(repo);
  vcs::SpawnOptions o;
  o.argv = {"/bin/sh", "-c", editor + " \"$@\"", editor, file.string()};
  o.what = "the editor '" + editor + "'";
  int status = vcs::Subprocess(o).wait();
  if (status != 0)
    throw vcs::Error(vcs::ErrorCode::BadInput, "there was a problem with the editor '" + editor + "' (exit status " +
                                                   std::to_string(status) + ")\nPlease supply the message using -m.");
  return strip_comments(vcs::read_file(file));
}

}  // namespace mvcs::commands
