# body: the body data base of §3 (segments, joints, standard position, anthropometry,
# reference systems, the four data base primitives, centre of gravity, collisions).
# Depends on support and GLM only; knows nothing of actors or messages.
add_library(labansim_body
  anthropometry.cpp
  body_file.cpp
  chain_descent.cpp
  collision.cpp
  data_base.cpp
  enclosure.cpp
  geometry.cpp
  json_locator.cpp
  linkage.cpp
  linkage_candidate.cpp
  linkage_swivel.cpp
  long_chain.cpp
  one_segment.cpp
  primitives.cpp
  reference.cpp
  skeleton.cpp
  standard_figure.cpp
  stop_function.cpp
  surface_geometry.cpp
  surface_points.cpp
  two_segment.cpp
)
target_include_directories(labansim_body PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(labansim_body PUBLIC labansim_support glm::glm
  PRIVATE nlohmann_json::nlohmann_json labansim_warnings)
target_compile_definitions(labansim_body PUBLIC GLM_FORCE_XYZW_ONLY)
