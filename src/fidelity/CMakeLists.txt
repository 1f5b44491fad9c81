# The fidelity bench: runs against a reference (ARGoS) and the statistics comparing them.
sf_folder_library(sf_fidelity sf_config sf_sim fmt::fmt Threads::Threads)
