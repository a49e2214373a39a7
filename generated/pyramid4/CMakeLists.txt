# CMakeLists.txt -- the generated model "pyramid4" as a C library target (generated -- do not edit)
# generator: "flexmex 0.1.0"
# template:  model.cmake.j2
#
# In a C or C++ project:
#   add_subdirectory(path/to/generated/pyramid4 flexmex_pyramid4)
#   target_link_libraries(your_target PRIVATE flexmex::pyramid4)
# gives pyramid4.h on the include path and links pyramid4.c, pyramid4_jac.c (and libm).
cmake_minimum_required(VERSION 3.10)
project(flexmex_pyramid4 VERSION 0.1.0 LANGUAGES C)

add_library(flexmex_pyramid4 STATIC pyramid4.c pyramid4_jac.c)
add_library(flexmex::pyramid4 ALIAS flexmex_pyramid4)
target_include_directories(flexmex_pyramid4 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(flexmex_pyramid4 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      C_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
find_library(FLEXMEX_PYRAMID4_LIBM m)
if(FLEXMEX_PYRAMID4_LIBM)
  target_link_libraries(flexmex_pyramid4 PUBLIC ${FLEXMEX_PYRAMID4_LIBM})
endif()
