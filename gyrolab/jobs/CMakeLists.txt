gyrolab_module(NAME jobs DEPS core sim blocks earth instruments lab records procedures reduction
  io scenario EXTERNAL fmt::fmt nlohmann_json::nlohmann_json)
