gyrolab_module(NAME io DEPS core earth records
  EXTERNAL fmt::fmt nlohmann_json::nlohmann_json hdf5::hdf5
  TEST_DEPS reduction)
# Its RAII handles hold types of an anonymous namespace, which GCC flags when the file is
# included into a batch (-Wsubobject-linkage).
set_source_files_properties(hdf5_series.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
