# network: the assembly of the paper's network of processors (§2.1, Figure 2.8) for a whole
# score: per figure a routing point, the joint processors, the progression processor and the
# monitor; the clock all figures share; the fibers and threads they run on. See README.md.
labansim_folder_library(labansim_network labansim_monitor labansim_progression labansim_actors
  labansim_messages labansim_body)
