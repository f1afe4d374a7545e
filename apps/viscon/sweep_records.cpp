#include "sweep_records.h"

#include <filesystem>
#include <sstream>

#include "viscon/common/error.h"
#include "viscon/common/text_file.h"

namespace viscon::app {

using Json = nlohmann::ordered_json;

std::string shardFileName(const std::string& dir, std::size_t index, std::size_t count) {
  return (std::filesystem::path(dir) /
          ("shard-" + std::to_string(index) + "-of-" + std::to_string(count) + ".jsonl"))
      .string();
}

Json caseHeader(const SweepSpec& spec, const SweepCase& c) {
  Json j;
  j["case"] = c.index;
  j["cases"] = spec.caseCount();
  j["sweep"] = spec.name;
  j["spec"] = spec.digest;
  j["file"] = spec.scenes[c.scene];
  Json overrides = Json::object();
  for (std::size_t k = 0; k < spec.grid.size(); ++k)
    overrides[spec.grid[k].key] = Json::parse(spec.grid[k].json[c.values[k]]);
  j["overrides"] = overrides;
  Json sensing = Json::array();
  for (Sensing s : spec.sensings[c.sensing]) sensing.push_back(std::string(toString(s)));
  j["sensing"] = sensing;
  return j;
}

std::string caseLabel(const SweepSpec& spec, const SweepCase& c) {
  std::string s = spec.scenes[c.scene];
  if (!spec.grid.empty()) {
    s += " [";
    for (std::size_t k = 0; k < spec.grid.size(); ++k) {
      if (k) s += ", ";
      s += spec.grid[k].key + "=" + spec.grid[k].yaml[c.values[k]];
    }
    s += "]";
  }
  s += " ";
  const auto& sensing = spec.sensings[c.sensing];
  for (std::size_t i = 0; i < sensing.size(); ++i) {
    if (i) s += "+";
    s += toString(sensing[i]);
  }
  return s;
}

Json parseRecord(const std::string& line, const std::string& file, std::size_t line_no) {
  const std::string where = file + ":" + std::to_string(line_no);
  Json j = Json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw InputError(where + ": not a JSON object; expected one sweep record per line");
  for (const char* key : {"case", "cases"})
    if (!j.contains(key) || !j[key].is_number_unsigned())
      throw InputError(where + ": " + key + ": missing or not an integer >= 0");
  if (!j.contains("spec") || !j["spec"].is_string())
    throw InputError(where + ": spec: missing or not a string");
  if (!j.contains("timing") || !j["timing"].is_object())
    throw InputError(where + ": timing: missing or not an object");
  if (j["case"].get<std::size_t>() >= j["cases"].get<std::size_t>())
    throw InputError(where + ": case " + j["case"].dump() + " is not below cases " +
                     j["cases"].dump());
  return j;
}

std::map<std::size_t, std::string> readShardFile(const std::string& path, const SweepSpec& spec,
                                                 std::size_t index, std::size_t count) {
  std::map<std::size_t, std::string> lines;
  if (!std::filesystem::exists(path)) return lines;
  std::istringstream in(readTextFile(path, "sweep shard file"));
  std::size_t line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.empty()) continue;
    const Json j = parseRecord(line, path, line_no);
    const std::string where = path + ":" + std::to_string(line_no);
    if (j["spec"] != spec.digest || j["cases"] != spec.caseCount())
      throw InputError(where + ": a record of another sweep (digest " +
                       j["spec"].get<std::string>() + ", expected " + spec.digest + " of " +
                       spec.path +
                       "; was it or a scene edited?); expected another --out or "
                       "the file removed");
    const std::size_t c = j["case"].get<std::size_t>();
    if (c % count != index)
      throw InputError(where + ": case " + std::to_string(c) + " is not in shard " +
                       std::to_string(index) + "/" + std::to_string(count));
    lines[c] = line;
  }
  return lines;
}

}  // namespace viscon::app
