#pragma once
// Opening a GDAL dataset: the drivers registered once per process, the dataset closed by
// GDALClose (which, unlike delete, also releases a dataset GDAL shares).
#include <gdal_priv.h>

#include <memory>
#include <string>

namespace sprout::gdal {

struct DatasetCloser {
  void operator()(GDALDataset* dataset) const { GDALClose(dataset); }
};
using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;

// GDALDataset::Open with GDAL's drivers registered (thread-safe); null when it cannot be opened.
Dataset open_dataset(const std::string& file, unsigned int flags);

}  // namespace sprout::gdal
