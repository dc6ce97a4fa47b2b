// A commit: a tree, its parents, who and when, a message, and optionally the modelling
// operations recorded while making it (docs/format.md, "Commit").
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "objects/ObjectId.h"
#include "objects/Signature.h"

namespace mvcs::objects {

// One operation an editor recorded (e.g. Blender's steps.jsonl): its name, its category
// tag, the camera position when it ran, and the selected element indices.
struct Operation {
  std::string op;
  std::string tag;
  bool has_camera = false;
  std::array<double, 3> camera{};
  std::vector<uint32_t> selection;
  bool operator==(const Operation&) const = default;
};

struct Commit {
  ObjectId tree;
  std::vector<ObjectId> parents;  // first parent first
  Signature author;
  Signature committer;
  std::string message;
  std::vector<Operation> operations;
  bool operator==(const Commit&) const = default;
};

std::string encode_commit(const Commit& c);
Commit decode_commit(std::string_view bytes);  // throws CorruptObject

}  // namespace mvcs::objects
