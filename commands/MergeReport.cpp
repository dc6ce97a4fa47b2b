#include "commands/MergeReport.h"

#include <iostream>
#include <sstream>

#include "commands/ChangeFormat.h"
#include "commands/CommandRunner.h"
#include "commands/MeshDiffFormat.h"

namespace mvcs::commands {
using vcs::UnmergedPath;

namespace {

std::string join_paths(const std::vector<std::string>& paths) {
  std::string out;
  for (const auto& p : paths) out += (out.empty() ? "" : ", ") + p;
  return out;
}

const char* side_name(core::merge::Side s) { return s == core::merge::Side::Ours ? "ours" : "theirs"; }

void print_conflicts(const UnmergedPath& u, const char* indent) {
  for (const auto& c : u.conflicts) std::cout << indent << conflict_line(c) << "\n";
}

}  // namespace

std::string box_text(const core::geometry::Box& box) {
  const auto &lo = box.lo, &hi = box.hi;
  std::ostringstream s;
  s.precision(6);
  s << "(" << lo[0] << ", " << lo[1] << ", " << lo[2] << ") - (" << hi[0] << ", " << hi[1] << ", " << hi[2] << ")";
  return s.str();
}

std::string conflict_line(const vcs::ConflictRecord& c) {
  std::string s = "conflict " + std::to_string(c.number) + ": base " + std::to_string(c.base_faces) + " faces, ours " +
                  std::to_string(c.ours_faces) + ", theirs " + std::to_string(c.theirs_faces) + ", box " +
                  box_text(c.box);
  if (c.choice) s += std::string(" (resolved: ") + side_name(*c.choice) + ")";
  return s;
}

void print_merge_paths(const vcs::MergeResult& r, bool quiet) {
  for (const auto& p : r.paths) {
    if (p.renamed_from && !quiet) std::cout << "Following rename " << *p.renamed_from << " -> " << p.path << "\n";
    if (p.how == vcs::PathMerge::How::MeshMerged && !quiet) {
      std::cout << "Auto-merging " << p.path << " (mesh regions";
      if (p.identical_regions) std::cout << "; " << p.identical_regions << " edited alike on both sides";
      if (p.conflicts_favoured) std::cout << "; " << p.conflicts_favoured << " conflicts settled by -X";
      if (p.ours_transform) std::cout << "; ours " << transform_reading(*p.ours_transform) << " as a whole";
      if (p.theirs_transform) std::cout << "; theirs " << transform_reading(*p.theirs_transform) << " as a whole";
      std::cout << ")\n";
    }
    if (p.how == vcs::PathMerge::How::Favoured && !quiet)
      std::cout << "Auto-merging " << p.path << " (both changed it; -X chose one side's file)\n";
  }
  for (const UnmergedPath& u : r.unmerged) {
    switch (u.kind) {
      case UnmergedPath::Kind::Mesh:
        for (const auto& p : r.paths)
          if (p.path == u.path && p.ours_transform && p.theirs_transform)
            std::cout << "CONFLICT (transform): " << u.path << ": ours " << transform_reading(*p.ours_transform)
                      << ", theirs " << transform_reading(*p.theirs_transform) << "\n";
        std::cout << "CONFLICT (mesh): " << u.conflicts.size() << " region conflict" << (u.conflicts.size() == 1 ? "" : "s")
                  << " in " << u.path << "; every other change is merged, and "
                  << (u.conflict_files.empty() ? "the file shows both sides of each conflict (groups mvcs-conflict-N-ours "
                                                 "and mvcs-conflict-N-theirs):\n"
                                               : "the file has ours in each conflict, theirs' side is in " +
                                                     join_paths(u.conflict_files) + ":\n");
        print_conflicts(u, "  ");
        break;
      case UnmergedPath::Kind::Content:
        std::cout << "CONFLICT (content): both sides changed " << u.path << "; ours is in the work tree, theirs in "
                  << u.theirs_file << "\n";
        break;
      case UnmergedPath::Kind::DeletedByThem:
        std::cout << "CONFLICT (modify/delete): " << u.path << " deleted in theirs and modified in ours; ours left in tree\n";
        break;
      case UnmergedPath::Kind::DeletedByUs:
        std::cout << "CONFLICT (modify/delete): " << u.path << " deleted in ours and modified in theirs; theirs left in tree\n";
        break;
    }
  }
}

int print_merge(const vcs::MergeResult& r, bool quiet, bool stat) {
  using Kind = vcs::MergeResult::Kind;
  if (r.kind == Kind::UpToDate) {
    if (!quiet) std::cout << "Already up to date.\n";
    return kOk;
  }
  if (r.kind == Kind::FastForward) {
    if (quiet) return kOk;
    std::cout << "Updating " << (r.old_head ? r.old_head->short_hex(7) : std::string("(unborn)")) << ".."
              << r.theirs.short_hex(7) << "\nFast-forward\n"
              << (stat ? stat_block(r.changes) : "");
    return kOk;
  }
  print_merge_paths(r, quiet);
  if (r.kind == Kind::Conflicted) {
    std::cout << "Automatic merge failed; settle each path with 'mvcs resolve PATH --ours|--theirs|--conflict N=ours|theirs'\n"
                 "(or edit it and 'mvcs add PATH'), then 'mvcs merge --continue'; 'mvcs merge --abort' undoes the merge.\n";
    return kNo;
  }
  if (r.kind == Kind::HookRefused) {
    std::cout << "The pre-merge-commit hook refused the merge commit. The merge is staged and still in progress:\n"
                 "'mvcs merge --continue' commits it, 'mvcs merge --abort' undoes it.\n";
    return kNo;
  }
  if (!quiet) {
    std::cout << "[" << (r.branch ? *r.branch : "detached HEAD") << " " << r.commit->short_hex(7) << "] "
              << r.message.substr(0, r.message.find('\n')) << "\n"
              << (stat ? stat_block(r.changes) : "");
  }
  return kOk;
}

void write_unmerged(JsonWriter& w, const UnmergedPath& u) {
  w.begin_object().path_field("path", u.path).field("kind", vcs::kind_name(u.kind));
  if (u.theirs_file.empty()) w.key("theirs_file").null();
  else w.path_field("theirs_file", u.theirs_file);
  w.key("conflict_files").begin_array();
  for (const auto& f : u.conflict_files) w.value(f);
  w.end_array();
  w.key("conflicts").begin_array();
  for (const auto& c : u.conflicts) {
    w.begin_object();
    write_conflict_fields(w, c);
    w.key("choice");
    c.choice ? w.value(side_name(*c.choice)) : w.null();
    w.end_object();
  }
  w.end_array().end_object();
}

void print_unmerged(const vcs::MergeState& s) {
  // git's wording for the two operations that stop on conflicts.
  const std::string op = s.pick ? "cherry-pick" : "merge";
  if (s.pick) std::cout << "You are currently cherry-picking commit " << s.theirs.short_hex(7) << ".\n";
  else std::cout << "You are merging " << s.label << " (" << s.theirs.short_hex(7) << ").\n";
  if (s.unmerged.empty()) {
    std::cout << "  All conflicts settled: run \"mvcs " << op << " --continue\" to commit the " << op << "\n\n";
    return;
  }
  std::cout << "  (settle conflicts, then run \"mvcs " << op << " --continue\"; \"mvcs " << op << " --abort\" undoes the "
            << op << ")\n\n"
               "Unmerged paths:\n"
               "  (use \"mvcs resolve <file> --ours|--theirs|--conflict N=ours|theirs\", or edit and \"mvcs add <file>\")\n";
  for (const UnmergedPath& u : s.unmerged) {
    std::string word;
    switch (u.kind) {
      case UnmergedPath::Kind::Mesh:
        word = "both modified (mesh, " + std::to_string(u.conflicts.size()) + (u.conflicts.size() == 1 ? " conflict" : " conflicts") +
               (u.conflict_files.empty() ? ")" : "; theirs in " + join_paths(u.conflict_files) + ")");
        break;
      case UnmergedPath::Kind::Content: word = "both modified (theirs in " + u.theirs_file + ")"; break;
      case UnmergedPath::Kind::DeletedByThem: word = "deleted by them"; break;
      case UnmergedPath::Kind::DeletedByUs: word = "deleted by us"; break;
    }
    std::cout << "\t" << word << ":   " << u.path << "\n";
    print_conflicts(u, "\t    ");
  }
  std::cout << "\n";
}

}  // namespace mvcs::commands
