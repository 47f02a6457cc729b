// The unit that carries Catch2's precompiled header (tests/CMakeLists.txt): the test
// programs reuse the header it precompiles; it defines nothing itself.
