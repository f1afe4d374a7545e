// Reading a whole input file (a scene, a plan, a task) with messages that say what went
// wrong: missing, unreadable, a folder, or too large.
#pragma once

#include <cstddef>
#include <string>

namespace viscon {

/// Input files larger than this are refused (a scene of 10,000 obstacles is ~1 MB).
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{256} << 20;

/// Returns the contents of the file at `path`. `what` names the kind of file in messages
/// ("scene file"). Throws InputError "PATH: is a directory; expected a WHAT",
/// "PATH: cannot read the WHAT (REASON)" or "PATH: the WHAT is larger than 256 MiB".
std::string readTextFile(const std::string& path, const std::string& what);

}  // namespace viscon
