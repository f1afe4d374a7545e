#include "viscon/common/output_files.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <utility>

#include "viscon/common/error.h"

namespace viscon {

namespace fs = std::filesystem;

namespace {

// Every live OutputFiles, so that discardAll() can remove their temporaries; one mutex
// guards the registry and every set's entries.
std::mutex& registryMutex() {
  static std::mutex m;
  return m;
}
std::set<OutputFiles*>& registry() {
  static std::set<OutputFiles*> r;
  return r;
}
// Outputs renamed into place so far, in the whole process.
std::size_t& committedCount() {
  static std::size_t n = 0;
  return n;
}

// The permissions a plain new file gets (0666 less the umask), read once: mkstemp makes
// its files private (0600), which the renamed output should not be.
mode_t newFileMode() {
  static const mode_t mode = [] {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return static_cast<mode_t>(0666 & ~mask);
  }();
  return mode;
}

std::string errnoText() { return std::strerror(errno); }

// The file or folder a path names: "out/" and "./out" both name "out".
fs::path target(const std::string& path) {
  const fs::path p = fs::path(path).lexically_normal();
  return p.has_filename() ? p : p.parent_path();
}

}  // namespace

OutputFiles::OutputFiles() {
  const std::lock_guard lock(registryMutex());
  registry().insert(this);
}

OutputFiles::~OutputFiles() {
  const std::lock_guard lock(registryMutex());
  discardLocked();
  registry().erase(this);
}

void OutputFiles::add(const std::string& path, const std::string& what) {
  reserve(path, what, false);
}

void OutputFiles::addFolder(const std::string& dir, const std::string& what) {
  reserve(dir, what, true);
}

// Checks the path and creates its temporary: a file (mkstemp) or a folder (mkdtemp).
void OutputFiles::reserve(const std::string& path, const std::string& what, bool folder) {
  const std::string who = what.empty() ? path : what + " " + path;
  if (path.empty()) throw InputError(what + ": expected a name, got an empty one");
  if (!fs::path(path).lexically_normal().has_filename() && !folder)
    throw InputError(who + ": expected a file name, not a folder");
  std::error_code ec;
  fs::path base = target(path);
  // A device or pipe is written in place; a link to a file is followed to it.
  const fs::file_status st = fs::status(base, ec);
  const bool special = !folder && fs::exists(st) && !fs::is_regular_file(st) &&
                       !fs::is_directory(st);
  if (!special && fs::is_symlink(base, ec)) base = fs::weakly_canonical(base, ec);
  const fs::path name_part = base.filename();
  const fs::path dir = base.has_parent_path() ? base.parent_path() : fs::path(".");
  if (!fs::exists(dir, ec))
    throw InputError(who + ": the folder '" + dir.string() + "' does not exist");
  if (!fs::is_directory(dir, ec))
    throw InputError(who + ": '" + dir.string() + "' is not a folder");
  if (!folder && fs::is_directory(base, ec))
    throw InputError(who + ": is a directory; expected a file name");
  if (folder && fs::exists(base, ec) && !fs::is_directory(base, ec))
    throw InputError(who + ": is a file; expected a folder");
  const std::lock_guard lock(registryMutex());
  for (const Entry& e : entries_)
    if (fs::weakly_canonical(e.path, ec) == fs::weakly_canonical(base, ec))
      throw InputError(who + ": the same name is given for two outputs");
  if (special) {
    if (::access(base.c_str(), W_OK) != 0)
      throw InputError(who + ": cannot write (" + errnoText() + ")");
    entries_.push_back({target(path).string(), base.string(), "", false, true, ""});
    return;
  }
  std::string name = name_part.string();
  name.insert(name.begin(), '.');
  name.append(".tmp-XXXXXX");
  std::string pattern = (dir / name).string();
  if (folder) {
    if (!::mkdtemp(pattern.data()))
      throw InputError(who + ": cannot write in the folder '" + dir.string() + "' (" +
                       errnoText() + ")");
  } else {
    const int fd = ::mkstemp(pattern.data());
    if (fd < 0)
      throw InputError(who + ": cannot write in the folder '" + dir.string() + "' (" +
                       errnoText() + ")");
    ::fchmod(fd, newFileMode());
    ::close(fd);
  }
  entries_.push_back({target(path).string(), base.string(), pattern, folder, false, ""});
}

void OutputFiles::refuseInput(const std::string& input, const std::string& what) const {
  const std::lock_guard lock(registryMutex());
  for (const Entry& e : entries_) {
    std::error_code ec;
    if (fs::equivalent(e.path, input, ec))
      throw InputError(e.path + ": is " + what + " (an input); expected another output file");
  }
}

const OutputFiles::Entry& OutputFiles::find(const std::string& path) const {
  const std::string key = target(path).string();
  for (const Entry& e : entries_)
    if (e.key == key) return e;
  throw InternalError("OutputFiles: '" + path + "' was not added");
}

OutputFiles::Entry& OutputFiles::find(const std::string& path) {
  return const_cast<Entry&>(std::as_const(*this).find(path));
}

const std::string& OutputFiles::temporary(const std::string& path) const {
  const std::lock_guard lock(registryMutex());
  const Entry& e = find(path);
  if (e.special) throw InternalError("OutputFiles: '" + path + "' is written in place");
  return e.temporary;
}

namespace {

void writeFile(const std::string& file, std::string_view bytes, const std::string& name) {
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f) throw InputError(name + ": cannot write (" + errnoText() + ")");
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  const int saved = errno;
  if (std::fclose(f) != 0 || !ok)
    throw InputError(name + ": writing failed (" + std::strerror(ok ? errno : saved) + ")");
}

}  // namespace

