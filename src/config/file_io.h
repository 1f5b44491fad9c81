#pragma once
// Files a command reads or writes, checked before any work starts (docs/robustness.md):
//  - input text files (experiment, sweep, evolve files, reference CSVs) must be regular files
//    of at most kMaxInputFileBytes, so /dev/zero, a FIFO or a huge file fail at once;
//  - outputs must be writable where they are, and never the same file as an input, a store
//    (or one of its SQLite side files) or another output: compared by file identity
//    (st_dev/st_ino) when both exist, by the symlink-resolved path otherwise;
//  - outputs are written through symbolic links (the link stays, its target is replaced),
//    under a temporary name renamed into place; "-" is standard output, and character
//    devices and FIFOs (/dev/null, a pipe from the shell) are written directly.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sf {

/// Largest experiment, sweep or evolve file (or reference CSV) accepted: 1 MiB.
inline constexpr std::uintmax_t kMaxInputFileBytes = 1024 * 1024;

/// The text of an input file; `what` names it in errors ("experiment file"). Throws
/// ConfigError "PATH: ..." for a missing or unreadable file, a directory, anything that is not
/// a regular file (a FIFO, a device) and a file larger than kMaxInputFileBytes.
std::string read_input_file(const std::string& path, std::string_view what);

/// Where a write to `path` lands: the symbolic links of its last component followed
/// (relative targets against the link's directory; at most 40), then made absolute with the
/// existing part canonical. Never throws.
std::filesystem::path resolved_path(const std::string& path);

/// True if `a` and `b` are the same file: equal st_dev and st_ino when both exist, else equal
/// resolved paths.
bool same_file(const std::string& a, const std::string& b);

/// True for "-", /dev/stdout (and its /dev/fd, /proc spellings) and links to them.
bool is_standard_output(const std::string& path);

/// A path with what it is, for messages: {"--events", "out.csv"}, {"the experiment file", ...}.
struct NamedPath {
  std::string what;
  std::string path;
};

/// Refuses, with a ConfigError naming both, any output that is the same file as an input, a
/// store or one of the store's -wal, -shm or -journal files, or another output. "-" (standard
/// output) given twice is refused too.
void check_distinct_paths(const std::vector<NamedPath>& inputs,
                          const std::vector<NamedPath>& stores,
                          const std::vector<NamedPath>& outputs);

/// An output file can be written: not empty, not a directory, block device or socket; an
/// existing file is writable; its directory exists and is writable (for the temporary file).
/// "-" (standard output) passes when `allow_stdout`. Throws ConfigError "FLAG PATH: ...".
void check_output_file(std::string_view flag, const std::string& path, bool allow_stdout = false);

/// An output directory can be used: an existing one is a directory and writable; a missing
/// one can be created (its nearest existing ancestor is a writable directory).
void check_output_dir(std::string_view flag, const std::string& dir);

/// A store file (--db) can be opened for writing: an existing one is a regular file (or a
/// link to one), readable and writable, in a writable directory (SQLite puts its -wal and
/// -shm files beside it); a new one goes into an existing writable directory.
void check_store_target(const std::string& path);

/// A file being written: a temporary file beside the (symlink-resolved) target, renamed over
/// it by commit() and removed if the object dies first. "-" writes to standard output,
/// character devices and FIFOs are written directly. Errors throw ConfigError naming `path`.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream();
  /// Flushes and moves the file into place; throws ConfigError (disk full, ...).
  void commit();

 private:
  std::string path_;       ///< as given (for messages)
  std::string target_;     ///< resolved destination
  std::string temporary_;  ///< empty when written directly
  std::ofstream file_;
  std::ostream* out_ = nullptr;
  bool committed_ = false;
};

/// OutputFile with the whole text at once.
void write_output_file(const std::string& path, std::string_view text);

}  // namespace sf
