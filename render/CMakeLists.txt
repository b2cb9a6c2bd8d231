if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gl_context.cc)
  include(sources.cmake)
endif()
