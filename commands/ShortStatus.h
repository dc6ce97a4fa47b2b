// git's machine-readable status forms for `mvcs status`: -s/--short, --porcelain (v1) and
// --porcelain=v2, with or without -z and -b. No face counts: scripts written for git read
// these lines unchanged.
//
// v1/short: "XY PATH" per path (X the index against HEAD, Y the work tree against the
// index: M A D R, ' ' for none), "R  OLD -> NEW" for a rename (-z: "R  NEW\0OLD"), "UU",
// "AA", "UD", "DU" for unmerged paths, "?? PATH" for untracked ones; -b first "## BRANCH".
// v2: "1 XY N... mH mI mW hH hI PATH", "2 ... R100 PATH\tOLD", "u XY N... m1 m2 m3 mW h1 h2
// h3 PATH", "? PATH" (XY with '.' for none), -b first "# branch.oid" and "# branch.head".
// A rename's score is 100 for the same content, else 50: mvcs pairs a rename when at least
// half the faces are shared (vcs/history/RenameDetection.h) and does not measure more.
// Without -z a path with a quote, backslash, control or non-ASCII byte (v1: a space too)
// is quoted as git quotes it ("a b.obj", "\303\251.obj").
// Modes are git's (100644, 100755, 000000 for none); ids are mvcs's (64 hex digits).
#pragma once

#include <ostream>

#include "vcs/ops/Status.h"

namespace mvcs::commands {

struct ShortStatusOptions {
  int version = 1;       // 1: short and porcelain v1; 2: porcelain v2
  bool nul = false;      // -z: entries end in NUL, paths are not quoted
  bool branch = false;   // -b/--branch: the branch header first
};

void print_short_status(std::ostream& out, const vcs::Status& s, const ShortStatusOptions& o);

}  // namespace mvcs::commands
