#include "vcs/store/MeshChain.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "objects/MeshSnapshot.h"
#include "tests/SharedData.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {
namespace {

// A keyframe of a dense mesh is a delta without base that rebuilds it exactly, and takes
// less room than the snapshot keyframes of older repositories (bunny 0.7, Nefertiti 0.86).
TEST(MeshChain, KeyframesAreCompactDeltasThatRebuildTheMesh) {
  Repository repo = Repository::in_memory(std::filesystem::temp_directory_path());
  RepoTransaction t(repo, true);
  for (const char* name : {"meshes/c3d_stanford-bunny.obj", "meshes/c3d_nefertiti.obj"}) {
    const core::Mesh mesh = test::load_mesh(name);
    const objects::ObjectId content = objects::mesh_content_id(mesh);
    const objects::ObjectId delta = t.chain.store(mesh, content, std::nullopt).delta;
    t.chain.write_keyframe(delta, mesh);
    const auto kf = t.chain.keyframe(delta);
    ASSERT_TRUE(kf) << name;
    EXPECT_EQ(t.store.type_of(*kf), objects::ObjectType::MeshDelta) << name;
    EXPECT_EQ(t.store.delta_summary(*kf).result, content) << name << ": the keyframe names its mesh";
    EXPECT_EQ(t.chain.keyframe_mesh(*kf), mesh) << name;
    const objects::ObjectId snap = t.store.put(objects::ObjectType::MeshSnapshot, objects::encode_snapshot(mesh));
    const size_t stored = t.txn->get(Table::Objects, kf->raw())->size();
    const size_t as_snapshot = t.txn->get(Table::Objects, snap.raw())->size();
    EXPECT_LT(stored, as_snapshot * 9 / 10) << name << ": " << stored << " against " << as_snapshot;
  }
}

}  // namespace
}  // namespace mvcs::vcs
