// The one Catch2 main of every test executable (compiled once, see tests/CMakeLists.txt).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
