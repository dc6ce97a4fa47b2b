// Whether two stored entries (index entries, tree entries) stand for the same file: the
// same kind, mode and bytes. Blobs compare by id; meshes by MeshChain::same_bytes (the
// same mesh written with the same layout), so a re-export of an unchanged mesh is a
// change of the file while two deltas of identical bytes are not.
#pragma once

#include "objects/Tree.h"
#include "vcs/store/MeshChain.h"

namespace mvcs::vcs {

template <class A, class B>
bool same_file(MeshChain& chain, const A& a, const B& b) {
  if (a.kind != b.kind || a.executable != b.executable || a.content != b.content) return false;
  return a.kind == objects::EntryKind::Blob || chain.same_bytes(a.id, b.id);
}

}  // namespace mvcs::vcs
