// What every `shadelab scene` subcommand shares: the output file and the common options (camera,
// lights, area lights, material, state, the object's transform), declared once so a command
// that builds a scene from other geometry offers the very same flags, and the write step
// (.gltf with the buffer embedded, or .glb) with its confirmation line.
#pragma once

#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "src/analysis/generate/options.h"

namespace shadelab::cli {

struct SceneCommonFlags {
  std::string output;
  generate::CommonArgs common;
};

// Declares -o/--output (required) and every common option on `cmd`, in their help groups.
// `defaultLightNote` completes the Lights group's description ("one directional light ...").
void addSceneCommonOptions(
    CLI::App* cmd, SceneCommonFlags& flags,
    const std::string& defaultLightNote = "one directional light (tvertex: a point light)");

// Throws InputError (--output) unless `path` ends in .gltf or .glb; call before building.
void checkSceneOutputPath(const std::string& path);

// Writes `gltf` (as the generate library returns it: its buffer an embedded data URI) to
// `path` atomically: as glTF JSON text for .gltf, as a binary glTF for .glb. Then prints
// "shadelab scene COMMAND: wrote PATH (N vertices, M triangles, K lights)".
void writeSceneFile(const std::string& command, const std::string& path, const nlohmann::json& gltf);

}  // namespace shadelab::cli
