// The history of one mesh path as the thesis's deltas, read from the stored objects.
//
// The history of a path is its first-parent chain of commits that change it, oldest
// first; step 0 is the commit that created the path. Each step says which faces the
// commit deleted from the previous version and which it added, with their geometry and
// identity keys, straight from the stored delta (no diffing) whenever the delta was made
// against the previous version, which is how every commit stores it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "objects/ObjectId.h"
#include "objects/RecordKey.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

// Faces with their corners' positions (input units) and identity keys.
struct FaceSet {
  std::vector<uint32_t> faces;               // indices in their version's face order
  std::vector<objects::RecordKey> keys;      // objects::face_keys identity, per face
  std::vector<uint32_t> offsets{0};          // corners of face i: [offsets[i], offsets[i+1])
  std::vector<std::array<double, 3>> corners;
  size_t size() const { return faces.size(); }
};

struct MeshHistoryStep {
  objects::ObjectId commit;
  objects::ObjectId delta;        // the version's delta object
  FaceSet deleted;                // faces of the previous version (indices there)
  FaceSet added;                  // faces of this version (indices here)
  size_t faces = 0, vertices = 0; // size of this version
  bool from_stored_delta = true;  // false if the step had to be computed from meshes
};

// Raises Error(BadRevision) for a bad `revision`, Error(NotFound) if the path never was a
// mesh in the chain.
std::vector<MeshHistoryStep> mesh_history(Repository& repo, const std::string& path,
                                          const std::string& revision = "HEAD");

}  // namespace mvcs::vcs
