labansim_add_test(messages_tests
  SOURCES codec_test.cpp rational_test.cpp stream_test.cpp
  LIBS labansim_messages)
