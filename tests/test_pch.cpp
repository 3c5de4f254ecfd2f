// The object that carries the tests' precompiled header (tests/test_pch.h); it compiles nothing.
