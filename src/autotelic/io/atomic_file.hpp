#pragma once
// The one way autotelic replaces a file: a temporary sibling, written, fsynced, renamed over the target,
// then the folder fsynced. A kill (or a power cut) at any instant leaves the old file or the new one, whole.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace autotelic::io {

/// A file being written: bytes go through a small buffer into `path` + ".tmp"; commit() renames it into
/// place. Dropped without commit(), the temporary file is removed and the target is untouched.
class AtomicFile {
 public:
  /// Opens `path` + ".tmp" for writing; error() says whether that failed.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends bytes (buffered; a failure is remembered and reported by commit()).
  void append(std::string_view bytes);
  /// Flushes, fsyncs (when `durable`), closes and renames over the target, then fsyncs its folder (when
  /// `durable`). Returns "" or an error naming the file. `durable` false still leaves old or new whole
  /// after a kill (rename is atomic, the page cache outlives the process); only a power cut may not.
  std::string commit(bool durable = true);
  /// "" while every write so far succeeded.
  const std::string& error() const { return error_; }

 private:
  void flush();
  void write_all(const char* data, std::size_t size);
  std::string path_, tmp_;
  int fd_ = -1;
  std::string error_;
  std::string buffer_;
};

/// Replaces `path` by `bytes` through an AtomicFile. Returns "" or an error naming the file.
std::string write_atomic(const std::string& path, std::string_view bytes, bool durable = true);

/// fsyncs the folder `dir` (so that a rename in it is on disk). Returns "" or an error.
std::string sync_folder(const std::string& dir);

/// The same for a folder: `files` (name, bytes) written into the temporary folder `tmp` (a sibling of `dir`),
/// which is then renamed to `dir`, so that `dir` holds all of them or does not exist. An existing `dir` is
/// removed first: with its content when `replace`, else only when empty (the caller checked). Returns "" or
/// an error; `tmp` is gone either way.
std::string write_folder(const std::string& dir, const std::string& tmp,
                         const std::vector<std::pair<std::string, std::string>>& files, bool replace);

/// Reads the whole file `path` into `out`. Returns "" or "PATH: cannot read".
std::string read_file(const std::string& path, std::string& out);

}  // namespace autotelic::io
