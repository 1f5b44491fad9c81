# Configuration: parsing and validation (toml++), limits, the files a command reads and writes
# (resource layout CSVs, density mask PNGs via libpng), results as JSON.
sf_folder_library(sf_config sf_core sf_sim PkgConfig::TOMLPP PkgConfig::LIBPNG fmt::fmt)
