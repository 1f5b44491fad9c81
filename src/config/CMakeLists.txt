# Configuration: parsing and validation (toml++), limits, the files a command reads and writes,
# results as JSON.
sf_folder_library(sf_config sf_core sf_sim PkgConfig::TOMLPP fmt::fmt)
