// An annotated tag: a name and message attached to an object (docs/format.md, "Tag").
#pragma once

#include <string>
#include <string_view>

#include "objects/ObjectId.h"
#include "objects/ObjectType.h"
#include "objects/Signature.h"

namespace mvcs::objects {

struct Tag {
  ObjectId object;
  ObjectType type = ObjectType::Commit;
  std::string name;
  Signature tagger;
  std::string message;
  bool operator==(const Tag&) const = default;
};

std::string encode_tag(const Tag& t);
Tag decode_tag(std::string_view bytes);  // throws CorruptObject

}  // namespace mvcs::objects
