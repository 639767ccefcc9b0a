#include "gyrolab/core/memory.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <utility>

#include "gyrolab/core/error.h"

namespace gyrolab {
namespace {

[[noreturn]] void Fail(const std::string& dir, const std::string& what, int error) {
  throw InputError("scratch directory " + dir + ": " + what + " (" + std::strerror(error) +
                   "); choose another with --scratch-dir");
}

}  // namespace

void AdviseHugePages(void* data, std::size_t bytes) {
  if (data == nullptr || bytes < kHugePageHintBytes) return;
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) {
    // A hint: an error (old kernel, THP off) changes nothing.
    (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
}

std::string DefaultScratchDirectory() {
  const char* tmpdir = std::getenv("TMPDIR");
  return tmpdir != nullptr && *tmpdir != '\0' ? tmpdir : "/tmp";
}

namespace detail {

int OpenScratchFile(const std::string& dir, bool use_tmpfile) {
  if (use_tmpfile) {
    // An unnamed file in dir's file system (Linux ≥ 3.11 on ext4, xfs, btrfs, tmpfs).
    const int fd = open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
    if (fd >= 0) return fd;
    // Only "this file system has no O_TMPFILE" falls back; a missing or read-only directory
    // fails here with its own reason.
    if (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL) {
      Fail(dir, "cannot create a scratch file", errno);
    }
  }
  std::string name = dir + "/gyrolab-scratch-XXXXXX";
  const int fd = mkostemp(name.data(), O_CLOEXEC);
  if (fd < 0) Fail(dir, "cannot create a scratch file", errno);
  // Unlinked at once: from here on nothing can leave it behind.
  if (unlink(name.c_str()) != 0) {
    const int error = errno;
    close(fd);
    Fail(dir, "cannot unlink the scratch file " + name, error);
  }
  return fd;
}

}  // namespace detail

void* MapScratchFile(const std::string& dir, std::size_t bytes) {
  const int fd = detail::OpenScratchFile(dir);
  const std::size_t length = bytes == 0 ? 1 : bytes;
  // Reserve the blocks now: a write through a mapping to a file system without space is a
  // SIGBUS, not an error code.
  if (const int error = posix_fallocate(fd, 0, static_cast<off_t>(length)); error != 0) {
    close(fd);
    Fail(dir, "cannot reserve " + std::to_string(length) + " bytes of scratch space", error);
  }
  void* data = mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  const int error = errno;
  close(fd);  // the mapping keeps the file
  if (data == MAP_FAILED) Fail(dir, "cannot map the scratch file", error);
  // Large folios of the page cache mapped whole: first-touch writes ~2× faster measured (ext4,
  // Linux 6.x); a hint.
  (void)madvise(data, length, MADV_HUGEPAGE);
  return data;
}

// ---------------------------------------------------------------------------------------------
// MappedRegion

MappedRegion::MappedRegion(MappedRegion&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)), bytes_(std::exchange(other.bytes_, 0)) {}

MappedRegion& MappedRegion::operator=(MappedRegion&& other) noexcept {
  if (this != &other) {
    if (data_ != nullptr) munmap(data_, bytes_);
    data_ = std::exchange(other.data_, nullptr);
    bytes_ = std::exchange(other.bytes_, 0);
  }
  return *this;
}

MappedRegion::~MappedRegion() {
  if (data_ != nullptr) munmap(data_, bytes_);
}

// ---------------------------------------------------------------------------------------------
// ScratchFile

ScratchFile::ScratchFile(const std::string& dir) : fd_(detail::OpenScratchFile(dir)), dir_(dir) {}

ScratchFile::ScratchFile(ScratchFile&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      dir_(std::move(other.dir_)),
      size_(std::exchange(other.size_, 0)) {}

ScratchFile& ScratchFile::operator=(ScratchFile&& other) noexcept {
  if (this != &other) {
    Close();
    fd_ = std::exchange(other.fd_, -1);
    dir_ = std::move(other.dir_);
    size_ = std::exchange(other.size_, 0);
  }
  return *this;
}

ScratchFile::~ScratchFile() { Close(); }

void ScratchFile::Close() {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
}

void ScratchFile::Write(std::size_t offset, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = pwrite(fd_, p, bytes, static_cast<off_t>(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) Fail(dir_, "writing the scratch file failed", n < 0 ? errno : ENOSPC);
    p += n;
    offset += static_cast<std::size_t>(n);
    bytes -= static_cast<std::size_t>(n);
    if (offset > size_) size_ = offset;
  }
}

void ScratchFile::Append(const void* data, std::size_t bytes) { Write(size_, data, bytes); }

void ScratchFile::Read(std::size_t offset, void* data, std::size_t bytes) const {
  auto* p = static_cast<char*>(data);
  while (bytes > 0) {
    const ssize_t n = pread(fd_, p, bytes, static_cast<off_t>(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) Fail(dir_, "reading the scratch file failed", n < 0 ? errno : EIO);
    p += n;
    offset += static_cast<std::size_t>(n);
    bytes -= static_cast<std::size_t>(n);
  }
}

MappedRegion ScratchFile::Map() const {
  if (size_ == 0) return {};
  void* data = mmap(nullptr, size_, PROT_READ, MAP_SHARED, fd_, 0);
  if (data == MAP_FAILED) Fail(dir_, "cannot map the scratch file", errno);
  (void)madvise(data, size_, MADV_HUGEPAGE);  // fewer faults, as in MapScratchFile
  return MappedRegion(data, size_);
}

// ---------------------------------------------------------------------------------------------
// Measuring anonymous memory

std::size_t ResidentAnonymousBytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "RssAnon:") {
      std::size_t kib = 0;
      status >> kib;
      return kib * 1024;
    }
    status.ignore(1 << 12, '\n');
  }
  return 0;
}

AnonymousMemoryPeak::AnonymousMemoryPeak(std::chrono::microseconds period)
    : peak_(ResidentAnonymousBytes()), thread_([this, period] {
        while (!stop_.load(std::memory_order_relaxed)) {
          const std::size_t now = ResidentAnonymousBytes();
          if (now > peak_.load(std::memory_order_relaxed)) peak_ = now;
          std::this_thread::sleep_for(period);
        }
      }) {}

AnonymousMemoryPeak::~AnonymousMemoryPeak() { Stop(); }

std::size_t AnonymousMemoryPeak::Stop() {
  if (thread_.joinable()) {
    stop_ = true;
    thread_.join();
    const std::size_t now = ResidentAnonymousBytes();
    if (now > peak_) peak_ = now;
  }
  return peak_;
}

}  // namespace gyrolab
