# Seeded scenario variants (scenarios vary): pure, on core only, no MuJoCo.
wg_module(variants
  SOURCES variants.cc variants_writer.cc
  DEPS wg_core nlohmann_json::nlohmann_json)
