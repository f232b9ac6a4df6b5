#include "core/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "core/errors.hpp"

namespace texbench {
namespace {

std::string byteSize(std::size_t bytes) {
  char buf[48];
  if (bytes >= (std::size_t{1} << 30))
    std::snprintf(buf, sizeof buf, "%.1f GiB", static_cast<double>(bytes) / static_cast<double>(1u << 30));
  else if (bytes >= (std::size_t{1} << 20))
    std::snprintf(buf, sizeof buf, "%.1f MiB", static_cast<double>(bytes) / static_cast<double>(1u << 20));
  else
    std::snprintf(buf, sizeof buf, "%zu bytes", bytes);
  return buf;
}

std::filesystem::file_type typeOf(mode_t mode) {
  using T = std::filesystem::file_type;
  if (S_ISREG(mode)) return T::regular;
  if (S_ISDIR(mode)) return T::directory;
  if (S_ISFIFO(mode)) return T::fifo;
  if (S_ISCHR(mode)) return T::character;
  if (S_ISBLK(mode)) return T::block;
  if (S_ISSOCK(mode)) return T::socket;
  return T::unknown;
}

// An open descriptor, closed on every path out.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(Descriptor&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  Descriptor& operator=(Descriptor&&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

// Opens without blocking (a FIFO with no writer would otherwise hold open() for ever), then
// judges what was opened, so that the file checked is the file read.
Descriptor openChecked(const std::string& path, std::size_t max_bytes, std::size_t& size) {
  Descriptor fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) throw UsageError("cannot read " + quoteValue(path, 200) + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) throw UsageError("cannot read " + quoteValue(path, 200) + ": " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) {
    throw UsageError(quoteValue(path, 200) + " is a " + std::string(fileKind(typeOf(st.st_mode))) +
                     ", not a regular file; give the file itself");
  }
  size = static_cast<std::size_t>(st.st_size);
  if (size > max_bytes) {
    throw UsageError(quoteValue(path, 200) + " is " + byteSize(size) + ", above the " + byteSize(max_bytes) +
                     " texbench reads of one file; is it the right file?");
  }
  return fd;
}

}  // namespace

std::string_view fileKind(std::filesystem::file_type type) {
  using T = std::filesystem::file_type;
  switch (type) {
    case T::regular: return "regular file";
    case T::directory: return "directory";
    case T::symlink: return "symbolic link";
    case T::fifo: return "FIFO";
    case T::character: return "character device";
    case T::block: return "block device";
    case T::socket: return "socket";
    case T::not_found: return "missing file";
    default: return "special file";
  }
}

std::string readInputFile(const std::string& path, std::size_t max_bytes) {
  std::size_t size = 0;
  const Descriptor fd = openChecked(path, max_bytes, size);
  // Up to the size fstat gave, and one byte more to see a file that grew meanwhile (a writer
  // still at work): what was judged is what is read, never more than the limit.
  std::string text(size + 1, '\0');
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(fd.get(), text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw UsageError("cannot read " + quoteValue(path, 200) + ": " + std::strerror(errno));
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  if (got > size)
    throw UsageError(quoteValue(path, 200) + " grew while it was read; read it again when its writer is done");
  text.resize(got);
  return text;
}

void requireRegularInput(const std::string& path, std::size_t max_bytes) {
  std::size_t size = 0;
  openChecked(path, max_bytes, size);
}

}  // namespace texbench
