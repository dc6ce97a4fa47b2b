#include "vcs/store/MergeState.h"

#include <nlohmann/json.hpp>

#include "objects/CorruptObject.h"
#include "vcs/base/Error.h"

namespace mvcs::vcs {
using nlohmann::json;
using objects::ObjectId;

namespace {

constexpr std::string_view kMergeHead = "MERGE_HEAD", kOrigHead = "ORIG_HEAD", kMergeState = "MERGE_STATE";

const UnmergedPath::Kind kKinds[] = {UnmergedPath::Kind::Mesh, UnmergedPath::Kind::Content,
                                     UnmergedPath::Kind::DeletedByThem, UnmergedPath::Kind::DeletedByUs};

ObjectId id_of(const json& j) {
  auto id = ObjectId::from_hex(j.get<std::string>());
  if (!id) throw objects::CorruptObject("MERGE_STATE: not an object id: " + j.get<std::string>());
  return *id;
}

json entry_json(const std::optional<FileEntry>& e) {
  if (!e) return nullptr;
  return {{"kind", e->kind == objects::EntryKind::Mesh ? "mesh" : "blob"},
          {"executable", e->executable},
          {"id", e->id.hex()},
          {"content", e->content.hex()}};
}

std::optional<FileEntry> entry_of(const json& j) {
  if (j.is_null()) return std::nullopt;
  FileEntry e;
  e.kind = j.at("kind") == "mesh" ? objects::EntryKind::Mesh : objects::EntryKind::Blob;
  e.executable = j.at("executable").get<bool>();
  e.id = id_of(j.at("id"));
  e.content = id_of(j.at("content"));
  return e;
}

}  // namespace

std::string kind_name(UnmergedPath::Kind kind) {
  switch (kind) {
    case UnmergedPath::Kind::Mesh: return "mesh";
    case UnmergedPath::Kind::Content: return "content";
    case UnmergedPath::Kind::DeletedByThem: return "deleted by them";
    case UnmergedPath::Kind::DeletedByUs: return "deleted by us";
  }
  return "?";
}

bool merge_in_progress(Transaction& txn) { return txn.contains(Table::State, kMergeHead); }

namespace {

UnmergedPath unmerged_of(const json& u) {
  UnmergedPath p;
  p.path = u.at("path").get<std::string>();
  std::string kind = u.at("kind").get<std::string>();
  bool known = false;
  for (auto k : kKinds)
    if (kind_name(k) == kind) p.kind = k, known = true;
  if (!known) throw objects::CorruptObject("MERGE_STATE: unknown kind " + kind);
  p.base = entry_of(u.at("base"));
  p.ours = entry_of(u.at("ours"));
  p.theirs = entry_of(u.at("theirs"));
  p.theirs_file = u.at("theirs_file").get<std::string>();
  if (u.contains("conflict_files"))  // absent from records written before conflict files
    for (const json& f : u.at("conflict_files")) p.conflict_files.push_back(f.get<std::string>());
  for (const json& c : u.at("conflicts")) {
    ConflictRecord r;
    r.number = c.at("number").get<uint32_t>();
    r.base_faces = c.at("base_faces").get<size_t>();
    r.ours_faces = c.at("ours_faces").get<size_t>();
    r.theirs_faces = c.at("theirs_faces").get<size_t>();
    for (int i = 0; i < 3; ++i) {
      r.box.lo[i] = c.at("box_min").at(i).get<double>();
      r.box.hi[i] = c.at("box_max").at(i).get<double>();
    }
    if (!c.at("choice").is_null()) r.choice = c.at("choice") == "theirs" ? core::merge::Side::Theirs : core::merge::Side::Ours;
    p.conflicts.push_back(r);
  }
  return p;
}

}  // namespace

std::optional<MergeState> read_merge_state(Transaction& txn) {
  auto head = txn.get(Table::State, kMergeHead);
  if (!head) return std::nullopt;
  auto orig = txn.get(Table::State, kOrigHead);
  auto record = txn.get(Table::State, kMergeState);
  if (!orig || !record) throw objects::CorruptObject("MERGE_HEAD without ORIG_HEAD and MERGE_STATE");
  try {
    MergeState s;
    s.theirs = id_of(*head);
    s.orig_head = id_of(*orig);
    json j = json::parse(*record);
    if (!j.at("base").is_null()) s.base = id_of(j.at("base"));
    s.label = j.at("label").get<std::string>();
    s.message = j.at("message").get<std::string>();
    for (const json& t : j.at("touched")) s.touched.push_back(t.get<std::string>());
    for (const json& u : j.at("unmerged")) s.unmerged.push_back(unmerged_of(u));
    if (j.contains("settled"))
      for (const json& u : j.at("settled")) s.settled.push_back(unmerged_of(u));
    if (j.contains("pick")) s.pick = j.at("pick").get<bool>();
    return s;
  } catch (const json::exception& e) {
    throw objects::CorruptObject(std::string("MERGE_STATE does not decode: ") + e.what());
  }
}

namespace {

json unmerged_json(const UnmergedPath& p) {
  json conflicts = json::array();
  for (const ConflictRecord& c : p.conflicts) {
    json choice = nullptr;
    if (c.choice) choice = *c.choice == core::merge::Side::Theirs ? "theirs" : "ours";
    conflicts.push_back({{"number", c.number},
                         {"base_faces", c.base_faces},
                         {"ours_faces", c.ours_faces},
                         {"theirs_faces", c.theirs_faces},
                         {"box_min", c.box.lo},
                         {"box_max", c.box.hi},
                         {"choice", choice}});
  }
  return {{"path", p.path},
          {"kind", kind_name(p.kind)},
          {"base", entry_json(p.base)},
          {"ours", entry_json(p.ours)},
          {"theirs", entry_json(p.theirs)},
          {"theirs_file", p.theirs_file},
          {"conflict_files", p.conflict_files},
          {"conflicts", conflicts}};
}

}  // namespace

void write_merge_state(Transaction& txn, const MergeState& s) {
  json unmerged = json::array(), settled = json::array();
  for (const UnmergedPath& p : s.unmerged) unmerged.push_back(unmerged_json(p));
  for (const UnmergedPath& p : s.settled) settled.push_back(unmerged_json(p));
  json j = {{"base", s.base ? json(s.base->hex()) : json(nullptr)},
            {"label", s.label},
            {"message", s.message},
            {"touched", s.touched},
            {"unmerged", unmerged},
            {"settled", settled}};
  if (s.pick) j["pick"] = true;
  txn.put(Table::State, kMergeHead, s.theirs.hex());
  txn.put(Table::State, kOrigHead, s.orig_head.hex());
  txn.put(Table::State, kMergeState, j.dump());
}

void clear_merge_state(Transaction& txn) {
  txn.erase(Table::State, kMergeHead);
  txn.erase(Table::State, kMergeState);
  // ORIG_HEAD stays, as git keeps it, until the next operation that sets it.
}

void refuse_during_merge(Transaction& txn, const std::string& what) {
  if (!merge_in_progress(txn)) return;
  std::string op = read_merge_state(txn)->pick ? "cherry-pick" : "merge";
  throw Error(ErrorCode::Refused, "cannot " + what + " while a " + op + " is in progress.\n"
                                  "hint: settle the conflicts ('mvcs status' lists them), then 'mvcs " + op + " --continue'\n"
                                  "hint: commits the " + op + "; 'mvcs " + op + " --abort' undoes it");
}

std::vector<UnmergedPath> drop_unmerged(Transaction& txn, const std::set<std::string>& paths) {
  auto state = read_merge_state(txn);
  std::vector<UnmergedPath> dropped;
  if (!state) return dropped;
  std::vector<UnmergedPath> left;
  for (UnmergedPath& u : state->unmerged) (paths.count(u.path) ? dropped : left).push_back(std::move(u));
  if (dropped.empty()) return dropped;
  state->unmerged = std::move(left);
  for (const UnmergedPath& u : dropped) {
    std::erase_if(state->settled, [&](const UnmergedPath& s) { return s.path == u.path; });
    state->settled.push_back(u);
  }
  write_merge_state(txn, *state);
  return dropped;
}

std::set<std::string> theirs_files(Transaction& txn) {
  std::set<std::string> out;
  if (auto state = read_merge_state(txn))
    for (const auto& u : state->unmerged)
      for (std::string& f : side_files(u)) out.insert(std::move(f));
  return out;
}

std::vector<std::string> side_files(const UnmergedPath& u) {
  std::vector<std::string> out = u.conflict_files;
  if (!u.theirs_file.empty()) out.insert(out.begin(), u.theirs_file);
  return out;
}

std::string conflict_file_path(const std::string& path, uint32_t number) {
  const size_t slash = path.rfind('/');
  const size_t dot = path.rfind('.');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
  const std::string stem = has_ext ? path.substr(0, dot) : path, ext = has_ext ? path.substr(dot) : "";
  return stem + ".conflict-" + std::to_string(number) + "-theirs" + ext;
}

}  // namespace mvcs::vcs
