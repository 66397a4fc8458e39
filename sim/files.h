#pragma once
// Reading input files and writing outputs, the one way the whole project does both.
//
// Reading: a path must name a regular file no larger than a limit, so a directory, a device
// (/dev/zero would be read forever) or a pipe is refused, naming the file.
// Writing, one way for every output: a new or regular file is written under a temporary name (beside
// it, or in `tmp_dir` on the same file system, which long runs keep out of their outputs), every
// write, flush and close is checked, and only a complete file is renamed into place; through a
// symbolic link, the link's target is replaced and the link kept. A character device or a FIFO
// (/dev/stdout, /dev/null, a named pipe with a reader) is written in place, never replaced; a
// directory, a block device or a socket is refused. On failure the temporary file is removed and
// the error names the file and the cause ("No space left on device").

#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

namespace seeksim::sim {

// Large enough for any dataset's scene_gt.json; far below what a runaway read would reach.
inline constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{256} << 20;

// Throws unless `path` is a regular file of at most `max_bytes`; `what` names it ("template file").
void CheckInputFile(const std::string& path, const std::string& what = "file",
                    std::uintmax_t max_bytes = kMaxInputFileBytes);
// A whole input file's bytes, after CheckInputFile.
std::string ReadTextFile(const std::string& path, const std::string& what = "file",
                         std::uintmax_t max_bytes = kMaxInputFileBytes);

// The temporary name the writes below use for `path`.
std::string TemporaryPath(const std::string& path, const std::string& tmp_dir, const std::string& suffix);
// The temporary name for a writer that writes its file itself, then CommitTemporaryFile: beside a
// symbolic link's target.
std::string OutputTemporaryPath(const std::string& path, const std::string& tmp_dir, const std::string& suffix);
void WriteTextAtomically(const std::string& text, const std::string& path, const std::string& tmp_dir = "");
// Encoded by the file name's extension (.png, .jpg) in memory, then written as above.
void WriteImageAtomically(const cv::Mat& image, const std::string& path, const std::string& tmp_dir = "");
// For writers that write a file themselves (PCL's PCD writer, gnuplot, the video encoder): checks
// that `tmp` exists and is not empty and renames it to `path` (or copies it into a device or FIFO
// and removes it); otherwise removes it and throws with `cause`.
void CommitTemporaryFile(const std::string& tmp, const std::string& path, bool written, const std::string& cause = "");
// Why a write under `directory` may have failed: "No space left on device" when its file system is
// full, otherwise the current errno's text;
// `needed` (bytes, when known) also counts as full when less is free.
std::string WriteFailureCause(const std::string& directory, std::uintmax_t needed = 0);

// An exclusive advisory lock on a file (created if needed) or a directory, held for the object's lifetime.
// Blocking waits for the holder; otherwise a lock held by another process throws, naming `what`.
class FileLock {
 public:
  enum class Mode { kWait, kFailIfHeld };
  FileLock(const std::string& path, Mode mode, const std::string& what);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace seeksim::sim
