# progression: the progression processor of §6 (an actor like the joint processors), its
# registers, its plan of steps and jumps, and balance (§6.2). May depend on actors, messages and
# body; the network (network/) wires it to the monitor.
labansim_folder_library(labansim_progression labansim_actors labansim_messages labansim_body)
