#pragma once
// Large buffers on this kind of machine: first touch of fresh memory costs ~100× a warm read
// with 4 KiB pages (../shared/design/performance-notes.md). AdviseHugePages asks the kernel to
// back the 2 MiB-aligned part of a buffer with transparent huge pages (madvise MADV_HUGEPAGE,
// effective when THP is in "madvise" or "always" mode); it is a hint and never fails.
//
// Data larger than memory lives in scratch files instead (the streamed Allan path,
// io/streamed_input.h): a file created in a scratch directory and unlinked at once (O_TMPFILE
// where the file system has it, else mkstemp + unlink), so it never has a name after its
// creation and nothing is left behind — on success, on an exception, or when the process is
// killed. Its pages are page cache: the kernel writes them back and evicts them under memory
// pressure, so resident anonymous memory does not grow with the data. Choose a directory on a
// disk: on tmpfs (/dev/shm) the "file" is RAM.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <span>
#include <string>
#include <thread>

namespace gyrolab {

// Below this size the hint is not worth a system call.
inline constexpr std::size_t kHugePageHintBytes = std::size_t{4} << 20;

void AdviseHugePages(void* data, std::size_t bytes);

// Where a large array lives: anonymous memory (the default, an empty scratch_dir) or a shared
// mapping of a scratch file in `scratch_dir`.
struct ArrayStorage {
  std::string scratch_dir;
  bool file_backed() const { return !scratch_dir.empty(); }
};

// The system's directory for temporary files: $TMPDIR when set, else /tmp.
std::string DefaultScratchDirectory();

// A read-write shared mapping of `bytes` zero bytes of a fresh scratch file in `dir` (its
// blocks reserved with posix_fallocate, so writing through the mapping cannot fail for want
// of space); release it with munmap(pointer, bytes). Throws InputError naming the directory
// when the file cannot be created or the space reserved.
void* MapScratchFile(const std::string& dir, std::size_t bytes);

// A read-only mapping of the first bytes of a file, unmapped by the destructor (move-only).
class MappedRegion {
 public:
  MappedRegion() = default;
  MappedRegion(void* data, std::size_t bytes) : data_(data), bytes_(bytes) {}
  MappedRegion(MappedRegion&& other) noexcept;
  MappedRegion& operator=(MappedRegion&& other) noexcept;
  MappedRegion(const MappedRegion&) = delete;
  MappedRegion& operator=(const MappedRegion&) = delete;
  ~MappedRegion();

  const void* data() const { return data_; }
  std::size_t size() const { return bytes_; }
  // The region as an array of T.
  template <typename T>
  std::span<const T> as() const {
    return {static_cast<const T*>(data_), bytes_ / sizeof(T)};
  }

 private:
  void* data_ = nullptr;
  std::size_t bytes_ = 0;
};

// A scratch file written sequentially (Append: write(2), page-cache speed, no page faults)
// and read back through a mapping (Map) or in pieces (Read, Write). Closed by the destructor;
// it is unlinked from the start. Throws InputError naming the directory on any I/O failure
// (e.g. a full disk).
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& dir);
  ScratchFile(ScratchFile&& other) noexcept;
  ScratchFile& operator=(ScratchFile&& other) noexcept;
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  ~ScratchFile();

  void Append(const void* data, std::size_t bytes);
  void Read(std::size_t offset, void* data, std::size_t bytes) const;
  void Write(std::size_t offset, const void* data, std::size_t bytes);
  std::size_t size() const { return size_; }
  // [0, size()) mapped read-only; the mapping stays valid after the file object is gone.
  MappedRegion Map() const;

 private:
  void Close();
  int fd_ = -1;
  std::string dir_;
  std::size_t size_ = 0;
};

namespace detail {
// Opens a new scratch file in `dir`, read-write, already unlinked; `use_tmpfile` false forces
// the mkstemp + unlink fallback (for the test of that path).
int OpenScratchFile(const std::string& dir, bool use_tmpfile = true);
}  // namespace detail

// Resident anonymous memory of this process (RssAnon of /proc/self/status), bytes: heap,
// stacks and anonymous mappings, not the page cache of mapped files. 0 where unavailable.
std::size_t ResidentAnonymousBytes();

// The largest ResidentAnonymousBytes() seen from construction to Stop(), sampled on its own
// thread every `period`: how tests and benchmarks prove that a computation runs in bounded
// memory (an O(N) buffer takes far longer to touch than one period).
class AnonymousMemoryPeak {
 public:
  explicit AnonymousMemoryPeak(std::chrono::microseconds period = std::chrono::microseconds(500));
  AnonymousMemoryPeak(const AnonymousMemoryPeak&) = delete;
  AnonymousMemoryPeak& operator=(const AnonymousMemoryPeak&) = delete;
  ~AnonymousMemoryPeak();
  // Stops sampling (idempotent) and returns the peak, bytes.
  std::size_t Stop();

 private:
  std::atomic<bool> stop_{false};
  std::atomic<std::size_t> peak_{0};
  std::thread thread_;
};

}  // namespace gyrolab
