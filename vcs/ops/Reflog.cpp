#include "vcs/ops/Reflog.h"

#include "vcs/base/Error.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"

namespace mvcs::vcs {

ReflogListing read_reflog(Repository& repo, const std::string& name) {
  RepoTransaction t(repo, false);
  ReflogListing r;
  r.ref = log_ref_for(t.refs, name, name);
  r.entries = t.refs.log(r.ref);
  return r;
}

bool reflog_exists(Repository& repo, const std::string& name) {
  RepoTransaction t(repo, false);
  return RefLog(*t.txn).exists(name);
}

size_t expire_reflog(Repository& repo, const std::vector<std::string>& names, int64_t before) {
  RepoTransaction t(repo, true);
  RefLog log(*t.txn);
  std::vector<std::string> refs;
  for (const auto& n : names) refs.push_back(log_ref_for(t.refs, n, n));
  if (names.empty()) refs = log.names();
  size_t dropped = 0;
  for (const auto& ref : refs)
    dropped += log.drop(ref, [&](size_t, const RefLogEntry& e) { return e.who.time < before; });
  t.commit();
  return dropped;
}

void delete_reflog_entries(Repository& repo, const std::vector<std::string>& selectors) {
  RepoTransaction t(repo, true);
  RefLog log(*t.txn);
  for (const std::string& s : selectors) {
    size_t at = s.find("@{");
    size_t n = 0;
    bool ok = at != s.npos && s.size() > at + 3 && s.back() == '}' && s.size() - at - 3 <= 9;
    for (size_t i = at + 2; ok && i + 1 < s.size(); ++i) ok = s[i] >= '0' && s[i] <= '9';
    if (!ok) throw Error(ErrorCode::BadRevision, "not a reflog entry: '" + s + "' (NAME@{N})");
    n = std::stoul(s.substr(at + 2, s.size() - at - 3));
    std::string ref = log_ref_for(t.refs, s.substr(0, at), s);
    if (log.drop(ref, [&](size_t i, const RefLogEntry&) { return i == n; }) == 0)
      throw Error(ErrorCode::BadRevision, "log for '" + short_ref_name(ref) + "' has no entry " + std::to_string(n));
  }
  t.commit();
}

}  // namespace mvcs::vcs
