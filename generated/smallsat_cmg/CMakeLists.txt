# CMakeLists.txt -- the generated model "smallsat_cmg" as a C library target (generated -- do not edit)
# generator: "flexmex 0.1.0"
# template:  model.cmake.j2
#
# In a C or C++ project:
#   add_subdirectory(path/to/generated/smallsat_cmg flexmex_smallsat_cmg)
#   target_link_libraries(your_target PRIVATE flexmex::smallsat_cmg)
# gives smallsat_cmg.h on the include path and links smallsat_cmg.c, smallsat_cmg_jac.c (and libm).
cmake_minimum_required(VERSION 3.10)
project(flexmex_smallsat_cmg VERSION 0.1.0 LANGUAGES C)

add_library(flexmex_smallsat_cmg STATIC smallsat_cmg.c smallsat_cmg_jac.c)
add_library(flexmex::smallsat_cmg ALIAS flexmex_smallsat_cmg)
target_include_directories(flexmex_smallsat_cmg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(flexmex_smallsat_cmg PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
find_library(FLEXMEX_SMALLSAT_CMG_LIBM m)
if(FLEXMEX_SMALLSAT_CMG_LIBM)
  target_link_libraries(flexmex_smallsat_cmg PUBLIC ${FLEXMEX_SMALLSAT_CMG_LIBM})
endif()
