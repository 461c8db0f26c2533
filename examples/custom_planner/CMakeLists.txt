# An out-of-tree project built against an installed trackcover:
#   cmake --install build --prefix /opt/trackcover
#   cmake -S examples/custom_planner -B /tmp/custom -DCMAKE_PREFIX_PATH=/opt/trackcover
#   cmake --build /tmp/custom && /tmp/custom/custom_planner scenarios/paper_fig5.yaml
cmake_minimum_required(VERSION 3.25)
project(custom_planner LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(trackcover 0.1 REQUIRED)
add_executable(custom_planner main.cpp gradient_ascent.cpp)
target_link_libraries(custom_planner PRIVATE trackcover::eval trackcover::planners trackcover::sim)
target_compile_options(custom_planner PRIVATE -Wall -Wextra -Wpedantic)
