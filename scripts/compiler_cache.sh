# shellcheck shell=bash disable=SC2034
# Sourced by the build scripts, from the repository's root: compile through ccache when it is
# installed. CCACHE_BASEDIR is the root, so a clone in another folder reuses the same entries;
# CCACHE_NOHASHDIR does the same for the builds with debug information (the sanitizer runs),
# whose debug information then names the folder that compiled an object first. The sloppiness
# lets ccache cache the test programs' precompiled header and the sources that use it.
# Sets cache_flags: the CMake options that name the launcher (or clear it without ccache).
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR=$PWD
  export CCACHE_NOHASHDIR=1
  export CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
  cache_flags=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
else
  cache_flags=(-DCMAKE_C_COMPILER_LAUNCHER= -DCMAKE_CXX_COMPILER_LAUNCHER=)
fi
