# monitor: see README.md. Sources are every .cpp of the folder. Depends on the progression
# processor (progression/) for the network it builds.
labansim_folder_library(labansim_monitor labansim_progression labansim_actors labansim_messages labansim_body)
