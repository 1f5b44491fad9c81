#include "config/file_io.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <optional>

#include "config/config.h"

namespace sf {

namespace {

namespace fs = std::filesystem;

constexpr int kMaxLinks = 40;

std::optional<struct stat> stat_of(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  return st;
}

std::string kind_of(const struct stat& st) {
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  return "not a regular file";
}

int stream_named(const std::string& path) {
  if (path == "-" || path == "/dev/stdout" || path == "/dev/fd/1" || path == "/proc/self/fd/1")
    return 1;
  if (path == "/dev/stderr" || path == "/dev/fd/2" || path == "/proc/self/fd/2") return 2;
  return 0;
}

/// 1 for standard output, 2 for standard error ("-", their /dev and /proc names, or a link
/// to one of those), else 0.
int standard_stream(const std::string& path) {
  if (const int stream = stream_named(path)) return stream;
  std::error_code ec;
  fs::path p(path);
  for (int i = 0; i < kMaxLinks; ++i) {
    if (!fs::is_symlink(fs::symlink_status(p, ec)) || ec) return 0;
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) return 0;
    p = target.is_absolute() ? target : p.parent_path() / target;
    if (const int stream = stream_named(p.lexically_normal().string())) return stream;
  }
  return 0;
}

/// Written in place (no temporary file): character devices, FIFOs, and anything reached
/// through /dev or /proc (e.g. /dev/fd/63 from the shell's process substitution).
bool written_directly(const std::string& path) {
  if (const auto st = stat_of(path); st && (S_ISCHR(st->st_mode) || S_ISFIFO(st->st_mode)))
    return true;
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  if (ec) return false;
  for (int i = 0; i <= kMaxLinks; ++i) {
    const std::string text = p.lexically_normal().string();
    if (text.rfind("/dev/", 0) == 0 || text.rfind("/proc/", 0) == 0) return true;
    if (!fs::is_symlink(fs::symlink_status(p, ec)) || ec) break;
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) break;
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  return false;
}

std::string shown(const std::string& path) { return quote_input(path); }

std::string parent_shown(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : shown(parent.string());
}

/// Throws unless `dir` (the resolved parent of a file to create) is a writable directory.
void require_writable_parent(std::string_view flag, const std::string& path, const fs::path& dir,
                             std::string_view purpose) {
  const std::string prefix = flag.empty() ? shown(path) : fmt::format("{} {}", flag, shown(path));
  const std::string dir_text = dir.empty() ? "." : dir.string();
  const auto st = stat_of(dir_text);
  if (!st) throw ConfigError(fmt::format("{}: no directory {}", prefix, parent_shown(path)));
  if (!S_ISDIR(st->st_mode))
    throw ConfigError(fmt::format("{}: {} is not a directory", prefix, parent_shown(path)));
  if (access(dir_text.c_str(), W_OK | X_OK) != 0) {
    std::error_code ec;
    const bool link = fs::is_symlink(fs::symlink_status(path, ec));  // then name the target's
    throw ConfigError(fmt::format("{}: the directory {} is not writable ({}){}", prefix,
                                  link ? shown(dir_text) : parent_shown(path), std::strerror(errno),
                                  purpose));
  }
}

}  // namespace

bool is_standard_output(const std::string& path) { return standard_stream(path) == 1; }

std::string read_input_file(const std::string& path, std::string_view what) {
  if (path.empty()) throw ConfigError(fmt::format("cannot open {}: empty file name", what));
  const auto st = stat_of(path);
  if (!st)
    throw ConfigError(
        fmt::format("{}: cannot open {}: {}", shown(path), what, std::strerror(errno)));
  if (!S_ISREG(st->st_mode))
    throw ConfigError(
        fmt::format("{}: cannot open {}: {}, not a regular file", shown(path), what, kind_of(*st)));
  const auto limit_error = [&](std::uintmax_t size) {
    return ConfigError(fmt::format("{}: the {} is {}{} bytes, more than the {} byte (1 MiB) limit",
                                   shown(path), what, size > kMaxInputFileBytes ? "" : "over ",
                                   size, kMaxInputFileBytes));
  };
  if (static_cast<std::uintmax_t>(st->st_size) > kMaxInputFileBytes)
    throw limit_error(static_cast<std::uintmax_t>(st->st_size));
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ConfigError(
        fmt::format("{}: cannot open {}: {}", shown(path), what, std::strerror(errno)));
  std::string text(kMaxInputFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxInputFileBytes) throw limit_error(text.size());  // grew meanwhile
  if (in.bad()) throw ConfigError(fmt::format("{}: cannot read {}", shown(path), what));
  return text;
}

