#include "vcs/ops/ImportSequence.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <sstream>

#include "core/MeshFile.h"
#include "objects/Commit.h"
#include "objects/MeshSnapshot.h"
#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"
#include "vcs/worktree/Staging.h"
#include "vcs/worktree/WorkFile.h"

namespace mvcs::vcs {

namespace fs = std::filesystem;

namespace {

struct Step {
  objects::Operation op;
  std::string snapshot;
  size_t line = 0;
};

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw Error(ErrorCode::Io, "cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<Step> read_steps(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(ErrorCode::NotFound, file.string() + ": no such file (a recorded session needs steps.jsonl)");
  std::vector<Step> steps;
  std::string line;
  size_t n = 0;
  auto bad = [&](const std::string& what) {
    return Error(ErrorCode::BadInput, file.string() + ":" + std::to_string(n) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++n;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception& e) {
      throw bad(std::string("not JSON: ") + e.what());
    }
    if (!j.is_object()) throw bad("expected a JSON object");
    Step s;
    s.line = n;
    try {
      if (!j.contains("op") || !j["op"].is_string()) throw bad("\"op\" must be a string");
      if (!j.contains("tag") || !j["tag"].is_string()) throw bad("\"tag\" must be a string");
      if (!j.contains("snapshot") || !j["snapshot"].is_string()) throw bad("\"snapshot\" must be a string");
      s.op.op = j["op"].get<std::string>();
      s.op.tag = j["tag"].get<std::string>();
      s.snapshot = j["snapshot"].get<std::string>();
      if (j.contains("camera") && !j["camera"].is_null()) {
        const auto& c = j["camera"];
        if (!c.is_array() || c.size() != 3 || !c[0].is_number() || !c[1].is_number() || !c[2].is_number())
          throw bad("\"camera\" must be [x, y, z]");
        s.op.has_camera = true;
        for (int k = 0; k < 3; ++k) s.op.camera[k] = c[k].get<double>();
      }
      if (j.contains("selection") && !j["selection"].is_null()) {
        const auto& sel = j["selection"];
        if (!sel.is_array()) throw bad("\"selection\" must be an array of indices");
        for (const auto& v : sel) {
          if (!v.is_number_unsigned() || v.get<uint64_t>() > 0xFFFFFFFEull)
            throw bad("\"selection\" must hold non-negative integer indices");
          s.op.selection.push_back(uint32_t(v.get<uint64_t>()));
        }
      }
    } catch (const nlohmann::json::exception& e) {
      throw bad(e.what());
    }
    if (s.snapshot.empty() || fs::path(s.snapshot).is_absolute() || s.snapshot.find("..") != std::string::npos ||
        s.snapshot.find('/') != std::string::npos || s.snapshot.find('\\') != std::string::npos)
      throw bad("\"snapshot\" must name a file in the session's folder");
    steps.push_back(std::move(s));
  }
  if (steps.empty()) throw Error(ErrorCode::BadInput, file.string() + ": no steps");
  return steps;
}

std::string subject(const std::vector<objects::Operation>& ops, bool changes) {
  std::ostringstream s;
  if (changes) {
    s << ops.back().op << " (" << ops.back().tag << ")";
    if (ops.size() > 1) s << " after " << (ops.size() - 1) << (ops.size() == 2 ? " operation" : " operations");
  } else {
    s << ops.size() << (ops.size() == 1 ? " operation" : " operations") << " after the last change";
  }
  return s.str();
}

}  // namespace

ImportResult import_sequence(Repository& repo, const ImportOptions& o, Progress* progress) {
  fs::path dir = o.dir;
  if (!fs::is_directory(dir)) throw Error(ErrorCode::NotFound, dir.string() + ": not a directory");
  auto steps = read_steps(dir / "steps.jsonl");
  ImportResult r;
  r.path = o.path;
  if (r.path.empty()) {
    fs::path name = fs::weakly_canonical(fs::absolute(dir)).filename();
    r.path = name.string() + fs::path(steps.front().snapshot).extension().string();
  }
  if (!is_mesh_path(r.path)) throw Error(ErrorCode::BadInput, "'" + r.path + "' is not a mesh path (.obj .ply .off .stl)");
  const bool to_branch = o.branch.has_value();
  std::string branch_ref = to_branch ? std::string(kBranchPrefix) + *o.branch : std::string();
  if (to_branch && !valid_ref_name(*o.branch))
    throw Error(ErrorCode::BadRevision, "'" + *o.branch + "' is not a valid branch name");
  fs::path work = repo.work_tree() / r.path;
  if (!to_branch && fs::exists(fs::symlink_status(work)))
    throw Error(ErrorCode::Refused, "'" + r.path + "' already exists in the work tree");

  // Parse each snapshot file once; content ids decide what changed.
  std::map<std::string, std::pair<std::string, objects::ObjectId>> files;  // name -> bytes, content
  auto content = [&](const Step& s) -> const std::pair<std::string, objects::ObjectId>& {
    auto it = files.find(s.snapshot);
    if (it != files.end()) return it->second;
    fs::path p = dir / s.snapshot;
    auto fmt = core::format_from_path(s.snapshot);
    if (!fmt) throw Error(ErrorCode::BadInput, (dir / "steps.jsonl").string() + ":" + std::to_string(s.line) +
                                                   ": '" + s.snapshot + "' is not a mesh file");
    if (!fs::is_regular_file(p))
      throw Error(ErrorCode::BadInput, (dir / "steps.jsonl").string() + ":" + std::to_string(s.line) + ": " +
                                           p.string() + ": no such file");
    std::string bytes = read_bytes(p);
    core::Mesh m = core::read_mesh(bytes, *fmt, p.string());  // ParseError names file and line
    return files.emplace(s.snapshot, std::make_pair(std::move(bytes), objects::mesh_content_id(m))).first->second;
  };
  // Group the operations into commits.
  struct Group {
    std::vector<objects::Operation> ops;
    const std::string* snapshot = nullptr;  // the mesh it commits, or null for none
  };
  std::vector<Group> groups;
  std::optional<objects::ObjectId> last;
  Group cur;
  {
    ProgressScope reading(progress, "Reading snapshots", steps.size());
    uint64_t read = 0;
    for (const Step& s : steps) {
      reading.advance(read++);
      content(s);
    }
    reading.advance(read);
  }
  for (const Step& s : steps) {
    const auto& c = content(s);
    cur.ops.push_back(s.op);
    if (!last || *last != c.second) {
      cur.snapshot = &s.snapshot;
      groups.push_back(std::move(cur));
      cur = Group{};
      last = c.second;
    }
  }
  if (!cur.ops.empty()) groups.push_back(std::move(cur));

  // The work file is the last snapshot, as recorded.
  const std::string* final_snapshot = nullptr;
  for (const auto& g : groups)
    if (g.snapshot) final_snapshot = g.snapshot;
  if (!to_branch) {
    fs::create_directories(work.parent_path());
    std::ofstream out(work, std::ios::binary | std::ios::trunc);
    const std::string& bytes = files.at(*final_snapshot).first;
    out.write(bytes.data(), std::streamsize(bytes.size()));
    if (!out) throw Error(ErrorCode::Io, "cannot write " + work.string());
  }

  RepoTransaction t(repo, true);
  std::optional<objects::ObjectId> parent;
  if (to_branch) {
    if (t.refs.raw(branch_ref)) throw Error(ErrorCode::AlreadyExists, "a branch named '" + *o.branch + "' already exists");
    if (o.onto) parent = resolve_commit(t.store, t.refs, *o.onto);
  } else {
    if (t.index.get(r.path)) throw Error(ErrorCode::Refused, "'" + r.path + "' is already tracked");
    parent = t.refs.resolve(kHead);
  }
  std::optional<objects::ObjectId> original = parent;
  FlatTree tree = read_commit_files(t.store, parent);
  if (tree.count(r.path))
    throw Error(ErrorCode::Refused, "'" + r.path + "' is already in " + (to_branch ? *o.onto : std::string("HEAD")));
  std::optional<FileEntry> head;
  WorkFile final_file;
  if (!to_branch) final_file = read_work_file(repo.work_tree(), r.path);
  IndexEntry final_entry;
  ProgressScope bar(progress, "Committing steps", groups.size());
  for (const Group& g : groups) {
    bar.advance(r.commits.size());
    if (g.snapshot) {
      const auto& [bytes, id] = files.at(*g.snapshot);
      WorkFile wf;
      wf.kind = objects::EntryKind::Mesh;
      wf.bytes = bytes;
      wf.mesh = core::read_mesh(bytes, *core::format_from_path(*g.snapshot), (dir / *g.snapshot).string());
      wf.content = id;
      // The index entry of the final version must know the work file's bytes and stat, or
      // a racy status re-hashes the file against an unknown id and calls it changed.
      if (!to_branch && *g.snapshot == *final_snapshot && id == final_file.content) {
        wf.stat = final_file.stat;
        wf.file = final_file.file;
      }
      IndexEntry e = stage_file(t.store, t.chain, wf, head, std::nullopt);
      FileEntry fe{e.kind, e.executable, e.id, e.content};
      tree[r.path] = fe;
      head = fe;
      final_entry = e;
      ++r.mesh_commits;
    }
    objects::Commit c;
    c.tree = write_flat_tree(t.store, tree);
    if (parent) c.parents.push_back(*parent);
    c.author = o.author;
    c.committer = o.committer;
    c.message = subject(g.ops, g.snapshot != nullptr) + "\n";
    c.operations = g.ops;
    r.operations += g.ops.size();
    parent = t.store.put(objects::ObjectType::Commit, objects::encode_commit(c));
    r.commits.push_back(*parent);
  }
  bar.advance(r.commits.size());
  if (to_branch) {
    t.refs.update(branch_ref, *parent, std::nullopt, "import-sequence: " + r.path);
  } else {
    final_entry.stat = final_file.stat;
    t.index.put(r.path, final_entry);
    t.refs.update_head(*parent, original, "import-sequence: " + r.path);
  }
  t.commit();
  return r;
}

}  // namespace mvcs::vcs
