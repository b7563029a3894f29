#include "flapsim/cfd/io/checkpoint_file.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "flapsim/core/error.hpp"

namespace flapsim::cfd::io {

namespace fs = std::filesystem;

namespace {

// HDF5 prints its own error stack on stderr by default; the messages here say what failed.
void quiet_hdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

// fsync of a file or a folder by path.
void sync_path(const fs::path& p, int flags) {
  const int fd = ::open(p.c_str(), flags);
  if (fd < 0) throw IoError(fmt::format("{}: cannot open to sync: {}", p.string(), std::strerror(errno)));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw IoError(fmt::format("{}: fsync failed: {}", p.string(), std::strerror(err)));
}

template <class T>
void write_dataset(hid_t file, const fs::path& path, const std::string& name, hid_t type,
                   std::span<const T> values) {
  const hsize_t n = values.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t set = H5Dcreate2(file, name.c_str(), type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  herr_t rc = set < 0 ? -1 : 0;
  if (set >= 0 && n > 0) rc = H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  if (set >= 0) H5Dclose(set);
  H5Pclose(lcpl);
  H5Sclose(space);
  if (rc < 0) throw IoError(fmt::format("{}: cannot write '{}'", path.string(), name));
}

template <class T>
std::vector<T> read_dataset(hid_t file, const fs::path& path, const std::string& name, hid_t type) {
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0)
    throw IoError(fmt::format("{}: not a flapsim checkpoint of this kind: no '{}'", path.string(), name));
  const hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (set < 0) throw IoError(fmt::format("{}: '{}' is not an array", path.string(), name));
  const hid_t space = H5Dget_space(set);
  hsize_t n = 0;
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank == 1) H5Sget_simple_extent_dims(space, &n, nullptr);
  std::vector<T> out(n);
  herr_t rc = rank == 1 ? 0 : -1;
  if (rc == 0 && n > 0) rc = H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(space);
  H5Dclose(set);
  if (rc < 0) throw IoError(fmt::format("{}: cannot read '{}' (corrupt or of another kind)", path.string(), name));
  return out;
}

}  // namespace

CheckpointWriter::CheckpointWriter(fs::path file) : file_(std::move(file)), tmp_(file_) {
  quiet_hdf5();
  tmp_ += ".tmp";
  const hid_t h = H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (h < 0) throw IoError(fmt::format("{}: cannot create the checkpoint", tmp_.string()));
  h5_ = h;
}

CheckpointWriter::~CheckpointWriter() {
  if (h5_ >= 0) {
    H5Fclose(h5_);
    std::error_code ec;
    fs::remove(tmp_, ec);
  }
}

void CheckpointWriter::put(const std::string& name, std::span<const double> v) {
  write_dataset(h5_, tmp_, name, H5T_NATIVE_DOUBLE, v);
}
void CheckpointWriter::put(const std::string& name, std::span<const std::int64_t> v) {
  write_dataset(h5_, tmp_, name, H5T_NATIVE_INT64, v);
}
void CheckpointWriter::put(const std::string& name, double value) {
  put(name, std::span<const double>(&value, 1));
}
void CheckpointWriter::put_text(const std::string& name, const std::string& text) {
  write_dataset(h5_, tmp_, name, H5T_NATIVE_CHAR, std::span<const char>(text.data(), text.size()));
}

void CheckpointWriter::commit() {
  const herr_t rc = H5Fclose(h5_);
  h5_ = -1;
  if (rc < 0) throw IoError(fmt::format("{}: cannot close the checkpoint", tmp_.string()));
  sync_path(tmp_, O_RDONLY);
  std::error_code ec;
  fs::rename(tmp_, file_, ec);
  if (ec) throw IoError(fmt::format("{}: cannot rename to {}: {}", tmp_.string(), file_.string(), ec.message()));
  sync_path(file_.parent_path().empty() ? fs::path(".") : file_.parent_path(), O_RDONLY | O_DIRECTORY);
}

CheckpointReader::CheckpointReader(fs::path file) : file_(std::move(file)) {
  quiet_hdf5();
  if (!fs::exists(file_)) throw IoError(fmt::format("{}: no checkpoint there", file_.string()));
  const hid_t h = H5Fopen(file_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (h < 0) throw IoError(fmt::format("{}: not an HDF5 checkpoint (truncated or of another kind)", file_.string()));
  h5_ = h;
}

CheckpointReader::~CheckpointReader() {
  if (h5_ >= 0) H5Fclose(h5_);
}

bool CheckpointReader::has(const std::string& name) const {
  return H5Lexists(h5_, name.c_str(), H5P_DEFAULT) > 0;
}
std::vector<double> CheckpointReader::doubles(const std::string& name) const {
  return read_dataset<double>(h5_, file_, name, H5T_NATIVE_DOUBLE);
}
std::vector<std::int64_t> CheckpointReader::integers(const std::string& name) const {
  return read_dataset<std::int64_t>(h5_, file_, name, H5T_NATIVE_INT64);
}
double CheckpointReader::number(const std::string& name) const {
  const auto v = doubles(name);
  if (v.size() != 1) throw IoError(fmt::format("{}: '{}' holds {} values, not one", file_.string(), name, v.size()));
  return v[0];
}
std::string CheckpointReader::text(const std::string& name) const {
  const auto v = read_dataset<char>(h5_, file_, name, H5T_NATIVE_CHAR);
  return std::string(v.begin(), v.end());
}

}  // namespace flapsim::cfd::io
