#pragma once
// One-dimensional numeric HDF5 datasets as sample series (libhdf5, C API). A dataset of
// rank 1, or rank 2 with one dimension equal to 1, of any integer or floating type is read
// as double and multiplied by `scale`; anything else is an InputError naming the dataset, its
// rank and shape.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "gyrolab/io/series_file.h"

namespace gyrolab::io {

// An open, validated series dataset (as above), read in hyperslabs of any length: the HDF5
// source of SeriesChunkReader (and so of ReadSeries).
class Hdf5SeriesDataset {
 public:
  Hdf5SeriesDataset(const std::string& path, const std::string& dataset);
  ~Hdf5SeriesDataset();
  Hdf5SeriesDataset(const Hdf5SeriesDataset&) = delete;
  Hdf5SeriesDataset& operator=(const Hdf5SeriesDataset&) = delete;

  std::size_t size() const;
  // Samples [first, first + count) as double × scale into out; InputError for a non-finite
  // sample, naming its index in the dataset.
  void Read(std::size_t first, std::size_t count, double scale, double* out) const;

 private:
  struct Handles;
  std::unique_ptr<Handles> handles_;
};

// Writes `values` as a rank-1 float64 dataset (creating the file); for tests and for
// `gyrolab simulate-noise --format hdf5`.
void WriteHdf5Series(const std::string& path, const std::string& dataset,
                     const std::vector<double>& values);

}  // namespace gyrolab::io
