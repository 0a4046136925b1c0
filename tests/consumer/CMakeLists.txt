# A project outside olc's build that uses the installed package, as a user's
# would: configured by the ctest entry "install_consumer" (label install)
# with CMAKE_PREFIX_PATH set to a fresh `cmake --install` prefix.
cmake_minimum_required(VERSION 3.20)
project(olc_consumer LANGUAGES CXX)

find_package(olc 0.2 REQUIRED)
message(STATUS "olc ${olc_VERSION} from ${olc_DIR}")

add_executable(olc_consumer main.cpp)
target_link_libraries(olc_consumer PRIVATE olc::kernel)  # brings C++20, the headers and every dependency
