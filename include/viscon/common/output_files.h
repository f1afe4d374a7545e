// A command's output files, written all or nothing (docs/ERRORS.md): every path is checked
// before the work starts, every file is written to a temporary file in its own folder, and
// only commit() renames them into place. A command that fails or is interrupted leaves no
// half-written file and no inconsistent set of files; files it would have replaced keep
// their old contents.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace viscon {

class OutputFiles {
 public:
  OutputFiles();
  /// Removes the temporaries of an uncommitted set.
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  /// Checks that `path` can be written and reserves a temporary file beside it (a hidden
  /// ".NAME.tmp-XXXXXX" in the same folder, so that the final rename is atomic). `what`
  /// names where the path came from in messages ("--json"). Throws InputError
  /// "WHAT PATH: problem" when the path is empty, its folder is missing or not writable,
  /// it names a folder, or it was added already. A symbolic link is followed (the
  /// temporary goes beside its target); a device or pipe such as /dev/stdout is written in
  /// place at commit(), since it cannot be renamed onto.
  void add(const std::string& path, const std::string& what);
  /// Checks that the folder `dir` can be written (it exists, or its parent does) and
  /// reserves a temporary folder beside it; files written into temporary(dir) appear in
  /// `dir` at commit(), which creates `dir` when missing (replacing files of the same
  /// names, keeping others). Throws InputError "WHAT DIR: problem".
  void addFolder(const std::string& dir, const std::string& what);
  /// Throws InputError "WHAT PATH: is also an input; expected another file" when an
  /// output added so far is the input file `input` (`what` names the input, e.g. "the
  /// scene"), so that no command overwrites what it reads.
  void refuseInput(const std::string& input, const std::string& what) const;
  /// Writes `bytes` to the temporary of `path` (added before). Throws InputError naming
  /// `path` when writing fails (e.g. the disk is full).
  void write(const std::string& path, std::string_view bytes);
  /// The temporary file of `path` (added before), for writers that take a file name.
  const std::string& temporary(const std::string& path) const;
  /// Renames every temporary onto its path, in the order they were added. Throws
  /// InputError naming the path when a rename fails (the rest are then removed).
  void commit();
  /// Removes every temporary not yet committed.
  void discard() noexcept;

  std::size_t size() const { return entries_.size(); }
  /// Removes the temporaries of every uncommitted OutputFiles in the process: for a
  /// command that a signal ends at once. Safe to call from any thread; waits for a commit
  /// in progress to finish. Returns how many outputs had been committed in the process
  /// (so the caller can say whether any were written).
  static std::size_t discardAll() noexcept;

 private:
  struct Entry {
    std::string key;   ///< the path as added (normalised): what write() and temporary() take
    std::string path;  ///< where the output goes (a link followed)
    std::string temporary;
    bool folder = false;
    /// A device or pipe (/dev/stdout, a FIFO): written in place at commit, from `bytes`.
    bool special = false;
    std::string bytes;
  };
  const Entry& find(const std::string& path) const;
  Entry& find(const std::string& path);
  void discardLocked() noexcept;
  void reserve(const std::string& path, const std::string& what, bool folder);
  static void commitFolder(const Entry& e, std::error_code& ec);

  std::vector<Entry> entries_;
};

}  // namespace viscon
