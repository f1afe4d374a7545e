#include "viscon/common/text_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "viscon/common/error.h"

namespace viscon {

std::string readTextFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  // A folder opens as an empty stream on Linux; say what it is instead.
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a directory; expected a " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the " + what + " (" + std::strerror(errno) + ")");
  std::ostringstream text;
  char buf[1 << 16];
  std::size_t total = 0;
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    total += static_cast<std::size_t>(in.gcount());
    if (total > kMaxInputFileBytes)
      throw InputError(path + ": the " + what + " is larger than 256 MiB");
    text.write(buf, in.gcount());
  }
  if (in.bad()) throw InputError(path + ": reading the " + what + " failed");
  return text.str();
}

}  // namespace viscon
