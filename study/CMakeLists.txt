# study: metrics of a run and `labansim study` (README.md). Above exporters, below app.
labansim_folder_library(labansim_study labansim_exporters labansim_monitor labansim_messages labansim_body
                        nlohmann_json::nlohmann_json)
