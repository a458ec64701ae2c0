// The translation unit that builds the project's precompiled header
// (cmake/Meshless_precompiled_headers.cmake); it defines nothing.
