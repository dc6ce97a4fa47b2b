// The transfer commands' defaults, in one place: the default remote, a remote name or a
// URL, the push refspec from what the user typed, and how refs are shown.
#include <gtest/gtest.h>

#include "tests/vcs/StoreTest.h"
#include "vcs/base/Error.h"
#include "vcs/remote/Push.h"
#include "vcs/remote/Remotes.h"
#include "vcs/store/Refs.h"

namespace mvcs::vcs {
namespace {

using Remotes = StoreTest;

TEST_P(Remotes, DefaultRemoteIsTheUpstreamsElseOrigin) {
  EXPECT_EQ(default_remote(*repo_), "origin");
  CurrentBranch c = current_branch(*repo_);
  EXPECT_EQ(c.branch, std::optional<std::string>("main"));  // unborn, but HEAD names it
  EXPECT_FALSE(c.upstream);
  add_remote(*repo_, "hub", "/srv/hub.mvcs");
  set_upstream(*repo_, "main", {"hub", "refs/heads/trunk"});
  EXPECT_EQ(default_remote(*repo_), "hub");
  EXPECT_EQ(current_branch(*repo_).upstream->merge_ref, "refs/heads/trunk");
}

TEST_P(Remotes, ARemoteNameOrAUrl) {
  add_remote(*repo_, "hub", "/srv/hub.mvcs");
  RemoteTarget named = resolve_remote(*repo_, "hub");
  ASSERT_TRUE(named.remote);
  EXPECT_EQ(named.url, "/srv/hub.mvcs");
  RemoteTarget url = resolve_remote(*repo_, "host:ship.mvcs");
  EXPECT_FALSE(url.remote);
  EXPECT_EQ(url.url, "host:ship.mvcs");
  try {
    resolve_remote(*repo_, "nosuchremote");
    FAIL() << "a word that is neither a remote nor a URL";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::NotFound);
  }
}

// Remotes live in the config file, which only an on-disk repository has.
INSTANTIATE_TEST_SUITE_P(Stores, Remotes, ::testing::Values(true));

TEST(PushSpec, FromWhatTheUserTyped) {
  auto s = push_spec("", std::string("main"), false, false);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->local_ref, "refs/heads/main");
  EXPECT_EQ(s->remote_ref, "refs/heads/main");
  s = push_spec("fix:refs/heads/review", std::nullopt, false, true);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->local_ref, "refs/heads/fix");
  EXPECT_EQ(s->remote_ref, "refs/heads/review");
  EXPECT_TRUE(s->force);
  EXPECT_FALSE(push_spec("", std::nullopt, true, false));  // detached, tags only
  EXPECT_THROW(push_spec("", std::nullopt, false, false), Error);
}

TEST(ShortRefName, AsGitShowsRefs) {
  EXPECT_EQ(short_ref_name("refs/heads/main"), "main");
  EXPECT_EQ(short_ref_name("refs/tags/v1"), "v1");
  EXPECT_EQ(short_ref_name("refs/remotes/origin/main"), "origin/main");
  EXPECT_EQ(short_ref_name("HEAD"), "HEAD");
  EXPECT_EQ(short_ref_name("refs/notes/x"), "refs/notes/x");
}

}  // namespace
}  // namespace mvcs::vcs
