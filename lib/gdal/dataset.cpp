#include "dataset.hpp"

#include <mutex>

namespace sprout::gdal {

Dataset open_dataset(const std::string& file, unsigned int flags) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  return Dataset(GDALDataset::Open(file.c_str(), flags));
}

}  // namespace sprout::gdal
