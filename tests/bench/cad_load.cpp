// How long a large STEP assembly takes to load as a cell object (docs/PERFORMANCE.md, "STEP and IGES"):
// the as1 assembly of tests/data/cad copied N times side by side as distinct solids (a copy of the
// geometry each, so that the file grows with N: about 20 MB at N = 17), written as one STEP file, then
// read, tessellated and cleaned the way a study's cell is (load_mesh, through the importer process).
//
//   build/tests/bench/cad_load [N] [TESSELLATION_MM]
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include <BRepBuilderAPI_Transform.hxx>
#include <BRep_Builder.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_Printer.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <TopoDS_Compound.hxx>

#include "cell/mesh.hpp"

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 17;
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_Printer));
  const double tessellation = (argc > 2 ? std::atof(argv[2]) : 0.5) * 1e-3;
  const std::string source = std::string(WEARPLACE_SOURCE_DIR) + "/tests/data/cad/as1-oc-214.stp";
  const std::string file = (std::filesystem::temp_directory_path() / "wearplace-cad-load.step").string();
  STEPControl_Reader reader;
  if (reader.ReadFile(source.c_str()) != IFSelect_RetDone || reader.TransferRoots() == 0) {
    std::fprintf(stderr, "cannot read %s\n", source.c_str());
    return 1;
  }
  const TopoDS_Shape as1 = reader.OneShape();
  BRep_Builder builder;
  TopoDS_Compound all;
  builder.MakeCompound(all);
  for (int i = 0; i < n; ++i) {
    gp_Trsf move;
    move.SetTranslation(gp_Vec(250.0 * (i % 10), 200.0 * (i / 10), 0.0));
    builder.Add(all, BRepBuilderAPI_Transform(as1, move, true).Shape());  // (copied: distinct geometry)
  }
  STEPControl_Writer writer;
  writer.Transfer(all, STEPControl_AsIs);
  writer.Write(file.c_str());
  const double mb = static_cast<double>(std::filesystem::file_size(file)) / 1e6;
  for (int run = 0; run < 3; ++run) {
    wearplace::MeshImport import;
    import.file = file;
    import.tessellation = tessellation;
    wearplace::MeshInfo info;
    wearplace::Diagnostics diagnostics;
    const auto t0 = std::chrono::steady_clock::now();
    const wearplace::TriangleMesh mesh = wearplace::load_mesh(import, info, diagnostics);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%d copies of as1: %.1f MB, %zu solids, %zu triangles at %.2g mm, loaded in %.2f s\n", n, mb, info.parts.size(), mesh.size(),
                tessellation * 1e3, s);
  }
  std::filesystem::remove(file);
  return 0;
}
