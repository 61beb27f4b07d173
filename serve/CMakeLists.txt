# serve: `labansim serve`, the local web server of the viewer (README.md). Sources are every
# .cpp of the folder. Boost.Asio and Boost.Beast are header-only in Debian's libboost-dev.
labansim_folder_library(labansim_serve labansim_network labansim_exporters labansim_frontends
                        Boost::headers spdlog::spdlog nlohmann_json::nlohmann_json Threads::Threads)
