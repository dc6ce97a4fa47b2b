// The words pictures use to say what they show: a commit as "1a2b3c4 'subject'", and
// text made safe for the built-in font.
#pragma once

#include <string>
#include <string_view>

#include "objects/ObjectId.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

// `text`'s first line, bytes outside printable ASCII as '?', cut to `max` characters
// with "..." when longer.
std::string printable_line(std::string text, size_t max);

// The commit's short id and its subject in quotes ("1a2b3c4 'add horns'"), the subject
// cut to 40 characters. Reads the commit in its own read transaction; raises
// Error(MissingObject) / CorruptObject for a damaged store.
std::string commit_label(Repository& repo, const objects::ObjectId& commit);
// The same for the commit `revision` names (git's syntax); Error(BadRevision) for none.
std::string commit_label(Repository& repo, std::string_view revision);

}  // namespace mvcs::vcs
