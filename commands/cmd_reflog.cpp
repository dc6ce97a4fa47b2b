#include <ctime>
#include <limits>
#include <iostream>

#include "commands/CommitFormat.h"
#include "commands/Commands.h"
#include "commands/DashCount.h"
#include "commands/DateArgument.h"
#include "commands/JsonWriter.h"
#include "commands/UserPaths.h"
#include "vcs/base/Error.h"
#include "vcs/ops/Reflog.h"

namespace mvcs::commands {

int cmd_reflog(Args& given) {
  DashCountArgs expanded(given);
  Args& a = expanded.args();
  CLI::App app{"Show where HEAD or a branch has been: reflog [show] [REF] (default HEAD), newest first, "
               "each as 'ID REF@{N}: reason'; REF@{N} names that value in any revision "
               "(`reset --hard HEAD@{1}` undoes a reset or an amend). reflog expire [--expire=WHEN] "
               "[--all | REF...] drops old entries (default: older than 90 days), reflog delete REF@{N}... "
               "drops entries, reflog exists refs/heads/NAME answers with the exit code. Entries are kept (and keep "
               "their commits from gc) until expired or deleted.", "reflog"};
  std::vector<std::string> words;
  int max_count = -1;
  bool quiet = false, json = false, all = false;
  std::string expire = "90.days.ago";
  app.add_option("action", words, "show (default), expire, delete or exists, then refs or REF@{N} entries");
  app.add_option("-n,--max-count", max_count, "show: at most N entries (also -N)");
  app.add_flag("--json", json, "show: the entries as JSON (docs/json.md)");
  app.add_option("--expire", expire, "expire: drop entries older than this ('now', 'all', '2.weeks.ago', a date)");
  app.add_flag("--all", all, "expire: every log");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here_any();
    std::string action = "show";
    if (!words.empty() && (words[0] == "show" || words[0] == "expire" || words[0] == "delete" || words[0] == "exists")) {
      action = words[0];
      words.erase(words.begin());
    }
    if (action == "expire") {
      if (all && !words.empty()) throw vcs::Error(vcs::ErrorCode::BadInput, "reflog expire: give --all or refs, not both");
      if (!all && words.empty()) return kOk;  // as git: no log named, nothing to do
      int64_t now = int64_t(std::time(nullptr));
      int64_t before = expire == "all" || expire == "now" ? now + 1 : expire == "never" ? std::numeric_limits<int64_t>::min()
                                                                                        : parse_date_argument(expire, now);
      vcs::expire_reflog(repo, words, before);
      return kOk;
    }
    if (action == "delete") {
      if (words.empty()) throw vcs::Error(vcs::ErrorCode::BadInput, "reflog delete: give the entries (REF@{N})");
      vcs::delete_reflog_entries(repo, words);
      return kOk;
    }
    if (words.size() > 1) throw vcs::Error(vcs::ErrorCode::BadInput, "reflog " + action + ": one ref at a time");
    const std::string name = words.empty() ? "HEAD" : words[0];
    if (action == "exists") return vcs::reflog_exists(repo, name) ? kOk : kNo;
    vcs::ReflogListing r = vcs::read_reflog(repo, name);
    size_t shown = max_count < 0 ? r.entries.size() : std::min(r.entries.size(), size_t(max_count));
    if (json) {
      JsonWriter w;
      w.begin_array();
      for (size_t i = 0; i < shown; ++i) {
        const auto& e = r.entries[i];
        w.begin_object().field("selector", name + "@{" + std::to_string(i) + "}").key("old");
        if (e.old_id) w.value(e.old_id->hex());
        else w.null();
        w.field("new", e.new_id.hex()).key("who");
        write_signature(w, e.who);
        w.field("message", e.message).end_object();
      }
      std::cout << w.end_array().str() << "\n";
      return kOk;
    }
    if (quiet) return kOk;
    for (size_t i = 0; i < shown; ++i)
      std::cout << r.entries[i].new_id.short_hex(7) << " " << name << "@{" << i << "}: " << r.entries[i].message << "\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
