# The subcommands: run, sweep (threads or MPI), evolve, export, report, frames, replay,
# import-argos.
sf_folder_library(sf_cli sf_evolve sf_fidelity sf_argos_import sf_store sf_sweep sf_cluster sf_config sf_viewer
                  sf_sim fmt::fmt)
