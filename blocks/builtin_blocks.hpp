#pragma once
// The built-in block library (libflotilla_blocks): every block in blocks/ registers its
// types (FLOTILLA_REGISTER_BLOCK) when the library is loaded.
//
// A program that makes blocks only by name (the command line, the benchmark) calls no
// function of the library otherwise, and a linker that drops unused shared libraries
// (Debian's default, --as-needed) would leave the registry without its blocks: it calls
// link_builtin_blocks() once, which does nothing but keep the library linked.
namespace flotilla {

void link_builtin_blocks();

}  // namespace flotilla
