# Controllers: cpfa/ gpfa/ arpc/ ddsa/ (each <algo>.h/.cpp + params); they see Perception, return Command.
sf_folder_library(sf_controllers sf_core sf_motion sf_clustering fmt::fmt)
