// On-disk cache of generated meshes: one binary file per (geometry, parameters, size, kind), so a
// scene that is checked, meshed and run meshes once. Internal to geometry.cpp; tests use it too.
#pragma once

#include "workbench/geometry/mesh.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace sb {

/// 64-bit FNV-1a hash of `text` as 16 hex digits (stable across runs and machines).
std::string fnv1a_hex(const std::string& text);

/// The mesh stored at `file`, or nothing if the file is absent, truncated or of another format
/// version (the caller then meshes again and overwrites it).
std::optional<Mesh> read_mesh_cache(const std::filesystem::path& file);

/// Writes `mesh` to `file` atomically (a temporary file in the same folder, then rename), so a
/// concurrent reader never sees half a file.
void write_mesh_cache(const std::filesystem::path& file, const Mesh& mesh);

} // namespace sb
