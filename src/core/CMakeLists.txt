vtank_add_layer(core
  SOURCES
    error.cpp
  LIBS Eigen3::Eigen fmt::fmt tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
