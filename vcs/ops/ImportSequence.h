// `mvcs import-sequence DIR`: ingest a recorded modelling session (issue 6) in the form
// of ../shared/data/workflows/*/steps.jsonl: one JSON object per line with "op", "tag",
// "snapshot" (a mesh file in DIR), "camera" ([x,y,z]) and "selection" ([indices]).
//
// A step changes the mesh when its snapshot's content (the parsed mesh, not the file
// name) differs from the previous step's. Each such step becomes a commit of the mesh at
// `path` carrying every operation since the previous commit, its own included. The
// operations after the last change go into a final commit that changes no file. No
// operation is lost: the commits' operation lists, in order, are exactly the lines.
//
// One transaction: the commits, HEAD's move and the index entry for `path` go in together
// or not at all. The last snapshot's bytes are written to the work tree at `path` first
// (left there if the transaction then fails). Refuses (Error(Refused)) when `path`
// exists in the work tree or the index. Bad input raises Error(BadInput) naming the
// file and line.
//
// With `branch` set (for workflows to compare, issue 16) the work tree, the index and
// HEAD are left alone: the commits go onto `onto` (a revision; unset: a root commit of
// their own) and the new branch points at the last. Refuses (Error(AlreadyExists)) an
// existing branch, Error(BadRevision) a bad name or start.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "objects/ObjectId.h"
#include "objects/Signature.h"
#include "vcs/repo/Repository.h"

#include "vcs/base/Progress.h"

namespace mvcs::vcs {

struct ImportOptions {
  std::filesystem::path dir;  // holds steps.jsonl and the snapshots
  std::string path;           // repo path of the mesh; "" = DIR's name + the snapshots' extension
  objects::Signature author, committer;
  std::optional<std::string> branch;  // create this branch instead of moving HEAD
  std::optional<std::string> onto;    // its start (only with branch); unset: no parent
};

struct ImportResult {
  std::string path;
  size_t operations = 0;
  std::vector<objects::ObjectId> commits;  // oldest first
  size_t mesh_commits = 0;                 // commits that change the mesh
};

ImportResult import_sequence(Repository& repo, const ImportOptions& options, Progress* progress = nullptr);

}  // namespace mvcs::vcs
