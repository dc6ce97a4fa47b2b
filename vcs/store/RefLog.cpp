#include "vcs/store/RefLog.h"

#include <algorithm>
#include <charconv>
#include <cstdio>

#include "objects/ByteReader.h"
#include "objects/ByteWriter.h"
#include "objects/CorruptObject.h"
#include "vcs/base/Error.h"
#include "vcs/store/Refs.h"
#include "vcs/store/ZstdFrame.h"

namespace mvcs::vcs {
using objects::ObjectId;

namespace {

// Keys: the ref name alone holds the next sequence number (decimal); each entry lives
// under NAME + 0x01 + 16 hex digits of its sequence number, so a prefix scan reads one
// log oldest first (0x01 cannot occur in a ref name).
constexpr char kSeparator = '\x01';
const std::string kNone(64, '0');

// gc's packed entries (RefLog::pack): under 0x01 alone, a key no log's prefix matches and
// names() skips.
const std::string kPackedKey(1, kSeparator);
constexpr uint8_t kPackedFormat = 1;

std::string entries_prefix(std::string_view ref) { return std::string(ref) + kSeparator; }

std::string entry_key(std::string_view ref, uint64_t seq) {
  char digits[17];
  std::snprintf(digits, sizeof digits, "%016llx", static_cast<unsigned long long>(seq));
  return entries_prefix(ref) + digits;
}

[[noreturn]] void malformed(std::string_view line) {
  throw Error(ErrorCode::BadInput, "malformed reflog entry: '" + std::string(line) + "'");
}

}  // namespace

bool ref_is_logged(std::string_view ref) {
  return ref == kHead || ref.rfind(kBranchPrefix, 0) == 0 || ref.rfind(kRemotePrefix, 0) == 0;
}

std::string reflog_subject(std::string_view message) {
  return std::string(message.substr(0, message.find('\n')));
}

std::string format_ref_log_line(const RefLogEntry& e) {
  char zone[16];
  int tz = e.who.tz_minutes < 0 ? -e.who.tz_minutes : e.who.tz_minutes;
  std::snprintf(zone, sizeof zone, "%c%02d%02d", e.who.tz_minutes < 0 ? '-' : '+', tz / 60, tz % 60);
  std::string message = e.message;
  for (char& c : message)
    if (c == '\n' || c == '\t') c = ' ';
  return (e.old_id ? e.old_id->hex() : kNone) + " " + e.new_id.hex() + " " + e.who.name + " <" + e.who.email +
         "> " + std::to_string(e.who.time) + " " + zone + "\t" + message;
}

RefLogEntry parse_ref_log_line(std::string_view line) {
  RefLogEntry e;
  size_t tab = line.find('\t');
  if (tab == line.npos || line.size() < 130 || line[64] != ' ' || line[129] != ' ') malformed(line);
  auto old_id = ObjectId::from_hex(line.substr(0, 64));
  auto new_id = ObjectId::from_hex(line.substr(65, 64));
  if (!old_id || !new_id) malformed(line);
  if (line.substr(0, 64) != kNone) e.old_id = old_id;
  e.new_id = *new_id;
  std::string_view who = line.substr(130, tab - 130);
  size_t lt = who.rfind(" <"), gt = who.rfind("> ");
  if (lt == who.npos || gt == who.npos || gt < lt) malformed(line);
  e.who.name = std::string(who.substr(0, lt));
  e.who.email = std::string(who.substr(lt + 2, gt - lt - 2));
  std::string_view when = who.substr(gt + 2);
  size_t space = when.find(' ');
  std::string_view zone = space == when.npos ? std::string_view() : when.substr(space + 1);
  auto [end, ec] = std::from_chars(when.data(), when.data() + (space == when.npos ? when.size() : space), e.who.time);
  if (ec != std::errc() || zone.size() != 5 || (zone[0] != '+' && zone[0] != '-')) malformed(line);
  int hhmm = 0;
  if (std::from_chars(zone.data() + 1, zone.data() + 5, hhmm).ec != std::errc()) malformed(line);
  e.who.tz_minutes = (zone[0] == '-' ? -1 : 1) * (hhmm / 100 * 60 + hhmm % 100);
  e.message = std::string(line.substr(tab + 1));
  return e;
}

void RefLog::append(std::string_view ref, const RefLogEntry& e) {
  uint64_t seq = 0;
  if (auto next = txn_.get(Table::RefLogs, ref)) seq = std::stoull(*next);
  txn_.put(Table::RefLogs, entry_key(ref, seq), format_ref_log_line(e));
  txn_.put(Table::RefLogs, ref, std::to_string(seq + 1));
}

std::vector<std::pair<std::string, std::string>> RefLog::packed() const {
  std::vector<std::pair<std::string, std::string>> out;
  auto v = txn_.get(Table::RefLogs, kPackedKey);
  if (!v) return out;
  try {
    if (v->empty() || uint8_t((*v)[0]) != kPackedFormat) throw objects::CorruptObject("unknown format");
    std::string bytes = inflate_zstd_frame(std::string_view(*v).substr(1), uint64_t(1) << 32, "the frame");
    objects::ByteReader r(bytes, "packed reflog entries");
    uint64_t count = r.count(bytes.size());
    for (uint64_t i = 0; i < count; ++i) {
      std::string key = r.str();
      out.emplace_back(std::move(key), r.str());
    }
    r.expect_done();
  } catch (const objects::CorruptObject& e) {
    throw Error(ErrorCode::BadInput, std::string("the packed reflog entries: ") + e.what());
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> RefLog::entries(
    std::string_view ref, const std::vector<std::pair<std::string, std::string>>& packed_entries) const {
  const std::string prefix = entries_prefix(ref);
  std::vector<std::pair<std::string, std::string>> out;
  auto from = std::lower_bound(packed_entries.begin(), packed_entries.end(), prefix,
                               [](const auto& kv, const std::string& p) { return kv.first < p; });
  for (auto it = from; it != packed_entries.end() && it->first.rfind(prefix, 0) == 0; ++it) out.push_back(*it);
  txn_.scan(Table::RefLogs, prefix, [&](std::string_view key, std::string_view line) {
    out.emplace_back(key, line);
    return true;
  });
  // The keys order a log by sequence number (packed entries are the older ones).
  std::sort(out.begin(), out.end());
  return out;
}

void RefLog::unpack() {
  auto all = packed();
  if (all.empty() && !txn_.contains(Table::RefLogs, kPackedKey)) return;
  for (const auto& [key, line] : all) txn_.put(Table::RefLogs, key, line);
  txn_.erase(Table::RefLogs, kPackedKey);
}

size_t RefLog::pack(int level) {
  auto all = packed();
  std::vector<std::string> loose;
  txn_.scan(Table::RefLogs, "", [&](std::string_view key, std::string_view line) {
    if (key.find(kSeparator) != key.npos && key != kPackedKey) {
      all.emplace_back(key, line);
      loose.emplace_back(key);
    }
    return true;
  });
  for (const auto& k : loose) txn_.erase(Table::RefLogs, k);
  if (all.empty()) {
    txn_.erase(Table::RefLogs, kPackedKey);
    return 0;
  }
  std::sort(all.begin(), all.end());
  objects::ByteWriter w;
  w.varint(all.size());
  for (const auto& [key, line] : all) {
    w.str(key);
    w.str(line);
  }
  std::string value(1, char(kPackedFormat));
  append_zstd_frame(value, w.bytes(), level, true);
  txn_.put(Table::RefLogs, kPackedKey, value);
  return all.size();
}

std::vector<RefLogEntry> RefLog::read(std::string_view ref) const {
  std::vector<RefLogEntry> out;
  for (const auto& [key, line] : entries(ref, packed())) {
    try {
      out.push_back(parse_ref_log_line(line));
    } catch (const Error& e) {
      throw Error(ErrorCode::BadInput, "the reflog of " + std::string(ref) + ": " + e.what());
    }
  }
  return {out.rbegin(), out.rend()};
}

bool RefLog::exists(std::string_view ref) const { return txn_.contains(Table::RefLogs, ref); }

std::vector<std::string> RefLog::names() const {
  std::vector<std::string> out;
  txn_.scan(Table::RefLogs, "", [&](std::string_view key, std::string_view) {
    if (key.find(kSeparator) == key.npos) out.emplace_back(key);
    return true;
  });
  return out;
}

void RefLog::remove(std::string_view ref) {
  unpack();
  std::vector<std::string> keys;
  txn_.scan(Table::RefLogs, entries_prefix(ref), [&](std::string_view key, std::string_view) {
    keys.emplace_back(key);
    return true;
  });
  for (const auto& k : keys) txn_.erase(Table::RefLogs, k);
  txn_.erase(Table::RefLogs, ref);
}

void RefLog::rename(std::string_view from, std::string_view to) {
  if (from == to) return;
  std::vector<RefLogEntry> entries = read(from);
  remove(to);
  for (auto it = entries.rbegin(); it != entries.rend(); ++it) append(to, *it);
  remove(from);
}

size_t RefLog::drop(std::string_view ref, const std::function<bool(size_t, const RefLogEntry&)>& drop) {
  unpack();
  std::vector<std::pair<std::string, RefLogEntry>> entries;  // oldest first
  txn_.scan(Table::RefLogs, entries_prefix(ref), [&](std::string_view key, std::string_view line) {
    entries.emplace_back(std::string(key), parse_ref_log_line(line));
    return true;
  });
  size_t dropped = 0;
  for (size_t i = 0; i < entries.size(); ++i)
    if (drop(entries.size() - 1 - i, entries[i].second)) {
      txn_.erase(Table::RefLogs, entries[i].first);
      ++dropped;
    }
  if (dropped == entries.size()) remove(ref);
  return dropped;
}

void RefLog::for_each(const std::function<bool(std::string_view, size_t, const std::optional<RefLogEntry>&,
                                               std::string_view)>& visit) const {
  const auto packed_entries = packed();  // one frame for every log
  for (const std::string& ref : names()) {
    std::vector<std::string> lines;
    for (auto& kv : entries(ref, packed_entries)) lines.push_back(std::move(kv.second));
    for (size_t i = 0; i < lines.size(); ++i) {
      std::optional<RefLogEntry> e;
      try {
        e = parse_ref_log_line(lines[i]);
      } catch (const Error&) {
      }
      if (!visit(ref, lines.size() - 1 - i, e, lines[i])) return;
    }
  }
}

}  // namespace mvcs::vcs
