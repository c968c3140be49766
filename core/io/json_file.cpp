#include "core/io/json_file.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include "core/common/error.hpp"
#include "core/io/atomic_file.hpp"

namespace wl {

nlohmann::json readJsonFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, "cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseJsonText(file, ss.str());
}

nlohmann::json parseJsonText(const std::filesystem::path& name, std::string_view text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(name, std::string("not valid JSON: ") + e.what(), e.byte);
  } catch (const nlohmann::json::exception& e) {  // e.g. a number beyond double (1e400)
    throw InputError(name, std::string("not valid JSON: ") + e.what());
  }
}

void writeJsonFile(const std::filesystem::path& file, const nlohmann::json& j) {
  AtomicFile f(file);
  f.stream() << j.dump(1) << "\n";
  f.commit();
}

}  // namespace wl
