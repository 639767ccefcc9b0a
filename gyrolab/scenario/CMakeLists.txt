gyrolab_module(NAME scenario DEPS core earth sim io instruments lab
  EXTERNAL fmt::fmt tomlplusplus::tomlplusplus)
