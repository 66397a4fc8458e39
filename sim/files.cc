#include "sim/files.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "sim/check.h"

namespace seeksim::sim {
namespace fs = std::filesystem;

void CheckInputFile(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  SEEKSIM_NOT_FOUND_UNLESS(fs::exists(status), what << " '" << path << "': no such file");
  SEEKSIM_THROW_UNLESS(!fs::is_directory(status), what << " '" << path << "' is a directory, not a file");
  SEEKSIM_THROW_UNLESS(fs::is_regular_file(status),
                       what << " '" << path << "' is not a regular file (a device, pipe or socket is never read)");
  const std::uintmax_t size = fs::file_size(path, ec);
  SEEKSIM_THROW_UNLESS(!ec, what << " '" << path << "': " << ec.message());
  SEEKSIM_THROW_UNLESS(size <= max_bytes, what << " '" << path << "' is " << size << " bytes, over the limit of " << max_bytes);
}

std::string ReadTextFile(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
  CheckInputFile(path, what, max_bytes);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  SEEKSIM_THROW_UNLESS(fd >= 0, "cannot read " << what << " '" << path << "': " << std::strerror(errno));
  std::string bytes;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0 || bytes.size() + static_cast<std::size_t>(n) > max_bytes) {
      const int error = n < 0 ? errno : 0;
      const bool too_long = n > 0;
      ::close(fd);
      SEEKSIM_THROW_UNLESS(error == 0, "cannot read " << what << " '" << path << "': " << std::strerror(error));
      SEEKSIM_THROW_UNLESS(!too_long, what << " '" << path << "' grew over the limit of " << max_bytes << " bytes while read");
      return bytes;
    }
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
}

std::string TemporaryPath(const std::string& path, const std::string& tmp_dir, const std::string& suffix) {
  if (tmp_dir.empty()) return path + suffix;
  // Parent directory name too, so that rgb/000001.png and depth/000001.png do not collide.
  const fs::path p(path);
  return (fs::path(tmp_dir) / (p.parent_path().filename().string() + "_" + p.filename().string() + suffix)).string();
}

std::string WriteFailureCause(const std::string& directory, std::uintmax_t needed) {
  const int error = errno;
  struct statvfs s {};
  const std::string dir = directory.empty() ? "." : directory;
  if (::statvfs(dir.c_str(), &s) == 0 && (s.f_bavail == 0 || static_cast<std::uintmax_t>(s.f_bavail) * s.f_frsize < needed)) {
    return std::strerror(ENOSPC);
  }
  return error ? std::strerror(error) : "unknown cause";
}

namespace {

std::string ParentOf(const std::string& path) { return fs::path(path).parent_path().string(); }

// Where an output goes: a new or regular file (through a symbolic link, its target) is replaced
// whole; a character device or a FIFO (/dev/stdout, a pipe) is written in place; anything else is refused.
enum class Target { kFile, kStream };

Target OutputTarget(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) return Target::kFile;
  SEEKSIM_THROW_UNLESS(!fs::is_directory(status), "cannot write '" << path << "': it is a directory");
  if (fs::is_regular_file(status)) return Target::kFile;
  if (fs::is_character_file(status) || fs::is_fifo(status)) return Target::kStream;
  SEEKSIM_THROW("cannot write '" << path << "': it is " << (fs::is_block_file(status) ? "a block device" : fs::is_socket(status) ? "a socket" : "not a regular file")
                                 << ", which seeksim never writes (give a file, a character device or a FIFO)");
}

// A regular file's real path: a symbolic link is followed, so the link stays and its target is replaced.
std::string FileBehindLinks(const std::string& path) {
  fs::path p(path);
  std::error_code ec;
  for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) break;
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  return p.string();
}

void WriteAll(int fd, const char* data, std::size_t size, std::size_t& done) {
  while (done < size) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
}

// Writes into a character device or FIFO as it is; a FIFO without a reader is refused, not waited for.
void WriteToStream(const char* data, std::size_t size, const std::string& path) {
  std::cout.flush();  // what the verb printed before comes before, on /dev/stdout
  std::fflush(nullptr);
  const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
  SEEKSIM_THROW_UNLESS(fd >= 0, "cannot write '" << path << "': "
                                                 << (errno == ENXIO ? "a FIFO that nobody reads" : std::strerror(errno)));
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  std::size_t done = 0;
  WriteAll(fd, data, size, done);
  const int error = done < size ? errno : 0;
  const bool closed = ::close(fd) == 0;
  SEEKSIM_THROW_UNLESS(done == size, "cannot write '" << path << "': " << (error ? std::strerror(error) : "short write"));
  SEEKSIM_THROW_UNLESS(closed, "cannot write '" << path << "': " << std::strerror(errno));
}

