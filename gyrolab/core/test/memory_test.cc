// Scratch files (core/memory.h): unlinked at creation, written and read back, mapped; and the
// anonymous-memory probe the bounded-memory tests rely on.
#include "gyrolab/core/memory.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gyrolab/core/error.h"

namespace gyrolab {
namespace {

// A fresh empty directory, removed with its contents at scope exit.
class TempDir {
 public:
  TempDir() {
    std::string name = (std::filesystem::temp_directory_path() / "gyrolab_memory_XXXXXX").string();
    path_ = mkdtemp(name.data());
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::string& path() const { return path_; }
  bool empty() const { return std::filesystem::is_empty(path_); }

 private:
  std::string path_;
};

TEST(ScratchFile, IsNeverVisibleInItsDirectoryAndReadsBackWhatWasWritten) {
  const TempDir dir;
  {
    ScratchFile file(dir.path());
    EXPECT_TRUE(dir.empty());
    std::vector<double> values(1000);
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = 0.5 * static_cast<double>(i);
    file.Append(values.data(), 400 * sizeof(double));
    file.Append(values.data() + 400, 600 * sizeof(double));
    EXPECT_EQ(file.size(), 1000 * sizeof(double));
    const double changed = -1.0;
    file.Write(10 * sizeof(double), &changed, sizeof changed);
    double back = 0;
    file.Read(999 * sizeof(double), &back, sizeof back);
    EXPECT_EQ(back, 499.5);
    const MappedRegion map = file.Map();
    const auto mapped = map.as<double>();
    ASSERT_EQ(mapped.size(), 1000u);
    EXPECT_EQ(mapped[10], -1.0);
    EXPECT_EQ(mapped[11], 5.5);
    EXPECT_TRUE(dir.empty());
  }
  EXPECT_TRUE(dir.empty());
}

TEST(ScratchFile, TheMkstempFallbackUnlinksAtOnceToo) {
  // The path taken on file systems without O_TMPFILE.
  const TempDir dir;
  const int fd = detail::OpenScratchFile(dir.path(), false);
  ASSERT_GE(fd, 0);
  EXPECT_TRUE(dir.empty());
  EXPECT_EQ(write(fd, "x", 1), 1);
  close(fd);
  EXPECT_TRUE(dir.empty());
}

TEST(ScratchFile, AMissingDirectoryIsAnInputErrorNamingIt) {
  try {
    ScratchFile file("/nonexistent/gyrolab");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scratch directory /nonexistent/gyrolab"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(MapScratchFile("/nonexistent/gyrolab", 1 << 20), InputError);
}

TEST(ScratchFile, AMappedScratchArrayIsZeroedWritableAndPageCacheNotAnonymousMemory) {
  const TempDir dir;
  constexpr std::size_t kBytes = std::size_t{64} << 20;
  const std::size_t before = ResidentAnonymousBytes();
  auto* data = static_cast<unsigned char*>(MapScratchFile(dir.path(), kBytes));
  EXPECT_TRUE(dir.empty());
  std::size_t sum = 0;
  for (std::size_t i = 0; i < kBytes; i += 4096) sum += data[i];
  EXPECT_EQ(sum, 0u);
  std::memset(data, 1, kBytes);  // every page touched and dirty
  __asm__ __volatile__("" : : "r"(data) : "memory");
  // 64 MiB written; anonymous memory moves by far less (tolerance: allocator and test noise,
  // 8 MiB).
  EXPECT_LT(ResidentAnonymousBytes(), before + (std::size_t{8} << 20));
  munmap(data, kBytes);
}

TEST(AnonymousMemoryPeak, SeesABufferThatIsTouchedAndFreed) {
  AnonymousMemoryPeak peak;
  const std::size_t before = ResidentAnonymousBytes();
  {
    std::vector<char> big(std::size_t{64} << 20);
    std::memset(big.data(), 1, big.size());
    __asm__ __volatile__("" : : "r"(big.data()) : "memory");     // the stores are observable
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // 40 sampling periods
  }
  EXPECT_GT(peak.Stop(), before + (std::size_t{60} << 20));
}

}  // namespace
}  // namespace gyrolab
