#include "core/eval/truth_description.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"

namespace wl {
namespace {

using nlohmann::json;

const json* find(const json& j, std::initializer_list<const char*> keys) {
  for (const char* k : keys)
    if (j.is_object() && j.contains(k)) return &j.at(k);
  return nullptr;
}

double number(const json& v, const std::filesystem::path& file, const std::string& key) {
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw InputError(file, "key '" + key + "' must be a finite number");
  return v.get<double>();
}

std::optional<CharacteristicLengths> lengths(const json& j, const std::filesystem::path& file) {
  const json* c = find(j, {"characteristic_lengths", "characteristic_lengths_m"});
  if (!c) return std::nullopt;
  if (!c->is_object()) throw InputError(file, "key 'characteristic_lengths' must be an object");
  CharacteristicLengths out;
  double* dst[3] = {&out.L_m, &out.W_m, &out.D_m};
  const char* names[3][3] = {{"L_m", "L", "l_m"}, {"W_m", "W", "w_m"}, {"D_m", "D", "d_m"}};
  for (int a = 0; a < 3; ++a) {
    const json* v = find(*c, {names[a][0], names[a][1], names[a][2]});
    if (!v) return std::nullopt;  // partial: not usable, not an error
    // Either a number or an object carrying "value_m" (with a description next to it).
    const json& num = v->is_object() && v->contains("value_m") ? v->at("value_m") : *v;
    *dst[a] = number(num, file, std::string("characteristic_lengths.") + names[a][0]);
    if (!(*dst[a] > 0))
      throw InputError(file,
                       std::string("characteristic_lengths.") + names[a][0] + " must be positive");
  }
  return out;
}

// Face range [first, first + count) from [first, count] or {"first":..,"count":..}.
bool faceRange(const json& v, std::size_t faces, const std::filesystem::path& file,
               const std::string& key, std::size_t& first, std::size_t& count) {
  const json* f = nullptr;
  const json* c = nullptr;
  if (v.is_array() && v.size() == 2) {
    f = &v[0];
    c = &v[1];
  } else if (v.is_object() && v.contains("first") && v.contains("count")) {
    f = &v.at("first");
    c = &v.at("count");
  } else {
    throw InputError(file, "key '" + key + "' must be [first, count] or {\"first\", \"count\"}");
  }
  if (!f->is_number_unsigned() || !c->is_number_unsigned())
    throw InputError(file, "key '" + key + "' must hold non-negative integers");
  first = f->get<std::size_t>();
  count = c->get<std::size_t>();
  if (first > faces || count > faces - first)
    throw InputError(
        file, "key '" + key + "' names faces beyond the truth mesh's " + std::to_string(faces));
  return true;
}

void structureFaces(const json& j, const TriangleMesh& mesh, const std::filesystem::path& file,
                    TruthDescription& out) {
  const std::size_t nf = mesh.faces.size();
  if (const json* v = find(j, {"seabed_faces", "sea_bed_faces"})) {
    std::size_t first = 0, count = 0;
    faceRange(*v, nf, file, "seabed_faces", first, count);
    out.structure_faces.assign(nf, 1);
    for (std::size_t f = first; f < first + count; ++f) out.structure_faces[f] = 0;
    out.structure_rule =
        "truth.json seabed_faces [" + std::to_string(first) + ", +" + std::to_string(count) + ")";
    return;
  }
  if (const json* v = find(j, {"structure_faces"})) {
    std::size_t first = 0, count = 0;
    faceRange(*v, nf, file, "structure_faces", first, count);
    out.structure_faces.assign(nf, 0);
    for (std::size_t f = first; f < first + count; ++f) out.structure_faces[f] = 1;
    out.structure_rule = "truth.json structure_faces [" + std::to_string(first) + ", +" +
                         std::to_string(count) + ")";
    return;
  }
  out.structure_rule = "every truth face is structure (truth.json marks no sea bed)";
}

}  // namespace

json readTruthJson(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot open the file (missing truth of a simulated mission?)");
  std::stringstream ss;
  ss << in.rdbuf();
  const json j = parseJsonText(file, ss.str());
  if (!j.is_object()) throw InputError(file, "top level must be a JSON object");
  return j;
}

TruthDescription describeTruth(const json& j, const TriangleMesh& mesh,
                               const std::filesystem::path& file) {
  TruthDescription out;
  if (const json* s = find(j, {"scene"}); s && s->is_string()) out.scene = s->get<std::string>();
  out.declared_lengths = lengths(j, file);
  if (const json* st = find(j, {"structure"}); st && st->is_object())
    if (const json* w = find(*st, {"waterline_split_m"}))
      out.waterline_z_m = number(*w, file, "structure.waterline_split_m");
  structureFaces(j, mesh, file, out);
  return out;
}

void appendSeabed(TriangleMesh& mesh, TruthDescription& d, const TriangleMesh& seabed,
                  const std::string& rule) {
  seabed.checkConsistent();
  if (d.structure_faces.empty()) d.structure_faces.assign(mesh.faces.size(), 1);
  if (mesh.face_submerged.empty()) mesh.face_submerged.assign(mesh.faces.size(), 0);
  const int base = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), seabed.vertices.begin(), seabed.vertices.end());
  if (!mesh.vertex_normals.empty())
    mesh.vertex_normals.resize(mesh.vertices.size(), Eigen::Vector3f::UnitZ());
  for (const auto& f : seabed.faces) mesh.faces.emplace_back(f + Eigen::Vector3i::Constant(base));
  mesh.face_submerged.resize(mesh.faces.size(), 1);
  d.structure_faces.resize(mesh.faces.size(), 0);
  d.structure_rule =
      d.structure_rule.rfind("every", 0) == 0 ? rule : d.structure_rule + "; " + rule;
}

}  // namespace wl
