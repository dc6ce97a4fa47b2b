// Who is committing, and when: from the environment (MVCS_AUTHOR_NAME, MVCS_AUTHOR_EMAIL,
// MVCS_AUTHOR_DATE), else `user.name`/`user.email` from the repository's config, else the
// global config ($MVCS_CONFIG_GLOBAL, or ~/.mvcsconfig), and the current time.
#pragma once

#include <optional>
#include <string>

#include "objects/Signature.h"
#include "vcs/repo/Config.h"
#include "vcs/repo/Repository.h"

namespace mvcs::commands {

std::string global_config_path();
vcs::Config global_config();

// Raises vcs::Error(BadInput) when no name or email is configured, or the date is bad.
objects::Signature current_identity(vcs::Repository& repo);
// current_identity(), or an empty signature when none is configured: for operations that
// need one only sometimes (a merge that fast-forwards makes no commit).
objects::Signature identity_if_known(vcs::Repository& repo);

// Who moves refs, for reflog entries: current_identity() read with `repo_config` (or
// only the environment and global config without one), else, when none is configured,
// an empty name and email; the current time (or MVCS_AUTHOR_DATE) either way.
objects::Signature reflog_identity(const vcs::Config* repo_config);

// "@1700000000 +0100", "1700000000", or ISO 8601 "2026-12-12T05:34:46Z" / "...+01:00".
objects::Signature with_date(objects::Signature s, const std::string& date);

}  // namespace mvcs::commands
