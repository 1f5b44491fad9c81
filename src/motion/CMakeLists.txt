sf_folder_library(sf_motion sf_core sf_world sf_spatial fmt::fmt)
