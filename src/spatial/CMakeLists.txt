sf_folder_library(sf_spatial sf_core)
