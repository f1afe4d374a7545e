// `viscon sweep merge DIR`: every shard file's records joined into one table, in case order
// (docs/SWEEP_FORMAT.md).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>

#include "sweep_command.h"
#include "sweep_records.h"
#include "viscon/common/error.h"
#include "viscon/common/output_files.h"
#include "viscon/common/text_file.h"

namespace viscon::app {

namespace {

using Json = nlohmann::ordered_json;

struct Record {
  Json json;
  std::string where;  // FILE:LINE
};

std::vector<std::string> shardFiles(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(dir + ": not a folder; expected the --out folder of `viscon sweep`");
  static const std::regex kName(R"(shard-[0-9]+-of-[0-9]+\.jsonl)");
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (std::regex_match(e.path().filename().string(), kName)) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty())
    throw InputError(dir +
                     ": no shard files (shard-I-of-N.jsonl); expected the --out folder "
                     "of `viscon sweep`");
  return files;
}

Json withoutTiming(Json j) {
  j.erase("timing");
  return j;
}

// Every record by case; refuses records of different sweeps and differing duplicates.
std::map<std::size_t, Record> readAll(const std::vector<std::string>& files) {
  std::map<std::size_t, Record> cases;
  const Record* first = nullptr;
  for (const std::string& file : files) {
    std::istringstream in(readTextFile(file, "sweep shard file"));
    std::size_t line_no = 0;
    for (std::string line; std::getline(in, line);) {
      if (++line_no, line.empty()) continue;
      Record r{parseRecord(line, file, line_no), file + ":" + std::to_string(line_no)};
      if (first &&
          (r.json["spec"] != first->json["spec"] || r.json["cases"] != first->json["cases"]))
        throw InputError(r.where + ": a record of another sweep than " + first->where +
                         " (digest " + r.json["spec"].get<std::string>() + " vs " +
                         first->json["spec"].get<std::string>() +
                         "); expected one sweep per folder");
      const std::size_t c = r.json["case"].get<std::size_t>();
      const auto [it, fresh] = cases.emplace(c, r);
      if (!fresh && withoutTiming(it->second.json) != withoutTiming(r.json))
        throw InputError(r.where + ": case " + std::to_string(c) + " differs from " +
                         it->second.where + "; expected the same result from every run");
      if (!first) first = &cases.begin()->second;
    }
  }
  return cases;
}

void checkComplete(const std::map<std::size_t, Record>& cases, const std::string& dir) {
  const std::size_t total = cases.begin()->second.json["cases"].get<std::size_t>();
  if (cases.size() == total) return;
  std::string missing;
  std::size_t shown = 0;
  for (std::size_t c = 0; c < total && shown < 5; ++c)
    if (!cases.count(c)) {
      if (shown++) missing += ", ";
      missing += std::to_string(c);
    }
  throw InputError(dir + ": " + std::to_string(total - cases.size()) + " of " +
                   std::to_string(total) + " cases have no record (" + missing +
                   (total - cases.size() > shown ? ", ..." : "") +
                   "); expected every shard run to the end");
}

std::string inflateName(const Json& k) {
  std::ostringstream s;
  s << k.get<double>();
  return s.str();
}

// The table: one row per case, columns in a fixed order (docs/SWEEP_FORMAT.md).
Json tableRows(const std::map<std::size_t, Record>& cases, std::vector<std::string>& columns) {
  std::vector<std::string> inflates;
  for (const auto& [c, r] : cases)
    for (const Json& sim : r.json["simulations"])
      if (std::find(inflates.begin(), inflates.end(), inflateName(sim["inflate"])) ==
          inflates.end())
        inflates.push_back(inflateName(sim["inflate"]));
  columns = {"case", "file"};
  for (const auto& [key, v] : cases.begin()->second.json["overrides"].items())
    columns.push_back(key);
  for (const char* c :
       {"sensing", "status", "steps", "backprojections", "first_preimage_size", "seed"})
    columns.push_back(c);
  for (const std::string& k : inflates)
    for (const char* c : {"success_rate_x", "successes_x", "trials_x"}) columns.push_back(c + k);
  columns.push_back("message");
  columns.push_back("planning_ms");  // last: the one column that differs between runs
  Json rows = Json::array();
  for (const auto& [c, r] : cases) {
    const Json& j = r.json;
    Json row;
    row["case"] = j["case"];
    row["file"] = j["file"];
    for (const auto& [key, v] : j["overrides"].items()) row[key] = v;
    std::string sensing;
    for (const Json& s : j["sensing"]) {
      if (!sensing.empty()) sensing += "+";
      sensing += s.get<std::string>();
    }
    row["sensing"] = sensing;
    for (const char* key : {"status", "steps", "backprojections", "first_preimage_size", "seed"})
      row[key] = j[key];
    for (const Json& sim : j["simulations"]) {
      const std::string k = inflateName(sim["inflate"]);
      if (sim.contains("error")) continue;
      const double n = sim["trials"].get<double>();
      row["success_rate_x" + k] = n > 0 ? sim["successes"].get<double>() / n : 0.0;
      row["successes_x" + k] = sim["successes"];
      row["trials_x" + k] = sim["trials"];
    }
    row["message"] = j["message"];
    row["planning_ms"] = j["timing"]["planning_ms"];
    rows.push_back(row);
  }
  return rows;
}

std::string csvField(const Json& v) {
  if (v.is_null()) return "";
  const std::string s = v.is_string() ? v.get<std::string>() : v.dump();
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string{ch};
  return q + "\"";
}

std::string csv(const Json& rows, const std::vector<std::string>& columns) {
  std::string out;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) out += ",";
    out += csvField(columns[i]);
  }
  out += "\n";
  for (const Json& row : rows) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (i) out += ",";
      if (row.contains(columns[i])) out += csvField(row[columns[i]]);
    }
    out += "\n";
  }
  return out;
}

}  // namespace

int runSweepMerge(const SweepMergeArgs& args) {
  const std::vector<std::string> files = shardFiles(args.dir);
  const std::string csv_path = (std::filesystem::path(args.dir) / "table.csv").string();
  const std::string json_path = (std::filesystem::path(args.dir) / "table.json").string();
  OutputFiles outputs;
  outputs.add(csv_path, "the table");
  outputs.add(json_path, "the table");
  const std::map<std::size_t, Record> cases = readAll(files);
  checkComplete(cases, args.dir);
  std::vector<std::string> columns;
  const Json rows = tableRows(cases, columns);
  const Json& first = cases.begin()->second.json;
  Json table;
  table["format"] = "viscon-sweep-table/1";
  table["sweep"] = first["sweep"];
  table["spec"] = first["spec"];
  table["cases"] = cases.size();
  table["columns"] = columns;
  table["rows"] = rows;
  outputs.write(csv_path, csv(rows, columns));
  outputs.write(json_path, table.dump(1) + "\n");
  outputs.commit();
  std::printf("merged %zu case(s) of sweep %s from %zu shard file(s); wrote %s and %s\n",
              cases.size(), first["sweep"].get<std::string>().c_str(), files.size(),
              csv_path.c_str(), json_path.c_str());
  return 0;
}

}  // namespace viscon::app
