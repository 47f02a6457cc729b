# A project outside miniGL's tree that uses the installed package the documented way:
# find_package(minigl) and the imported targets minigl::gl (shared) and
# minigl::gl_static. The install test configures, builds and runs it.
cmake_minimum_required(VERSION 3.25)
project(minigl_consumer LANGUAGES C)

find_package(minigl 0.1 REQUIRED)

add_executable(consumer_shared main.c)
target_link_libraries(consumer_shared PRIVATE minigl::gl)

add_executable(consumer_static main.c)
target_link_libraries(consumer_static PRIVATE minigl::gl_static)
