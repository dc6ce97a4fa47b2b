// The commands, one per file (commands/cmd_NAME.cpp), each: parse options with CLI11,
// call one library function, print, map errors to exit codes.
#pragma once

#include "commands/CommandRunner.h"

namespace mvcs::commands {

int cmd_init(Args& a);
int cmd_add(Args& a);
int cmd_rm(Args& a);
int cmd_status(Args& a);
int cmd_commit(Args& a);
int cmd_log(Args& a);
int cmd_show(Args& a);
int cmd_restore(Args& a);
int cmd_checkout(Args& a);
int cmd_switch(Args& a);
int cmd_branch(Args& a);
int cmd_tag(Args& a);
int cmd_fsck(Args& a);
int cmd_gc(Args& a);
int cmd_salvage(Args& a);
int cmd_cat_object(Args& a);
int cmd_config(Args& a);
int cmd_diff(Args& a);
int cmd_reset(Args& a);
int cmd_mv(Args& a);
int cmd_blame(Args& a);
int cmd_merge(Args& a);
int cmd_resolve(Args& a);
int cmd_revert(Args& a);
int cmd_stash(Args& a);
int cmd_reflog(Args& a);
int cmd_lint(Args& a);
int cmd_summarize(Args& a);
int cmd_import_sequence(Args& a);
int cmd_compare(Args& a);
int cmd_render(Args& a);
int cmd_clone(Args& a);
int cmd_remote(Args& a);
int cmd_fetch(Args& a);
int cmd_pull(Args& a);
int cmd_push(Args& a);
int cmd_serve(Args& a);
int cmd_daemon(Args& a);
int cmd_merge_file(Args& a);
int cmd_cherry_pick(Args& a);
int cmd_clean(Args& a);
int cmd_bisect(Args& a);
int cmd_help(Args& a);
int cmd_completion(Args& a);

}  // namespace mvcs::commands
