# actors: see README.md. Sources are every .cpp of the folder.
labansim_folder_library(labansim_actors labansim_messages labansim_body Boost::fiber Boost::context xxhash)
