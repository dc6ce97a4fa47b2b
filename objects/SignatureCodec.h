// The byte form of a Signature, shared by commits and tags.
#pragma once

#include "objects/ByteReader.h"
#include "objects/ByteWriter.h"
#include "objects/Signature.h"

namespace mvcs::objects {

void write_signature(ByteWriter& w, const Signature& s);
Signature read_signature(ByteReader& r);

}  // namespace mvcs::objects
