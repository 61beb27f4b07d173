# messages: the paper's instruction types (§2.2, §2.3, §4.1, §6), the network's messages and the
# step-6 pose record as plain value data, and exact rational time with overflow-checked
# arithmetic. See README.md. Depends on body (names, geometry, the primitives' results) and
# support.
add_library(labansim_messages actor_name.cpp codec.cpp network.cpp pose_record.cpp program.cpp rational.cpp stream.cpp)
target_include_directories(labansim_messages PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(labansim_messages PUBLIC labansim_body labansim_support Boost::headers
  PRIVATE labansim_warnings)
