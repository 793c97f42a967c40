#pragma once
// STEP and IGES through OpenCASCADE (cad_import.cpp alone includes it): the file's shapes with their
// names and colours (its XCAF document), each tessellated to a chordal tolerance, in metres (the file's
// own unit converted). Called by mesh.cpp inside its importer child process.

#include <array>
#include <string>
#include <vector>

#include "cell/mesh.hpp"

namespace wearplace {

struct CadPart {
  std::string name;                 // the solid's or its instance's name in the file ("" when it has none)
  bool has_colour = false;
  std::array<float, 3> colour{};    // sRGB 0..1, the surface colour the file gives
  TriangleMesh mesh;                // metres, the assembly's placement applied
};

struct CadFile {
  std::string error;                // empty: read
  std::string unit;                 // the file's length unit as it names it ("MM", "INCH", ...)
  std::string corrected_unit;       // when OpenCASCADE misread an IGES file's unit: what was corrected
  std::vector<CadPart> parts;       // one per solid (or free shell) of the assembly
  double untessellated_diagonal = 0;  // > 0: the shapes' box diagonal (m), past `max_diagonal`: no parts
};

// `ext`: step, stp, iges or igs. `deflection`: the chordal tolerance (m): no point of a face is farther
// than it from its triangles. Shapes whose box has a diagonal past `max_diagonal` (m) are not
// tessellated (see CadFile::untessellated_diagonal).
CadFile import_cad(const std::string& file, const std::string& ext, double deflection, double max_diagonal);

// Whether the extension (lower case, no dot) is one import_cad reads.
bool is_cad_format(const std::string& ext);

}  // namespace wearplace
