// A sprout module of another sprout version, which module_symbol must refuse before it looks up
// anything else in it (test_gdal_module.cpp installs it as libsprout_gdal.so beside a core).
extern "C" __attribute__((visibility("default"))) const char* const sprout_gdal_operations_version =
    "0.0.0";
