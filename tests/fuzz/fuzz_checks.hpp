#pragma once
// The checks of the fuzz harnesses, shared by the libFuzzer drivers in tests/fuzz/ and
// by the test that replays every input under tests/fuzz/regressions/. Each returns normally for
// an input the loaders handle (a result or their error type) and aborts when a property fails.

#include <cstddef>
#include <cstdint>

namespace flock2::fuzz {

/// Scene loader. Input: scene TOML text, optionally followed by a line "--" and one
/// "key=value" override per line. The loader must return a Scene or throw SceneError; a scene
/// it accepts must round-trip: its resolved TOML parses back to the identical resolved TOML.
void checkSceneInput(const std::uint8_t* data, std::size_t size);

/// Mesh loader. Input: one byte choosing the format (mod 6: OBJ, STL, PLY, glTF, GLB, FBX), then
/// the file's bytes. The loader must return a mesh or throw MeshError; a mesh it returns has
/// finite vertices, in-range indices and at least one triangle, and stands in a world as a
/// static obstacle that rays and distance queries can be made against.
void checkMeshInput(const std::uint8_t* data, std::size_t size);

}  // namespace flock2::fuzz
