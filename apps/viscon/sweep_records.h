// The shard files of `viscon sweep` (JSON Lines, one record per case; docs/SWEEP_FORMAT.md).
#pragma once

#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "sweep_spec.h"

namespace viscon::app {

/// DIR/shard-I-of-N.jsonl.
std::string shardFileName(const std::string& dir, std::size_t index, std::size_t count);

/// The first keys of case `c`'s record: case, cases, sweep, spec (the digest), scene,
/// file, overrides, sensing.
nlohmann::ordered_json caseHeader(const SweepSpec& spec, const SweepCase& c);

/// "fig3 [uncertainty.control_cone_deg=5] force+position+vision", for progress lines.
std::string caseLabel(const SweepSpec& spec, const SweepCase& c);

/// One record line of `file` (line `line_no`, 1-based): the parsed object. Throws
/// InputError "FILE:LINE: problem" unless it is a JSON object with an integer `case`,
/// `cases`, a string `spec` and a `timing` object.
nlohmann::ordered_json parseRecord(const std::string& line, const std::string& file,
                                   std::size_t line_no);

/// The records of the shard file at `path` (none when it does not exist), by case.
/// Throws InputError naming the file and line when a record is malformed, belongs to
/// another sweep (its digest differs: the sweep or a scene file was edited) or to
/// another shard.
std::map<std::size_t, std::string> readShardFile(const std::string& path, const SweepSpec& spec,
                                                 std::size_t index, std::size_t count);

}  // namespace viscon::app
