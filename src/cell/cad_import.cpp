#include "cell/cad_import.hpp"

#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <Bnd_Box.hxx>
#include <BRep_Tool.hxx>
#include <IGESCAFControl_Reader.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_Printer.hxx>
#include <Poly_Triangulation.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TDF_ChildIterator.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <TCollection_HAsciiString.hxx>
#include <XSControl_WorkSession.hxx>

#include <cctype>
#include <cmath>
#include <fstream>

#include <fmt/format.h>

namespace wearplace {

namespace {

// OpenCASCADE's own messages of a read, its failures and alarms kept to be quoted in an error (its
// printers print nothing of ours)
class KeptMessages : public Message_Printer {
 public:
  std::string first() const { return messages_.empty() ? std::string() : messages_.front(); }

 protected:
  void send(const TCollection_AsciiString& text, const Message_Gravity gravity) const override {
    if (gravity < Message_Alarm || messages_.size() >= 8) return;
    std::string line = text.ToCString();
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
    if (!line.empty()) messages_.push_back(line);
  }

 private:
  mutable std::vector<std::string> messages_;
};

std::string label_name(const TDF_Label& label) {
  Handle(TDataStd_Name) name;
  if (!label.FindAttribute(TDataStd_Name::GetID(), name)) return {};
  const TCollection_AsciiString ascii(name->Get());
  return ascii.ToCString();
}

// The tessellated faces of a shape (already meshed), in metres (the document's unit): each face's triangulation moved
// by its location, its triangles turned where the face is reversed, so that they face outwards.
void add_faces(const TopoDS_Shape& shape, TriangleMesh& out) {
  for (TopExp_Explorer e(shape, TopAbs_FACE); e.More(); e.Next()) {
    const TopoDS_Face& face = TopoDS::Face(e.Current());
    TopLoc_Location location;
    const Handle(Poly_Triangulation) t = BRep_Tool::Triangulation(face, location);
    if (t.IsNull()) continue;
    const gp_Trsf X = location.Transformation();
    const int offset = static_cast<int>(out.vertices.size());
    for (int i = 1; i <= t->NbNodes(); ++i) {
      const gp_Pnt p = t->Node(i).Transformed(X);
      out.vertices.emplace_back(p.X(), p.Y(), p.Z());
    }
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for (int i = 1; i <= t->NbTriangles(); ++i) {
      int a = 0, b = 0, c = 0;
      t->Triangle(i).Get(a, b, c);
      if (reversed) std::swap(b, c);
      out.triangles.push_back({offset + a - 1, offset + b - 1, offset + c - 1});
    }
  }
}

// Walks the document's free shapes: an assembly's components with their placements, down to the
// simple shapes, each a part with the name of its instance (else of its shape) and its colour.
class PartCollector {
 public:
  // `deflection` in the document's lengths, which `scale` turns into metres
  PartCollector(const Handle(XCAFDoc_ShapeTool)& shapes, const Handle(XCAFDoc_ColorTool)& colours, double deflection, double scale)
      : shapes_(shapes), colours_(colours), deflection_(deflection), scale_(scale) {}

  void collect(const TDF_Label& label, const TopLoc_Location& placement, const std::string& instance_name, CadFile& out) {
    TDF_Label shape_label = label;
    if (XCAFDoc_ShapeTool::IsReference(label)) XCAFDoc_ShapeTool::GetReferredShape(label, shape_label);
    if (XCAFDoc_ShapeTool::IsAssembly(shape_label)) {
      TDF_LabelSequence components;
      XCAFDoc_ShapeTool::GetComponents(shape_label, components);
      for (int i = 1; i <= components.Length(); ++i) {
        const TDF_Label& c = components.Value(i);
        collect(c, placement * XCAFDoc_ShapeTool::GetLocation(c), label_name(c), out);
      }
      return;
    }
    const TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(shape_label).Located(placement);
    if (shape.IsNull()) return;
    CadPart part;
    part.name = !instance_name.empty() ? instance_name : label_name(shape_label);
    Quantity_Color colour;
    if (colours_->GetColor(label, XCAFDoc_ColorSurf, colour) || colours_->GetColor(label, XCAFDoc_ColorGen, colour) ||
        colours_->GetColor(shape_label, XCAFDoc_ColorSurf, colour) || colours_->GetColor(shape_label, XCAFDoc_ColorGen, colour)) {
      part.has_colour = true;
      double r = 0, g = 0, b = 0;
      colour.Values(r, g, b, Quantity_TOC_sRGB);
      part.colour = {static_cast<float>(r), static_cast<float>(g), static_cast<float>(b)};
    }
    BRepMesh_IncrementalMesh mesh(shape, deflection_, false, 0.5, false);
    add_faces(shape, part.mesh);
    if (scale_ != 1.0)
      for (Vector3& v : part.mesh.vertices) v *= scale_;
    if (!part.mesh.triangles.empty()) out.parts.push_back(std::move(part));
  }