void OutputFiles::write(const std::string& path, std::string_view bytes) {
  std::string temp;
  {
    const std::lock_guard lock(registryMutex());
    Entry& e = find(path);
    if (e.special) {
      e.bytes.assign(bytes);
      return;
    }
    temp = e.temporary;
  }
  writeFile(temp, bytes, path);
}

void OutputFiles::commit() {
  const std::lock_guard lock(registryMutex());
  while (!entries_.empty()) {
    const Entry e = entries_.front();
    std::error_code ec;
    if (e.special) {
      try {
        writeFile(e.path, e.bytes, e.path);
      } catch (const InputError&) {
        discardLocked();
        throw;
      }
    } else if (e.folder) {
      commitFolder(e, ec);
    } else {
      fs::rename(e.temporary, e.path, ec);
    }
    if (ec) {
      discardLocked();
      throw InputError(e.path + ": cannot write (" + ec.message() + ")");
    }
    entries_.erase(entries_.begin());
    ++committedCount();
  }
}

void OutputFiles::discard() noexcept {
  const std::lock_guard lock(registryMutex());
  discardLocked();
}

void OutputFiles::discardLocked() noexcept {
  for (const Entry& e : entries_) {
    std::error_code ec;
    if (e.special) continue;
    if (e.folder)
      fs::remove_all(e.temporary, ec);
    else
      ::unlink(e.temporary.c_str());
  }
  entries_.clear();
}

// A new folder is renamed into place whole; into an existing one each file is renamed.
void OutputFiles::commitFolder(const Entry& e, std::error_code& ec) {
  if (!fs::exists(e.path, ec)) {
    fs::rename(e.temporary, e.path, ec);
    return;
  }
  for (const fs::directory_entry& f : fs::directory_iterator(e.temporary, ec)) {
    fs::rename(f.path(), fs::path(e.path) / f.path().filename(), ec);
    if (ec) return;
  }
  if (!ec) fs::remove_all(e.temporary, ec);
}

std::size_t OutputFiles::discardAll() noexcept {
  const std::lock_guard lock(registryMutex());
  for (OutputFiles* o : registry()) o->discardLocked();
  return committedCount();
}

}  // namespace viscon
