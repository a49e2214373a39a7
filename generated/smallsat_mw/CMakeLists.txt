# CMakeLists.txt -- the generated model "smallsat_mw" as a C library target (generated -- do not edit)
# generator: "flexmex 0.1.0"
# template:  model.cmake.j2
#
# In a C or C++ project:
#   add_subdirectory(path/to/generated/smallsat_mw flexmex_smallsat_mw)
#   target_link_libraries(your_target PRIVATE flexmex::smallsat_mw)
# gives smallsat_mw.h on the include path and links smallsat_mw.c, smallsat_mw_jac.c (and libm).
cmake_minimum_required(VERSION 3.10)
project(flexmex_smallsat_mw VERSION 0.1.0 LANGUAGES C)

add_library(flexmex_smallsat_mw STATIC smallsat_mw.c smallsat_mw_jac.c)
add_library(flexmex::smallsat_mw ALIAS flexmex_smallsat_mw)
target_include_directories(flexmex_smallsat_mw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(flexmex_smallsat_mw PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
find_library(FLEXMEX_SMALLSAT_MW_LIBM m)
if(FLEXMEX_SMALLSAT_MW_LIBM)
  target_link_libraries(flexmex_smallsat_mw PUBLIC ${FLEXMEX_SMALLSAT_MW_LIBM})
endif()
