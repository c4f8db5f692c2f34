// The one source of the target that compiles the test suites' shared precompiled header
// (tests/CMakeLists.txt); it has no code of its own.
