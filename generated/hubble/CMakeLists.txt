# CMakeLists.txt -- the generated model "hubble" as a C library target (generated -- do not edit)
# generator: "flexmex 0.1.0"
# template:  model.cmake.j2
#
# In a C or C++ project:
#   add_subdirectory(path/to/generated/hubble flexmex_hubble)
#   target_link_libraries(your_target PRIVATE flexmex::hubble)
# gives hubble.h on the include path and links hubble.c, hubble_jac.c (and libm).
cmake_minimum_required(VERSION 3.10)
project(flexmex_hubble VERSION 0.1.0 LANGUAGES C)

add_library(flexmex_hubble STATIC hubble.c hubble_jac.c)
add_library(flexmex::hubble ALIAS flexmex_hubble)
target_include_directories(flexmex_hubble PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(flexmex_hubble PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
find_library(FLEXMEX_HUBBLE_LIBM m)
if(FLEXMEX_HUBBLE_LIBM)
  target_link_libraries(flexmex_hubble PUBLIC ${FLEXMEX_HUBBLE_LIBM})
endif()
