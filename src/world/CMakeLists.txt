sf_folder_library(sf_world sf_core sf_spatial)
