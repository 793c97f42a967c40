#pragma once
// Checks of a mesh or CAD file that its importer would mishandle (read past its end for ever, allocate
// what a corrupt count declares, loop on uninitialised memory), made in the parent before the file
// reaches the importer's child process. Each gives what is wrong, or nothing.

#include <optional>
#include <string>

namespace wearplace {

struct FileProblem {
  std::string what;  // after "mesh 'FILE': "
  std::string hint;
};

// a PLY header as assimp's reader sees it: an end_header line, and element counts the bytes after it can hold
std::optional<FileProblem> ply_header_problem(const std::string& file);

// a STEP file's entity instance names (#N = ...): one defined twice sends OpenCASCADE 7.6's reader
// into a second resolution pass that reads uninitialised memory (seen looping for ever). Names local
// to an &SCOPE may repeat by the standard, but no CAD exporter writes scopes: those are refused too.
std::optional<FileProblem> step_entity_problem(const std::string& file);

}  // namespace wearplace
