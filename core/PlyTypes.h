// PLY's scalar types as its headers spell them, and what each can hold: shared by the
// reader (core/PlyFormat.cpp) and the writer (core/PlyWriter.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/Mesh.h"

namespace mvcs::core::ply {

struct TypeName {
  std::string_view name;
  ScalarType type;
};
// The first spelling of each type is the one written.
constexpr TypeName kTypeNames[] = {
    {"char", ScalarType::Int8},      {"uchar", ScalarType::UInt8},    {"short", ScalarType::Int16},
    {"ushort", ScalarType::UInt16},  {"int", ScalarType::Int32},      {"uint", ScalarType::UInt32},
    {"float", ScalarType::Float32},  {"double", ScalarType::Float64}, {"int8", ScalarType::Int8},
    {"uint8", ScalarType::UInt8},    {"int16", ScalarType::Int16},    {"uint16", ScalarType::UInt16},
    {"int32", ScalarType::Int32},    {"uint32", ScalarType::UInt32},  {"float32", ScalarType::Float32},
    {"float64", ScalarType::Float64}};

inline bool parse_type(std::string_view s, ScalarType& t) {
  for (const TypeName& n : kTypeNames)
    if (n.name == s) return t = n.type, true;
  return false;
}

inline std::string_view type_name(ScalarType t) {
  for (const TypeName& n : kTypeNames)
    if (n.type == t) return n.name;
  return "?";
}

inline size_t type_size(ScalarType t) {
  static constexpr size_t kSize[] = {1, 1, 2, 2, 4, 4, 4, 8};
  return kSize[size_t(t)];
}

inline bool is_integer(ScalarType t) { return t != ScalarType::Float32 && t != ScalarType::Float64; }

inline double type_min(ScalarType t) {
  static constexpr double kMin[] = {-128.0, 0.0, -32768.0, 0.0, -2147483648.0, 0.0, 0.0, 0.0};
  return kMin[size_t(t)];
}

inline double type_max(ScalarType t) {
  static constexpr double kMax[] = {127.0, 255.0, 32767.0, 65535.0, 2147483647.0, 4294967295.0, 0.0, 0.0};
  return kMax[size_t(t)];
}

// What a property is to the mesh: a position coordinate, the face index list, or a Column.
enum class Role : uint8_t { X, Y, Z, Indices, Column };

}  // namespace mvcs::core::ply
