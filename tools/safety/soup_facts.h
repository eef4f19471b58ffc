#pragma once
// The machine half of the SOUP list, gathered by scripts/check-soup.sh from this build into
// one tab-separated file, a fact a line:
//
//   needed   EXE  SONAME  PATH  PACKAGE      a library the executable links directly (ELF NEEDED)
//   ldd      EXE  SONAME  PATH  PACKAGE      every library ldd shows, transitive ones too
//   include  HEADER  PATH  PACKAGE  FILE     a header one of our files includes with <...>
//   package  PACKAGE  VERSION  SOURCE        dpkg-query of every package above
//   depends  PACKAGE  CONSTRAINT             the .deb's Depends, from dpkg-shlibdeps
//
// PACKAGE is "?" where dpkg owns no such file, PATH "?" where an include was not found in
// the build's dependency files.
#include <map>
#include <string>
#include <vector>

#include "tools/safety/problem.h"

namespace exo::safety {

struct LinkedLibrary {
    std::string executable;
    std::string soname;
    std::string path;
    std::string package;
};

struct IncludedHeader {
    std::string header;
    std::string path;
    std::string package;
    std::string includer;
};

struct InstalledPackage {
    std::string version;
    std::string source;
};

struct SoupFacts {
    std::vector<LinkedLibrary> needed;
    std::vector<LinkedLibrary> ldd;
    std::vector<IncludedHeader> includes;
    std::map<std::string, InstalledPackage> packages;
    std::map<std::string, std::string> depends;  // package -> "(>= 2.34)"
};

SoupFacts parseSoupFacts(const std::string& text, Problems& problems);

}  // namespace exo::safety
