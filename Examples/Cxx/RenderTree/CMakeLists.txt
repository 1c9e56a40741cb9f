# A standalone project using an installed SLIM-VTK:
#   cmake -S Examples/Cxx/RenderTree -B build-example -DSLIM_DIR=PREFIX/lib/cmake/slim
#   cmake --build build-example && build-example/RenderTree tree.vtp out.png
cmake_minimum_required(VERSION 3.16)
project(RenderTree LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(SLIM REQUIRED)
find_package(VTK REQUIRED COMPONENTS IOImage)

add_executable(RenderTree RenderTree.cxx)
target_link_libraries(RenderTree PRIVATE SLIM::IO SLIM::Rendering VTK::IOImage)
vtk_module_autoinit(TARGETS RenderTree MODULES SLIM::Rendering VTK::RenderingOpenGL2)
