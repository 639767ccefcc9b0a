#include "gyrolab/io/hdf5_series.h"

#include <hdf5.h>

#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "gyrolab/core/error.h"

namespace gyrolab::io {
namespace {

// Closes an HDF5 handle at scope exit.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle& operator=(Handle&& other) noexcept {
    std::swap(id_, other.id_);
    std::swap(close_, other.close_);
    return *this;
  }
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// HDF5 prints its error stack to stderr by default; gyrolab reports its own message instead.
void SilenceHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

}  // namespace

struct Hdf5SeriesDataset::Handles {
  Handles(hid_t f, hid_t d) : file(f, H5Fclose), data(d, H5Dclose) {}
  std::string path, dataset;
  Handle file;
  Handle data;
  int axis = 0;  // the dimension holding the samples (rank 2: the one not equal to 1)
  int rank = 1;
  std::size_t size = 0;
};

Hdf5SeriesDataset::Hdf5SeriesDataset(const std::string& path, const std::string& dataset) {
  SilenceHdf5();
  if (dataset.empty()) {
    throw InputError(path + ": name the HDF5 dataset to read with --column /path/to/dataset");
  }
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    throw InputError(path + ": not an HDF5 file (or it cannot be opened); check --format");
  }
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw InputError(path + ": cannot open the HDF5 file");
  handles_ = std::make_unique<Handles>(file, -1);
  handles_->path = path;
  handles_->dataset = dataset;
  if (H5Lexists(file, dataset.c_str(), H5P_DEFAULT) <= 0) {
    throw InputError(path + ": no dataset '" + dataset + "'; check --column");
  }
  handles_->data = Handle(H5Dopen2(file, dataset.c_str(), H5P_DEFAULT), H5Dclose);
  const hid_t data = handles_->data.get();
  if (data < 0) throw InputError(path + ": '" + dataset + "' is not a dataset");
  Handle type(H5Dget_type(data), H5Tclose);
  const H5T_class_t type_class = H5Tget_class(type.get());
  if (type_class != H5T_INTEGER && type_class != H5T_FLOAT) {
    throw InputError(path + ": dataset '" + dataset + "' is not numeric");
  }
  Handle space(H5Dget_space(data), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t dims[8] = {};
  if (rank < 1 || rank > 8) {
    throw InputError(fmt::format("{}: dataset '{}' has rank {}; a series is one-dimensional", path,
                                 dataset, rank));
  }
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  hsize_t count = 1;
  int non_unit = 0;
  for (int i = 0; i < rank; ++i) {
    count *= dims[i];
    non_unit += dims[i] > 1 ? 1 : 0;
    if (dims[i] > 1) handles_->axis = i;
  }
  if (rank > 2 || non_unit > 1) {
    std::string shape;
    for (int i = 0; i < rank; ++i) shape += (i ? "×" : "") + std::to_string(dims[i]);
    throw InputError(
        fmt::format("{}: dataset '{}' has rank {} and shape {}; a series is "
                    "one-dimensional (N or N×1): select one channel",
                    path, dataset, rank, shape));
  }
  handles_->rank = rank;
  handles_->size = static_cast<std::size_t>(count);
}

Hdf5SeriesDataset::~Hdf5SeriesDataset() = default;

std::size_t Hdf5SeriesDataset::size() const { return handles_->size; }

void Hdf5SeriesDataset::Read(std::size_t first, std::size_t count, double scale,
                             double* out) const {
  const Handles& h = *handles_;
  if (count == 0) return;
  // The hyperslab [first, first + count) along the samples' axis of the file's dataspace.
  Handle file_space(H5Dget_space(h.data.get()), H5Sclose);
  hsize_t start[2] = {0, 0};
  hsize_t extent[2] = {1, 1};
  start[h.axis] = first;
  extent[h.axis] = count;
  const hsize_t memory_extent[1] = {count};
  Handle memory_space(H5Screate_simple(1, memory_extent, nullptr), H5Sclose);
  if (H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, extent, nullptr) < 0 ||
      H5Dread(h.data.get(), H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(), H5P_DEFAULT,
              out) < 0) {
    throw InputError(h.path + ": reading dataset '" + h.dataset + "' failed");
  }
  for (std::size_t i = 0; i < count; ++i) {
    out[i] *= scale;
    if (!std::isfinite(out[i])) {
      throw InputError(
          fmt::format("{}: dataset '{}' sample {} is not finite", h.path, h.dataset, first + i));
    }
  }
}

void WriteHdf5Series(const std::string& path, const std::string& dataset,
                     const std::vector<double>& values) {
  SilenceHdf5();
  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (file.get() < 0) throw InputError(path + ": cannot create the HDF5 file");
  const hsize_t dims[1] = {values.size()};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  Handle data(H5Dcreate2(file.get(), dataset.c_str(), H5T_IEEE_F64LE, space.get(), lcpl.get(),
                         H5P_DEFAULT, H5P_DEFAULT),
              H5Dclose);
  if (data.get() < 0) throw InputError(path + ": cannot create dataset '" + dataset + "'");
  if (H5Dwrite(data.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    throw InputError(path + ": writing dataset '" + dataset + "' failed");
  }
}

}  // namespace gyrolab::io