void Rename(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (!ec) return;
  fs::remove(tmp);
  SEEKSIM_THROW("cannot write '" << path << "': " << ec.message());
}

void WriteBytes(const char* data, std::size_t size, const std::string& given, const std::string& tmp_dir, const std::string& suffix) {
  if (OutputTarget(given) == Target::kStream) return WriteToStream(data, size, given);
  const std::string path = FileBehindLinks(given);
  const std::string tmp = TemporaryPath(path, tmp_dir, suffix);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  SEEKSIM_THROW_UNLESS(fd >= 0, "cannot write '" << given << "': " << WriteFailureCause(ParentOf(tmp)));
  std::size_t done = 0;
  WriteAll(fd, data, size, done);
  std::string cause;
  if (done < size) cause = WriteFailureCause(ParentOf(tmp));
  if (::close(fd) != 0 && cause.empty()) cause = WriteFailureCause(ParentOf(tmp));
  if (!cause.empty()) {
    ::unlink(tmp.c_str());
    SEEKSIM_THROW("cannot write '" << given << "': " << cause);
  }
  Rename(tmp, path);
}

}  // namespace

std::string OutputTemporaryPath(const std::string& path, const std::string& tmp_dir, const std::string& suffix) {
  if (OutputTarget(path) == Target::kStream) {  // never beside a device (in /dev) or a FIFO
    return (fs::temp_directory_path() / ("seeksim_" + std::to_string(::getpid()) + "_" + fs::path(path).filename().string() + suffix)).string();
  }
  return TemporaryPath(FileBehindLinks(path), tmp_dir, suffix);
}

void WriteTextAtomically(const std::string& text, const std::string& path, const std::string& tmp_dir) {
  WriteBytes(text.data(), text.size(), path, tmp_dir, ".tmp");
}

void WriteImageAtomically(const cv::Mat& image, const std::string& path, const std::string& tmp_dir) {
  SEEKSIM_THROW_UNLESS(!image.empty(), "cannot write image '" << path << "': the image is empty");
  const std::string extension = fs::path(path).extension().string();
  std::vector<unsigned char> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(extension, image, bytes);
  } catch (const cv::Exception& e) {
    SEEKSIM_THROW("cannot encode image '" << path << "': " << e.what());
  }
  SEEKSIM_THROW_UNLESS(ok && !bytes.empty(), "cannot encode image '" << path << "' as " << extension);
  WriteBytes(reinterpret_cast<const char*>(bytes.data()), bytes.size(), path, tmp_dir, ".tmp" + extension);
}

void CommitTemporaryFile(const std::string& tmp, const std::string& path, bool written, const std::string& cause) {
  std::error_code ec;
  const bool complete = written && fs::is_regular_file(tmp, ec) && fs::file_size(tmp, ec) > 0 && !ec;
  if (!complete) {
    const std::string why = cause.empty() ? WriteFailureCause(ParentOf(tmp)) : cause;
    fs::remove(tmp, ec);
    SEEKSIM_THROW("cannot write '" << path << "': " << why);
  }
  Target target = Target::kFile;
  try {
    target = OutputTarget(path);
  } catch (const Error&) {
    fs::remove(tmp, ec);
    throw;
  }
  if (target == Target::kStream) {  // the writer's file, copied into the device or pipe
    std::string bytes;
    try {
      bytes = ReadTextFile(tmp, "temporary file");
    } catch (const Error&) {
      fs::remove(tmp, ec);
      throw;
    }
    fs::remove(tmp, ec);
    return WriteToStream(bytes.data(), bytes.size(), path);
  }
  Rename(tmp, FileBehindLinks(path));
}

FileLock::FileLock(const std::string& path, Mode mode, const std::string& what)
    : fd_(fs::is_directory(path) ? ::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)
                                 : ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644)) {
  SEEKSIM_THROW_UNLESS(fd_ >= 0, "cannot open the lock file '" << path << "' of " << what << ": " << std::strerror(errno));
  const int flags = mode == Mode::kWait ? LOCK_EX : LOCK_EX | LOCK_NB;
  int r = 0;
  while ((r = ::flock(fd_, flags)) != 0 && errno == EINTR) {
  }
  if (r == 0) return;
  const int error = errno;
  ::close(fd_);
  SEEKSIM_THROW_UNLESS(error != EWOULDBLOCK, what << " is in use by another run (it holds '" << path << "')");
  SEEKSIM_THROW("cannot lock '" << path << "': " << std::strerror(error));
}

FileLock::~FileLock() {
  ::flock(fd_, LOCK_UN);
  ::close(fd_);
}

}  // namespace seeksim::sim