fs::path resolved_path(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  if (ec) return fs::path(path);
  for (int i = 0; i < kMaxLinks; ++i) {
    if (!fs::is_symlink(fs::symlink_status(p, ec)) || ec) break;
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) break;
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  fs::path canonical = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : canonical;
}

bool same_file(const std::string& a, const std::string& b) {
  const int stream_a = standard_stream(a), stream_b = standard_stream(b);
  if (stream_a || stream_b) return stream_a == stream_b;
  const auto sa = stat_of(a), sb = stat_of(b);
  if (sa && sb) return sa->st_dev == sb->st_dev && sa->st_ino == sb->st_ino;
  return resolved_path(a) == resolved_path(b);
}

void check_distinct_paths(const std::vector<NamedPath>& inputs,
                          const std::vector<NamedPath>& stores,
                          const std::vector<NamedPath>& outputs) {
  std::vector<NamedPath> taken = inputs;
  for (const auto& store : stores) {
    taken.push_back(store);
    for (const char* suffix : {"-wal", "-shm", "-journal"})
      taken.push_back({fmt::format("the {} file of {}", suffix, store.what), store.path + suffix});
  }
  std::vector<NamedPath> earlier;  // the outputs before this one
  for (const auto& output : outputs) {
    if (output.path.empty()) continue;
    for (const auto& other : taken)
      if (!other.path.empty() && same_file(output.path, other.path))
        throw ConfigError(fmt::format(
            "{} {}: is {}{}; choose another output", output.what, shown(output.path), other.what,
            other.path == output.path ? "" : fmt::format(" ({})", shown(other.path))));
    for (const auto& other : earlier) {
      if (!same_file(output.path, other.path)) continue;
      if (standard_stream(output.path) != 0)
        throw ConfigError(fmt::format("{} {}: standard output is already taken by {} {}",
                                      output.what, shown(output.path), other.what,
                                      shown(other.path)));
      throw ConfigError(fmt::format("{} {}: is the same file as {} {}; choose another output",
                                    output.what, shown(output.path), other.what,
                                    shown(other.path)));
    }
    earlier.push_back(output);
  }
}

void check_output_file(std::string_view flag, const std::string& path, bool allow_stdout) {
  if (path.empty())
    throw ConfigError(fmt::format("{}: expected a file name, got an empty string", flag));
  const std::string prefix = fmt::format("{} {}", flag, shown(path));
  if (standard_stream(path) != 0) {
    if (allow_stdout && standard_stream(path) == 1) return;
    throw ConfigError(fmt::format(
        "{}: {} needs a file name (it cannot write to standard output here)", prefix, flag));
  }
  if (const auto st = stat_of(path)) {
    if (S_ISDIR(st->st_mode))
      throw ConfigError(fmt::format("{}: is a directory; {} needs a file name", prefix, flag));
    if (S_ISCHR(st->st_mode) || S_ISFIFO(st->st_mode) || written_directly(path)) {
      if (access(path.c_str(), W_OK) != 0)
        throw ConfigError(fmt::format("{}: cannot be written ({})", prefix, std::strerror(errno)));
      return;
    }
    if (!S_ISREG(st->st_mode))
      throw ConfigError(
          fmt::format("{}: {}, not a regular file; {} needs a file", prefix, kind_of(*st), flag));
    if (access(path.c_str(), W_OK) != 0)
      throw ConfigError(
          fmt::format("{}: exists and cannot be written ({}); make it writable or "
                      "choose another file",
                      prefix, std::strerror(errno)));
    require_writable_parent(flag, path, resolved_path(path).parent_path(),
                            ", needed for the temporary file");
    return;
  }
  if (errno != ENOENT)
    throw ConfigError(fmt::format("{}: cannot be written ({})", prefix, std::strerror(errno)));
  require_writable_parent(flag, path, resolved_path(path).parent_path(), "");
}

void check_output_dir(std::string_view flag, const std::string& dir) {
  if (dir.empty())
    throw ConfigError(fmt::format("{}: expected a directory name, got an empty string", flag));
  const std::string prefix = fmt::format("{} {}", flag, shown(dir));
  if (const auto st = stat_of(dir)) {
    if (!S_ISDIR(st->st_mode))
      throw ConfigError(
          fmt::format("{}: exists and is not a directory; {} needs a directory", prefix, flag));
    if (access(dir.c_str(), W_OK | X_OK) != 0)
      throw ConfigError(
          fmt::format("{}: the directory is not writable ({})", prefix, std::strerror(errno)));
    return;
  }
  if (errno != ENOENT)
    throw ConfigError(fmt::format("{}: cannot be used ({})", prefix, std::strerror(errno)));
  // A missing directory is created with its parents: the nearest existing ancestor decides.
  fs::path ancestor = resolved_path(dir);
  while (ancestor.has_relative_path()) {
    ancestor = ancestor.parent_path();
    const auto st = stat_of(ancestor.string());
    if (!st) {
      if (errno == ENOENT) continue;
      throw ConfigError(fmt::format("{}: cannot be created ({})", prefix, std::strerror(errno)));
    }
    if (!S_ISDIR(st->st_mode))
      throw ConfigError(fmt::format("{}: cannot be created: {} is not a directory", prefix,
                                    shown(ancestor.string())));
    if (access(ancestor.c_str(), W_OK | X_OK) != 0)
      throw ConfigError(fmt::format("{}: cannot be created: the directory {} is not writable ({})",
                                    prefix, shown(ancestor.string()), std::strerror(errno)));
    return;
  }
}

