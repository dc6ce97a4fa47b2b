#include "commands/TransferReport.h"

#include <iostream>
#include <optional>
#include <sstream>

#include "vcs/store/Refs.h"

namespace mvcs::commands {
namespace {

// git's column of what happened to one ref: new, forced, or fast-forwarded.
std::string update_column(const std::string& ref, const std::optional<objects::ObjectId>& old_id,
                          const objects::ObjectId& new_id, bool forced) {
  if (!old_id) return ref.rfind(vcs::kTagPrefix, 0) == 0 ? " * [new tag]         " : " * [new branch]      ";
  if (forced) return " + " + old_id->short_hex(7) + "..." + new_id.short_hex(7) + " ";
  return "   " + old_id->short_hex(7) + ".." + new_id.short_hex(7) + "  ";
}

}  // namespace

std::string human_bytes(uint64_t n) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  if (n >= (uint64_t(1) << 20)) s << double(n) / double(1 << 20) << " MiB";
  else if (n >= 1024) s << double(n) / 1024.0 << " KiB";
  else {
    s.precision(0);
    s << n << " bytes";
  }
  return s.str();
}

void print_received(const vcs::FetchResult& r) {
  std::cerr << "Received " << r.pack.objects << " objects, " << human_bytes(r.bytes_in) << " on the wire.\n";
}

void print_fetch(const vcs::FetchResult& r) {
  if (r.updated.empty()) return;
  std::cerr << "From " << r.url << "\n";
  for (const auto& c : r.updated)
    std::cerr << update_column(c.local_ref, c.old_id, c.new_id, c.forced) << vcs::short_ref_name(c.remote_ref)
              << " -> " << vcs::short_ref_name(c.local_ref) << (c.forced ? "  (forced update)" : "") << "\n";
  print_received(r);
}

void print_push(const vcs::PushResult& r) {
  if (r.all_up_to_date()) {
    std::cerr << "Everything up-to-date\n";
    return;
  }
  std::cerr << "To " << r.url << "\n";
  for (const auto& p : r.refs) {
    if (p.up_to_date) continue;
    std::cerr << update_column(p.remote_ref, p.old_id, p.new_id, p.forced) << vcs::short_ref_name(p.local_ref)
              << " -> " << vcs::short_ref_name(p.remote_ref) << (p.forced ? " (forced update)" : "") << "\n";
  }
  std::cerr << "Sent " << r.pack.objects << " objects, " << human_bytes(r.bytes_out) << " on the wire.\n";
}

}  // namespace mvcs::commands
