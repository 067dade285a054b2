// Where the running binary finds what ships with it: configs, the thesis's reference tables
// (results/reference/thesis) and vendored data (third_party/). Nothing is compiled in, so an
// installed binary works from any folder. HomeDir() is the first of:
//   1. $HRIBENCH_HOME;
//   2. <dir of the executable>/../share/hribench, when it exists (`cmake --install` layout);
//   3. the source tree a build-tree binary was configured from (CMake writes its path into
//      <build>/hribench-home beside the executable, or up to three folders above it for the test
//      programs in the build tree's subfolders);
//   4. the working directory.
// Run folders and the cache default to the working directory instead (cache.h, MakeRunDir).
#pragma once

#include <string>

namespace hribench::exp {

std::string HomeDir();

// HomeDir()/results/reference/thesis: the thesis's numbers the tables and reports cite.
std::string ReferenceDir();

// A data path as a user gave it: unchanged when absolute or present from the working
// directory; else HomeDir()/path when that exists (so `data/meshes` or `third_party/huric/en`
// resolve for a run started elsewhere); else unchanged, for the caller's error message.
std::string ResolveDataPath(const std::string& path);

}  // namespace hribench::exp
