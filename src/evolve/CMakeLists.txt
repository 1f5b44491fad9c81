# Evolution of parameters: spec, genetic algorithm, evaluation (threads or the MPI farm), store.
sf_folder_library(sf_evolve sf_store sf_cluster sf_config sf_sim fmt::fmt)
