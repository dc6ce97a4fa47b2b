// Bytes of a file layout (core/layout/FileLayout.h), as mesh deltas carry it
// (docs/format.md, "Layout"). The encoding is canonical: equal layouts, equal bytes.
#pragma once

#include "core/layout/FileLayout.h"
#include "objects/ByteReader.h"
#include "objects/ByteWriter.h"

namespace mvcs::objects {

void encode_layout(ByteWriter& w, const core::layout::FileLayout& layout);
// Throws CorruptObject for bytes encode_layout() cannot have written (indices out of
// range, unknown kinds).
core::layout::FileLayout decode_layout(ByteReader& r);

}  // namespace mvcs::objects
