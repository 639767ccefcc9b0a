// Writes the seed corpus of the series_hdf5 target (corpus/series_hdf5/, checked in): small
// HDF5 files holding dataset "/x" in the shapes and types the reader accepts, and a few it
// rejects. Built with the fuzz tree; run `build/fuzz/bin/fuzz/make_hdf5_seeds DIR` to remake
// them (docs/reference/sanitizers-and-fuzzing.md).
#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

// One file DIR/NAME.h5 with dataset /x of `dims`, stored as `file_type`, from doubles.
bool WriteSeed(const std::string& path, std::vector<hsize_t> dims, hid_t file_type,
               const std::vector<double>& values, bool chunked_deflate) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) return false;
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t create = H5Pcreate(H5P_DATASET_CREATE);
  if (chunked_deflate) {
    std::vector<hsize_t> chunk(dims.size(), 1);
    chunk.back() = 4;
    H5Pset_chunk(create, static_cast<int>(chunk.size()), chunk.data());
    H5Pset_deflate(create, 6);
  }
  const hid_t data = H5Dcreate2(file, "/x", file_type, space, H5P_DEFAULT, create, H5P_DEFAULT);
  const bool ok = data >= 0 && H5Dwrite(data, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                        values.data()) >= 0;
  if (data >= 0) H5Dclose(data);
  H5Pclose(create);
  H5Sclose(space);
  H5Fclose(file);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  std::vector<double> v(16);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = 0.01 * std::sin(0.3 * static_cast<double>(i));
  std::vector<double> counts(16);
  for (std::size_t i = 0; i < counts.size(); ++i) counts[i] = static_cast<double>(i % 5) - 2.0;
  std::vector<double> with_nan = v;
  with_nan[7] = std::nan("");
  bool ok = true;
  ok = ok && WriteSeed(dir + "/f64_rank1.h5", {16}, H5T_IEEE_F64LE, v, false);
  ok = ok && WriteSeed(dir + "/f32_rank1.h5", {16}, H5T_IEEE_F32BE, v, false);
  ok = ok && WriteSeed(dir + "/i32_n_by_1.h5", {16, 1}, H5T_STD_I32LE, counts, false);
  ok = ok && WriteSeed(dir + "/i16_1_by_n.h5", {1, 16}, H5T_STD_I16BE, counts, false);
  ok = ok && WriteSeed(dir + "/f64_deflate.h5", {16}, H5T_IEEE_F64LE, v, true);
  ok = ok && WriteSeed(dir + "/f64_nan.h5", {16}, H5T_IEEE_F64LE, with_nan, false);
  ok = ok && WriteSeed(dir + "/f64_rank2.h5", {4, 4}, H5T_IEEE_F64LE, v, false);
  if (!ok) {
    std::fprintf(stderr, "writing the seeds in %s failed\n", dir.c_str());
    return 1;
  }
  return 0;
}
