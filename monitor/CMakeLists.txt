# monitor: see README.md. Sources are every .cpp of the folder. Knows the progression processor
# only by its messages (monitor/progression_hooks.hpp); network/ wires the two together.
labansim_folder_library(labansim_monitor labansim_actors labansim_messages labansim_body)