void check_store_target(const std::string& path) {
  if (path.empty()) throw ConfigError("--db: expected a store file name, got an empty string");
  const std::string name = shown(path);
  const fs::path parent = resolved_path(path).parent_path();
  if (const auto st = stat_of(path)) {
    if (S_ISDIR(st->st_mode))
      throw ConfigError(fmt::format("{}: is a directory; --db needs a store file", name));
    if (!S_ISREG(st->st_mode))
      throw ConfigError(
          fmt::format("{}: {}, not a regular file; --db needs a store file", name, kind_of(*st)));
    if (access(path.c_str(), R_OK | W_OK) != 0)
      throw ConfigError(
          fmt::format("{}: the store is read-only ({}); make it writable or choose another --db",
                      name, std::strerror(errno)));
    if (access(parent.c_str(), W_OK | X_OK) != 0)
      throw ConfigError(fmt::format(
          "{}: the directory {} is not writable ({}), and SQLite keeps the store's -wal and -shm "
          "files there",
          name, shown(parent.string()), std::strerror(errno)));
    return;
  }
  if (errno != ENOENT)
    throw ConfigError(fmt::format("{}: cannot open the store ({})", name, std::strerror(errno)));
  const auto dir = stat_of(parent.string());
  if (!dir || !S_ISDIR(dir->st_mode))
    throw ConfigError(
        fmt::format("{}: cannot create the store: no directory {}", name, parent_shown(path)));
  if (access(parent.c_str(), W_OK | X_OK) != 0)
    throw ConfigError(
        fmt::format("{}: cannot create the store: the directory {} is not writable "
                    "({})",
                    name, parent_shown(path), std::strerror(errno)));
}

OutputFile::OutputFile(const std::string& path) : path_(path) {
  if (const int stream = standard_stream(path)) {
    out_ = stream == 1 ? &std::cout : &std::cerr;
    return;
  }
  if (written_directly(path)) {
    file_.open(path, std::ios::binary | std::ios::out | std::ios::app);
    if (!file_)
      throw ConfigError(
          fmt::format("{}: cannot write output file ({})", shown(path), std::strerror(errno)));
    out_ = &file_;
    return;
  }
  const fs::path target = resolved_path(path);
  target_ = target.string();
  const auto existing = stat_of(target_);
  for (int attempt = 0; attempt < 100 && temporary_.empty(); ++attempt) {
    const std::string name =
        (target.parent_path() /
         fmt::format(".{}.{}-{}.partial", target.filename().string(), getpid(), attempt))
            .string();
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
      if (errno == EEXIST) continue;
      throw ConfigError(
          fmt::format("{}: cannot write output file ({})", shown(path), std::strerror(errno)));
    }
    if (existing) (void)fchmod(fd, existing->st_mode & 07777);  // keep the file's mode
    ::close(fd);
    temporary_ = name;
  }
  if (temporary_.empty())
    throw ConfigError(fmt::format("{}: cannot create a temporary file", shown(path)));
  file_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!file_) {
    ::unlink(temporary_.c_str());
    throw ConfigError(fmt::format("{}: cannot write output file", shown(path)));
  }
  out_ = &file_;
}

OutputFile::~OutputFile() {
  if (!committed_ && !temporary_.empty()) {
    file_.close();
    ::unlink(temporary_.c_str());
  }
}

std::ostream& OutputFile::stream() { return *out_; }

void OutputFile::commit() {
  out_->flush();
  if (file_.is_open()) file_.close();
  if (!*out_ || (&file_ == out_ && file_.fail()))
    throw ConfigError(fmt::format("{}: write failed (disk full?)", shown(path_)));
  committed_ = true;
  if (temporary_.empty()) return;
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(temporary_.c_str());
    throw ConfigError(fmt::format("{}: cannot write output file: {}", shown(path_), reason));
  }
}

void write_output_file(const std::string& path, std::string_view text) {
  OutputFile file(path);
  file.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  file.commit();
}

}  // namespace sf