 private:
  Handle(XCAFDoc_ShapeTool) shapes_;
  Handle(XCAFDoc_ColorTool) colours_;
  double deflection_, scale_;
};

// The diagonal of the box of the document's shapes (its lengths), 0 when the box is empty or
// unbounded. `tight`: OpenCASCADE's optimal box (slower); else a quick box that may be larger (a
// B-spline's control points), never smaller.
double shapes_diagonal(const TDF_LabelSequence& roots, bool tight) {
  Bnd_Box box;
  for (int i = 1; i <= roots.Length(); ++i) {
    const TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(roots.Value(i));
    if (shape.IsNull()) continue;
    if (tight) BRepBndLib::AddOptimal(shape, box, false, false);
    else BRepBndLib::Add(shape, box, false);
  }
  if (box.IsVoid() || box.IsOpen()) return 0.0;
  return std::sqrt(box.SquareExtent());
}

// the length unit the file names (the reader converts every length to the document's)
std::string file_unit(STEPCAFControl_Reader& reader) {
  TColStd_SequenceOfAsciiString lengths, angles, solid_angles;
  reader.ChangeReader().FileUnits(lengths, angles, solid_angles);
  return lengths.IsEmpty() ? std::string() : std::string(lengths.First().ToCString());
}
// metres per unit of an IGES unit flag (global section field 14), 0 for 3 (named) and unknown flags
double iges_flag_metres(int flag) {
  static const double metres[] = {0, 0.0254, 0.001, 0, 0.3048, 1609.344, 1.0, 1000.0, 2.54e-5, 1e-6, 0.01, 2.54e-8};
  return flag >= 1 && flag <= 11 ? metres[flag] : 0.0;
}

// The unit flag of an IGES file's global section, read here on its own (-1 when it cannot be): some
// files (Rhino's, which start "1H,,1H;") are misread by OpenCASCADE 7.6, which then takes inches.
int iges_unit_flag(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line, global;
  while (std::getline(in, line))
    if (line.size() >= 73 && line[72] == 'G') global += line.substr(0, 72);
  if (global.empty()) return -1;
  char delimiter = ',';
  if (global.size() >= 3 && global.compare(0, 2, "1H") == 0) delimiter = global[2];
  // fields, a Hollerith string (nH followed by n characters) read whole
  std::vector<std::string> fields;
  std::size_t i = 0;
  while (i <= global.size() && fields.size() < 14) {
    std::size_t j = i;
    while (j < global.size() && std::isdigit(static_cast<unsigned char>(global[j]))) ++j;
    if (j > i && j < global.size() && global[j] == 'H') {
      const std::size_t n = std::stoul(global.substr(i, j - i));
      fields.push_back(global.substr(j + 1, n));
      i = j + 1 + n;
    } else {
      const std::size_t end = global.find_first_of(std::string(1, delimiter) + ";", i);
      fields.push_back(global.substr(i, end == std::string::npos ? std::string::npos : end - i));
      i = end == std::string::npos ? global.size() : end;
    }
    if (i < global.size() && (global[i] == delimiter || global[i] == ';')) ++i;
    else if (i >= global.size()) break;
  }
  if (fields.size() < 14) return -1;
  try {
    return std::stoi(fields[13]);
  } catch (const std::exception&) {
    return -1;
  }
}

std::string file_unit(IGESCAFControl_Reader& reader) {
  const Handle(IGESData_IGESModel) model = Handle(IGESData_IGESModel)::DownCast(reader.WS()->Model());
  if (model.IsNull()) return {};
  const IGESData_GlobalSection& g = model->GlobalSection();
  return g.UnitName().IsNull() ? fmt::format("unit flag {}", g.UnitFlag()) : std::string(g.UnitName()->ToCString());
}

// the IGES model's unit flag as OpenCASCADE read it
int occt_unit_flag(IGESCAFControl_Reader& reader) {
  const Handle(IGESData_IGESModel) model = Handle(IGESData_IGESModel)::DownCast(reader.WS()->Model());
  return model.IsNull() ? -1 : model->GlobalSection().UnitFlag();
}
int occt_unit_flag(STEPCAFControl_Reader&) { return -1; }

// reads `file` into `doc` with names and colours; an error message, or empty
template <class Reader>
std::string read_into(const std::string& file, const char* format, Handle(TDocStd_Document)& doc, std::string& unit, int& unit_flag) {
  Reader reader;
  reader.SetColorMode(true);
  reader.SetNameMode(true);
  const IFSelect_ReturnStatus status = reader.ReadFile(file.c_str());
  if (status != IFSelect_RetDone)
    return fmt::format("OpenCASCADE could not read it as {} ({})", format, status == IFSelect_RetError ? "a syntax error" : status == IFSelect_RetFail ? "it failed" : "nothing read");
  unit = file_unit(reader);
  unit_flag = occt_unit_flag(reader);
  if (!reader.Transfer(doc)) return "OpenCASCADE read it but could not turn it into shapes";
  return {};
}

}  // namespace

bool is_cad_format(const std::string& ext) { return ext == "step" || ext == "stp" || ext == "iges" || ext == "igs"; }

CadFile import_cad(const std::string& file, const std::string& ext, double deflection, double max_diagonal) {
  CadFile out;
  try {
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_Printer));  // (OCCT's messages are not ours to print)
    const Handle(KeptMessages) kept = new KeptMessages();
    Message::DefaultMessenger()->AddPrinter(kept);
    const Handle(XCAFApp_Application) app = XCAFApp_Application::GetApplication();
    Handle(TDocStd_Document) doc;
    app->NewDocument("MDTV-XCAF", doc);
    // the readers convert every length to the document's unit: metres, set for each document (the
    // readers' own default is process-wide state that one file would leave to the next)
    XCAFDoc_DocumentTool::SetLengthUnit(doc, 1.0);
    const bool step = ext == "step" || ext == "stp";
    int occt_flag = -1;
    out.error = step ? read_into<STEPCAFControl_Reader>(file, "STEP", doc, out.unit, occt_flag)
                     : read_into<IGESCAFControl_Reader>(file, "IGES", doc, out.unit, occt_flag);
    // an IGES unit OpenCASCADE misread: its lengths rescaled to the file's own unit
    double rescale = 1.0;
    if (!step) {
      const int flag = iges_unit_flag(file);
      if (flag != occt_flag && iges_flag_metres(flag) > 0 && iges_flag_metres(occt_flag) > 0) {
        rescale = iges_flag_metres(flag) / iges_flag_metres(occt_flag);
        out.corrected_unit = fmt::format("the file's global section says unit flag {}, which OpenCASCADE read as flag {}: its lengths are scaled by {:.6g}",
                                         flag, occt_flag, rescale);
        out.unit = fmt::format("unit flag {}", flag);
      }
    }
    if (out.error.empty()) {
      const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
      const Handle(XCAFDoc_ColorTool) colours = XCAFDoc_DocumentTool::ColorTool(doc->Main());
      TDF_LabelSequence roots;
      shapes->GetFreeShapes(roots);
      // a part far too large for a cell (a unit mistake) is not tessellated: at a cell's chordal
      // tolerance that would take minutes and gigabytes before its size is seen
      const double diagonal = rescale * shapes_diagonal(roots, false) > max_diagonal ? rescale * shapes_diagonal(roots, true) : 0.0;
      if (diagonal > max_diagonal) {
        out.untessellated_diagonal = diagonal;
      } else {
        PartCollector collector(shapes, colours, deflection / rescale, rescale);
        for (int i = 1; i <= roots.Length(); ++i) collector.collect(roots.Value(i), TopLoc_Location(), {}, out);
        if (out.parts.empty()) out.error = "it holds no surface OpenCASCADE could tessellate (no solid, shell or face)";
      }
    }
    app->Close(doc);
    Message::DefaultMessenger()->RemovePrinter(kept);
    if (!out.error.empty() && !kept->first().empty()) out.error += fmt::format("; OpenCASCADE said: \"{}\"", kept->first());
  } catch (const Standard_Failure& e) {
    out.error = fmt::format("OpenCASCADE failed on it: {}", e.GetMessageString() ? e.GetMessageString() : e.DynamicType()->Name());
  }
  return out;
}

}  // namespace wearplace
