# A user's project, outside scc's source tree, built against an installed scc.
cmake_minimum_required(VERSION 3.25)
project(GreeterProject LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(scc 0.1 CONFIG REQUIRED)
scc_add_statechart_group(GreeterPlugin GROUP Greeter/source/Greeter/statecharts/GreeterGroup/GreeterGroup.scgxml)
