# import-argos: CPFA-ARGoS and ARPC-authors XML experiment files onto the configuration.
sf_folder_library(sf_argos_import sf_config sf_sim pugixml::pugixml fmt::fmt)
