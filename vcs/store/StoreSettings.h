// How the store packs objects: when a mesh version gets a keyframe, and how hard objects
// are compressed. Plain values; vcs::Repository reads them from the repository's config
// (core.keyframefactor, core.keyframefloor, core.compression, gc.compression).
#pragma once

#include <cstdint>

namespace mvcs::vcs {

struct StoreSettings {
  // A version gets a keyframe when rebuilding it from the last one would cost more than
  // keyframe_factor times its own elements (faces + vertices; see MeshChain.h), and more than
  // keyframe_floor elements in all: about one snapshot's decoding work, never less than a
  // few milliseconds' (tiny meshes need no keyframes at all).
  int keyframe_factor = 12;
  int64_t keyframe_floor = int64_t(1) << 22;
  int compression_level = 3;  // zstd level for new objects (gc uses gc_level)
  int gc_level = 19;
};

}  // namespace mvcs::vcs
