labansim_add_test(body_tests
  SOURCES
    skeleton_test.cpp
    standard_position_test.cpp
    primitives_test.cpp
    random_primitives_test.cpp
    reference_test.cpp
    body_file_test.cpp
    collision_test.cpp
    pose_cache_test.cpp
    two_segment_test.cpp
    one_segment_test.cpp
    long_chain_test.cpp
    admissible_test.cpp
    surface_geometry_test.cpp
  LIBS labansim_body)
