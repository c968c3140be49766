#pragma once
// What evaluate uses from a simulated mission's truth/truth.json, read defensively (keys
// the simulator may or may not write; docs/metrics.md lists them):
//  - characteristic_lengths {L_m, W_m, D_m} (reported next to the measured ones);
//  - structure.waterline_split_m: the structure-frame z of the waterline (D is measured
//    from it; 0 when absent);
//  - seabed_faces or structure_faces ([first, count]): which faces of structure.ply are
//    sea bed rather than structure (left out, see docs/metrics.md). The simulator keeps
//    the sea bed out of structure.ply; an optional truth/seabed.ply in the structure
//    frame is appended as sea bed by evaluateDirectories.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/eval/characteristic_lengths.hpp"
#include "core/geometry/mesh.hpp"

namespace wl {

struct TruthDescription {
  std::optional<CharacteristicLengths> declared_lengths;
  std::vector<std::uint8_t> structure_faces;  // empty = every face is structure
  std::string structure_rule;                 // how structure_faces was decided
  std::string scene;                          // "scene" key when present
  double waterline_z_m = 0;
};

// Appends sea bed faces (flagged submerged, not structure) to a truth mesh and its
// description.
void appendSeabed(TriangleMesh& truth_mesh, TruthDescription& d, const TriangleMesh& seabed,
                  const std::string& rule);

// Throws InputError when the file cannot be read or is not a JSON object, or when a key
// that is present has the wrong type or an impossible value.
nlohmann::json readTruthJson(const std::filesystem::path& file);

TruthDescription describeTruth(const nlohmann::json& truth_json, const TriangleMesh& truth_mesh,
                               const std::filesystem::path& file_for_errors);

}  // namespace wl
