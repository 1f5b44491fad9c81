# Sweeps: the sweep file, the run matrix and its seeds, the thread pool, progress and signals.
sf_folder_library(sf_sweep sf_config sf_sim fmt::fmt Threads::Threads)
