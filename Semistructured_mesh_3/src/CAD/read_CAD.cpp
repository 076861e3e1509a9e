// Copyright (c) 2026 The Semistructured_mesh_3 authors.
// This file is part of Semistructured_mesh_3, a package built on CGAL (www.cgal.org).
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The CAD component: STEP, IGES and BREP files read and tessellated through
// OpenCASCADE, the exact surfaces and curves kept for the projection of the
// surface mesh's nodes, and the gallery's simple shapes written as CAD. Built
// without OpenCASCADE, every entry point says so by name.

#include <CGAL/Semistructured_mesh_3/Error.h>
#include <CGAL/Semistructured_mesh_3/IO/CAD_tessellation.h>
#include <CGAL/Semistructured_mesh_3/internal/gallery/Box_with_cylinder_shape.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <string>

#ifdef CGAL_SSM3_USE_OPENCASCADE
#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Surface.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESCAFControl_Reader.hxx>
#include <IGESCAFControl_Writer.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESEntity.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_InterfaceModel.hxx>
#include <TCollection_HAsciiString.hxx>
#include <TransferBRep.hxx>
#include <Transfer_TransientProcess.hxx>
#include <XSControl_TransferReader.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Poly_PolygonOnTriangulation.hxx>
#include <Poly_Triangulation.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <STEPControl_Reader.hxx>
#include <ShapeAnalysis_Curve.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TCollection_AsciiString.hxx>
#include <TDF_ChildIterator.hxx>
#include <TDF_Label.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <XSControl_WorkSession.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pnt.hxx>
#include <gp_Pnt2d.hxx>

#include <cstdio>
#include <map>
#include <unordered_map>
#endif

namespace CGAL {
namespace Semistructured_mesh_3 {
namespace IO {

namespace {

std::string lower_extension(const std::string& filename)
{
  const std::size_t dot = filename.find_last_of('.');
  std::string e = dot == std::string::npos ? std::string() : filename.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

enum class Cad_format { STEP, IGES, BREP };

Cad_format cad_format(const std::string& filename)
{
  const std::string e = lower_extension(filename);
  if(e == "step" || e == "stp")
    return Cad_format::STEP;
  if(e == "iges" || e == "igs")
    return Cad_format::IGES;
  if(e == "brep" || e == "brp")
    return Cad_format::BREP;
  throw Input_error(filename + ": unknown CAD format '." + e + "' (expected .step, .stp, .iges, .igs, .brep or .brp)");
}

[[maybe_unused]] std::string no_cad_support(const std::string& filename)
{
  return filename + ": CAD files (STEP, IGES, BREP) need OpenCASCADE, and this build of Semistructured_mesh_3 was "
                    "made without it (install libocct-data-exchange-dev, libocct-modeling-algorithms-dev and "
                    "libocct-ocaf-dev, then configure again), or give the geometry as a tagged surface (.stl, "
                    ".obj, .ply, .off, .msh)";
}

} // namespace

bool is_cad_file(const std::string& filename)
{
  const std::string e = lower_extension(filename);
  return e == "step" || e == "stp" || e == "iges" || e == "igs" || e == "brep" || e == "brp";
}

#ifndef CGAL_SSM3_USE_OPENCASCADE

bool cad_support() { return false; }

CAD_tessellation tessellate_cad_file(const std::string& filename, const CAD_options&)
{
  cad_format(filename);
  throw Input_error(no_cad_support(filename));
}

namespace internal {
void write_box_with_cylinder_cad(const Semistructured_mesh_3::internal::gallery::Box_with_cylinder&,
                                 const std::string& filename)
{
  cad_format(filename);
  throw Input_error(no_cad_support(filename));
}
} // namespace internal

#else // CGAL_SSM3_USE_OPENCASCADE

bool cad_support() { return true; }

namespace {

using Point = Exact_surface_geometry::Point;

Point to_point(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
gp_Pnt to_gp(const Point& p) { return gp_Pnt(p[0], p[1], p[2]); }

/// Silences OpenCASCADE's messenger while alive (its readers print to the terminal).
class Quiet_messenger
{
public:
  Quiet_messenger() : printers_(Message::DefaultMessenger()->Printers())
  {
    Message::DefaultMessenger()->ChangePrinters().Clear();
  }
  ~Quiet_messenger() { Message::DefaultMessenger()->ChangePrinters() = printers_; }

private:
  Message_SequenceOfPrinters printers_;
};

/// OpenCASCADE's name of a length unit from the STEP/IGES file's or the user's.
std::string cascade_unit(const std::string& unit, const std::string& filename)
{
  std::string u = unit;
  std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return char(std::toupper(c)); });
  if(u == "MM" || u == "MILLIMETRE" || u == "MILLIMETER" || u == "MILLI METRE")
    return "MM";
  if(u == "CM" || u == "CENTIMETRE" || u == "CENTIMETER" || u == "CENTI METRE")
    return "CM";
  if(u == "M" || u == "METRE" || u == "METER")
    return "M";
  if(u == "IN" || u == "INCH")
    return "INCH";
  if(u == "FT" || u == "FOOT")
    return "FT";
  if(u == "KM" || u == "KILOMETRE" || u == "KILOMETER" || u == "KILO METRE")
    return "KM";
  if(u == "UM" || u == "MICROMETRE" || u == "MICROMETER" || u == "MICRO METRE")
    return "UM";
  throw Input_error(filename + ": unknown length unit '" + unit + "' (expected mm, cm, m, in or ft)");
}

std::string lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

/// A name fit for a patch: printable, no spaces at the ends.
std::string clean_name(const TCollection_ExtendedString& name)
{
  const TCollection_AsciiString ascii(name, '_');
  std::string s = ascii.ToCString();
  for(char& c : s)
    if(!std::isprint(static_cast<unsigned char>(c)))
      c = '_';
  while(!s.empty() && s.back() == ' ')
    s.pop_back();
  while(!s.empty() && s.front() == ' ')
    s.erase(s.begin());
  return s;
}

/// The names and colours the document gives to faces, by the face's TShape.
void collect_face_names(const Handle(TDocStd_Document) & document,
                        std::map<const TopoDS_TShape*, std::string>& names)
{
  const Handle(XCAFDoc_ColorTool) colours = XCAFDoc_DocumentTool::ColorTool(document->Main());
  std::map<const TopoDS_TShape*, std::string> by_colour;
  for(TDF_ChildIterator it(document->Main(), true); it.More(); it.Next()) {
    const TDF_Label label = it.Value();
    TopoDS_Shape shape;
    if(!XCAFDoc_ShapeTool::GetShape(label, shape) || shape.IsNull() || shape.ShapeType() != TopAbs_FACE)
      continue;
    Handle(TDataStd_Name) name;
    if(label.FindAttribute(TDataStd_Name::GetID(), name)) {
      const std::string s = clean_name(name->Get());
      if(!s.empty())
        names.emplace(shape.TShape().get(), s);
    }
    Quantity_Color colour;
    if(!colours.IsNull() && (colours->GetColor(label, XCAFDoc_ColorSurf, colour) ||
                             colours->GetColor(label, XCAFDoc_ColorGen, colour))) {
      char hex[16];
      std::snprintf(hex, sizeof hex, "%02x%02x%02x", int(std::lround(colour.Red() * 255)),
                    int(std::lround(colour.Green() * 255)), int(std::lround(colour.Blue() * 255)));
      by_colour.emplace(shape.TShape().get(), std::string("colour_") + hex);
    }
  }
  for(const auto& [face, name] : by_colour)
    names.emplace(face, name); // a name wins over a colour
}

/// One shape of the document's free shapes (a compound of them if several).
TopoDS_Shape document_shape(const Handle(TDocStd_Document) & document)
{
  const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(document->Main());
  TDF_LabelSequence free;
  shapes->GetFreeShapes(free);
  if(free.Length() == 1)
    return XCAFDoc_ShapeTool::GetShape(free.Value(1));
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  for(int i = 1; i <= free.Length(); ++i)
    builder.Add(compound, XCAFDoc_ShapeTool::GetShape(free.Value(i)));
  return compound;
}

Handle(TDocStd_Document) new_document()
{
  Handle(TDocStd_Document) document;
  XCAFApp_Application::GetApplication()->NewDocument("MDTV-XCAF", document);
  return document;
}

/// Reads the shape of a STEP or IGES file with the names of its faces.
TopoDS_Shape read_shape(const std::string& filename, Cad_format format, const CAD_options& options,
                        std::map<const TopoDS_TShape*, std::string>& names, std::string& unit)
{
  {
    std::ifstream probe(filename);
    if(!probe)
      throw Input_error(filename + ": cannot open the file");
  }
  const Quiet_messenger quiet;
  if(format == Cad_format::BREP) {
    TopoDS_Shape shape;
    BRep_Builder builder;
    if(!BRepTools::Read(shape, filename.c_str(), builder) || shape.IsNull())
      throw Input_error(filename + ": not a readable OpenCASCADE BREP file");
    return shape;
  }
  Handle(TDocStd_Document) document = new_document();
  if(format == Cad_format::STEP) {
    STEPCAFControl_Reader reader;
    reader.SetNameMode(true);
    reader.SetColorMode(true);
    Interface_Static::SetIVal("read.stepcaf.subshapes.name", 1);
    if(reader.ReadFile(filename.c_str()) != IFSelect_RetDone)
      throw Input_error(filename + ": not a readable STEP file");
    // the coordinates in the file's own unit unless one is asked for
    TColStd_SequenceOfAsciiString lengths, angles, solid_angles;
    reader.ChangeReader().FileUnits(lengths, angles, solid_angles);
    unit = options.length_unit.empty() ? (lengths.Length() > 0 ? std::string(lengths.Value(1).ToCString()) : "MM")
                                       : options.length_unit;
    const std::string cascade = cascade_unit(unit, filename);
    Interface_Static::SetCVal("xstep.cascade.unit", cascade.c_str());
    unit = lower(cascade);
    if(!reader.Transfer(document))
      throw Input_error(filename + ": the STEP file holds no shape OpenCASCADE can translate");
  } else {
    IGESControl_Controller::Init();
    IGESCAFControl_Reader reader;
    reader.SetNameMode(true);
    reader.SetColorMode(true);
    if(reader.ReadFile(filename.c_str()) != IFSelect_RetDone)
      throw Input_error(filename + ": not a readable IGES file");
    std::string file_unit = "MM";
    const Handle(IGESData_IGESModel) model = Handle(IGESData_IGESModel)::DownCast(reader.Model());
    if(!model.IsNull() && !model->GlobalSection().UnitName().IsNull())
      file_unit = model->GlobalSection().UnitName()->ToCString();
    unit = options.length_unit.empty() ? file_unit : options.length_unit;
    const std::string cascade = cascade_unit(unit, filename);
    Interface_Static::SetCVal("xstep.cascade.unit", cascade.c_str());
    unit = lower(cascade);
    if(!reader.Transfer(document))
      throw Input_error(filename + ": the IGES file holds no shape OpenCASCADE can translate");
    // IGES keeps a face's name on its entity (a trimmed or bounded surface, or a face), which XCAF does not
    // carry over to the face: found through the transfer's map from entities to shapes
    const Handle(Transfer_TransientProcess) process = reader.WS()->TransferReader()->TransientProcess();
    const Handle(Interface_InterfaceModel) model_of_file = reader.WS()->Model();
    if(!process.IsNull() && !model_of_file.IsNull())
      for(int i = 1; i <= model_of_file->NbEntities(); ++i) {
        const Handle(IGESData_IGESEntity) entity = Handle(IGESData_IGESEntity)::DownCast(model_of_file->Value(i));
        if(entity.IsNull() || !entity->HasName())
          continue;
        const TopoDS_Shape result = TransferBRep::ShapeResult(process, entity);
        if(result.IsNull() || result.ShapeType() != TopAbs_FACE) // a face's own name, not its group's
          continue;
        const std::string name = clean_name(TCollection_ExtendedString(entity->NameValue()->ToCString()));
        if(name.empty())
          continue;
        names.emplace(result.TShape().get(), name);
      }
  }
  collect_face_names(document, names);
  TopoDS_Shape shape = document_shape(document);
  if(shape.IsNull())
    throw Input_error(filename + ": the file holds no shape");
  return shape;
}

/// The exact geometry: OpenCASCADE's surfaces and curves, projected onto
/// from the tessellation's triangles and edges.
class Occt_geometry final : public Exact_surface_geometry
{
public:
  std::string source;
  std::vector<TopoDS_Face> faces;                 // by face id - 1
  std::vector<TopoDS_Edge> edges;                 // by edge id - 1
  std::vector<int> triangle_face;                 // per triangle: face id
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<Point> points;
  std::vector<std::array<gp_Pnt2d, 3>> triangle_uv; // the corners' parameters on their face
  std::map<std::pair<Point, Point>, int> segment_edge; // tessellation edge (sorted ends) -> edge id
  double tolerance = 0;                              // the tessellation's chord tolerance

  std::optional<Point> project_on_surface(std::size_t triangle, const Point& p) const override
  {
    if(triangle >= triangles.size())
      return std::nullopt;
    const int id = triangle_face[triangle];
    const Handle(ShapeAnalysis_Surface) & analysis = surface_analysis(id);
    // the start: p's barycentric coordinates in the triangle, applied to the corners' parameters
    const auto& t = triangles[triangle];
    const Point &a = points[t[0]], &b = points[t[1]], &c = points[t[2]];
    double ab[3], ac[3], ap[3];
    for(int i = 0; i < 3; ++i) {
      ab[i] = b[i] - a[i];
      ac[i] = c[i] - a[i];
      ap[i] = p[i] - a[i];
    }
    const auto dot = [](const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
    const double d00 = dot(ab, ab), d01 = dot(ab, ac), d11 = dot(ac, ac), d20 = dot(ap, ab), d21 = dot(ap, ac);
    const double det = d00 * d11 - d01 * d01;
    double v = det > 0 ? (d11 * d20 - d01 * d21) / det : 0, w = det > 0 ? (d00 * d21 - d01 * d20) / det : 0;
    v = std::clamp(v, 0.0, 1.0);
    w = std::clamp(w, 0.0, 1.0 - v);
    const auto& uv = triangle_uv[triangle];
    const double u0 = uv[0].X() + v * (uv[1].X() - uv[0].X()) + w * (uv[2].X() - uv[0].X());
    const double v0 = uv[0].Y() + v * (uv[1].Y() - uv[0].Y()) + w * (uv[2].Y() - uv[0].Y());
    try {
      const gp_Pnt target = to_gp(p);
      gp_Pnt2d found = analysis->NextValueOfUV(gp_Pnt2d(u0, v0), target, 1e-3 * tolerance, 10 * tolerance);
      gp_Pnt q = analysis->Value(found);
      if(q.Distance(target) > 4 * tolerance) {
        found = analysis->ValueOfUV(target, 1e-3 * tolerance);
        q = analysis->Value(found);
      }
      // a point of the tessellation is within the chord tolerance of its surface
      if(!(q.Distance(target) <= 4 * tolerance))
        return std::nullopt;
      return to_point(q);
    } catch(const Standard_Failure&) {
      return std::nullopt;
    }
  }

  std::optional<Point> project_on_curve(const Point& a, const Point& b, const Point& p) const override
  {
    const auto found = segment_edge.find(std::minmax(a, b));
    if(found == segment_edge.end())
      return std::nullopt;
    const TopoDS_Edge& edge = edges[std::size_t(found->second - 1)];
    if(BRep_Tool::Degenerated(edge))
      return std::nullopt;
    double first = 0, last = 0;
    const Handle(Geom_Curve) curve = BRep_Tool::Curve(edge, first, last);
    if(curve.IsNull())
      return std::nullopt;
    try {
      gp_Pnt projection;
      double parameter = 0;
      ShapeAnalysis_Curve analysis;
      const double gap = analysis.Project(curve, to_gp(p), 1e-3 * tolerance, projection, parameter, first, last);
      if(!(gap <= 4 * tolerance))
        return std::nullopt;
      return to_point(projection);
    } catch(const Standard_Failure&) {
      return std::nullopt;
    }
  }

  std::string description() const override { return "OpenCASCADE surfaces and curves of " + source; }

private:
  const Handle(ShapeAnalysis_Surface) & surface_analysis(int id) const
  {
    auto& slot = analyses_[id];
    if(slot.IsNull())
      slot = new ShapeAnalysis_Surface(BRep_Tool::Surface(faces[std::size_t(id - 1)]));
    return slot;
  }
  mutable std::map<int, Handle(ShapeAnalysis_Surface)> analyses_;
};

} // namespace

CAD_tessellation tessellate_cad_file(const std::string& filename, const CAD_options& options)
{
  const Cad_format format = cad_format(filename);
  if(!(options.chord_tolerance > 0 && options.chord_tolerance < 0.1))
    throw Input_error(filename + ": the chord tolerance must lie in (0, 0.1) (a fraction of the model's size), not " +
                      std::to_string(options.chord_tolerance));
  if(!(options.angular_tolerance >= 0.5 && options.angular_tolerance <= 60))
    throw Input_error(filename + ": the angular tolerance must lie in [0.5, 60] degrees, not " +
                      std::to_string(options.angular_tolerance));
  CAD_tessellation out;
  CAD_summary& summary = out.summary;
  summary.format = format == Cad_format::STEP ? "STEP" : format == Cad_format::IGES ? "IGES" : "BREP";
  std::map<const TopoDS_TShape*, std::string> names;
  TopoDS_Shape shape;
  try {
    shape = read_shape(filename, format, options, names, summary.length_unit);
  } catch(const Standard_Failure& e) {
    throw Input_error(filename + ": OpenCASCADE could not read the file (" + std::string(e.GetMessageString()) + ")");
  }

  // Faces that share no edge with their neighbours (IGES holds trimmed
  // surfaces without topology, STEP files from some systems too) are sewn
  // first, within a small fraction of the model's size; the names follow.
  {
    TopTools_IndexedDataMapOfShapeListOfShape faces_of_edge;
    TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, faces_of_edge);
    bool free_edges = false;
    for(int i = 1; i <= faces_of_edge.Extent() && !free_edges; ++i)
      free_edges = faces_of_edge(i).Extent() == 1 && !BRep_Tool::Degenerated(TopoDS::Edge(faces_of_edge.FindKey(i)));
    if(free_edges) {
      Bnd_Box box;
      BRepBndLib::Add(shape, box);
      const double size = std::sqrt(box.SquareExtent());
      const Quiet_messenger quiet;
      BRepBuilderAPI_Sewing sewing(1e-4 * size);
      sewing.Add(shape);
      sewing.Perform();
      const TopoDS_Shape sewn = sewing.SewedShape();
      if(!sewn.IsNull()) {
        std::map<const TopoDS_TShape*, std::string> renamed;
        for(TopExp_Explorer it(shape, TopAbs_FACE); it.More(); it.Next()) {
          const auto found = names.find(it.Current().TShape().get());
          if(found == names.end())
            continue;
          const TopoDS_Shape now = sewing.IsModifiedSubShape(it.Current()) ? sewing.ModifiedSubShape(it.Current())
                                                                             : it.Current();
          renamed.emplace(now.TShape().get(), found->second);
        }
        names = std::move(renamed);
        shape = sewn;
      }
    }
  }

  TopTools_IndexedMapOfShape face_map, edge_map, vertex_map, solid_map, shell_map;
  TopExp::MapShapes(shape, TopAbs_FACE, face_map);
  TopExp::MapShapes(shape, TopAbs_EDGE, edge_map);
  TopExp::MapShapes(shape, TopAbs_VERTEX, vertex_map);
  TopExp::MapShapes(shape, TopAbs_SOLID, solid_map);
  TopExp::MapShapes(shape, TopAbs_SHELL, shell_map);
  summary.number_of_faces = std::size_t(face_map.Extent());
  summary.number_of_edges = std::size_t(edge_map.Extent());
  summary.number_of_solids = std::size_t(solid_map.Extent());
  summary.number_of_shells = std::size_t(shell_map.Extent());
  if(face_map.Extent() == 0)
    throw Input_error(filename + ": the file holds no face (a CAD model of the fluid domain is one or more closed "
                                 "shells of faces)");

  Bnd_Box box;
  BRepBndLib::Add(shape, box);
  double xmin, ymin, zmin, xmax, ymax, zmax;
  box.Get(xmin, ymin, zmin, xmax, ymax, zmax);
  summary.bbox_diagonal =
    std::sqrt((xmax - xmin) * (xmax - xmin) + (ymax - ymin) * (ymax - ymin) + (zmax - zmin) * (zmax - zmin));
  if(!std::isfinite(summary.bbox_diagonal) || summary.bbox_diagonal <= 0)
    throw Input_error(filename + ": the model has no extent (its bounding box is empty or degenerate)");
  summary.chord_tolerance = options.chord_tolerance * summary.bbox_diagonal;
  {
    const Quiet_messenger quiet;
    // serial, so that the tessellation does not depend on the number of threads
    BRepMesh_IncrementalMesh mesher(shape, summary.chord_tolerance, false, options.angular_tolerance * M_PI / 180,
                                    false);
    if(!mesher.IsDone())
      throw Input_error(filename + ": OpenCASCADE could not tessellate the model");
  }

  auto geometry = std::make_shared<Occt_geometry>();
  geometry->source = filename;
  geometry->tolerance = summary.chord_tolerance;
  for(int i = 1; i <= face_map.Extent(); ++i)
    geometry->faces.push_back(TopoDS::Face(face_map(i)));
  for(int i = 1; i <= edge_map.Extent(); ++i)
    geometry->edges.push_back(TopoDS::Edge(edge_map(i)));
  out.face_names.resize(std::size_t(face_map.Extent()));
  for(int i = 1; i <= face_map.Extent(); ++i) {
    const auto found = names.find(face_map(i).TShape().get());
    if(found != names.end()) {
      out.face_names[std::size_t(i - 1)] = found->second;
      ++summary.number_of_named_faces;
    }
  }

  // Global points: a CAD vertex once, the inside of a CAD edge once (the
  // first face that meets it gives its nodes, the others map theirs onto
  // them), the inside of a face once per face.
  const std::size_t none = std::size_t(-1);
  std::vector<std::size_t> vertex_point(std::size_t(vertex_map.Extent()) + 1, none);
  std::vector<std::vector<std::size_t>> edge_points(std::size_t(edge_map.Extent()) + 1);
  auto vertex_id = [&](const TopoDS_Vertex& v) {
    const int id = vertex_map.FindIndex(v);
    std::size_t& slot = vertex_point[std::size_t(id)];
    if(slot == none) {
      slot = out.points.size();
      out.points.push_back(to_point(BRep_Tool::Pnt(v)));
    }
    return slot;
  };

  for(int face_id = 1; face_id <= face_map.Extent(); ++face_id) {
    const TopoDS_Face& face = TopoDS::Face(face_map(face_id));
    TopLoc_Location location;
    const Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(face, location);
    if(triangulation.IsNull() || triangulation->NbTriangles() == 0) {
      GProp_GProps props;
      BRepGProp::SurfaceProperties(face, props);
      const gp_Pnt c = props.CentreOfMass();
      throw Input_error(filename + ": face " + std::to_string(face_id) + " near (" + std::to_string(c.X()) + ", " +
                        std::to_string(c.Y()) + ", " + std::to_string(c.Z()) +
                        ") could not be tessellated (a face with broken boundaries, or too small for the chord "
                        "tolerance)");
    }
    const gp_Trsf transform = location.Transformation();
    const int n = triangulation->NbNodes();
    std::vector<std::size_t> node_point(std::size_t(n) + 1, none);
    auto node = [&](int i) { return triangulation->Node(i).Transformed(transform); };

    for(TopExp_Explorer it(face, TopAbs_EDGE); it.More(); it.Next()) {
      const TopoDS_Edge& edge = TopoDS::Edge(it.Current());
      const Handle(Poly_PolygonOnTriangulation) polygon =
        BRep_Tool::PolygonOnTriangulation(edge, triangulation, location);
      if(polygon.IsNull())
        throw Input_error(filename + ": edge " + std::to_string(edge_map.FindIndex(edge)) + " of face " +
                          std::to_string(face_id) + " has no tessellation (the face's boundary is broken)");
      const TColStd_Array1OfInteger& nodes = polygon->Nodes();
      const int count = nodes.Length();
      TopoDS_Vertex first, last;
      TopExp::Vertices(edge, first, last);
      if(BRep_Tool::Degenerated(edge)) { // a pole: every node is the vertex
        const std::size_t p = vertex_id(first);
        for(int k = nodes.Lower(); k <= nodes.Upper(); ++k)
          node_point[std::size_t(nodes(k))] = p;
        continue;
      }
      const int edge_id = edge_map.FindIndex(edge);
      std::vector<std::size_t>& known = edge_points[std::size_t(edge_id)];
      if(known.empty()) {
        known.resize(std::size_t(count));
        const gp_Pnt start = node(nodes(nodes.Lower()));
        const bool first_at_start = first.IsNull() || last.IsNull() ||
                                    start.Distance(BRep_Tool::Pnt(first)) <= start.Distance(BRep_Tool::Pnt(last));
        for(int k = 0; k < count; ++k) {
          if(k == 0 || k == count - 1) {
            const TopoDS_Vertex& v = (k == 0) == first_at_start ? first : last;
            known[std::size_t(k)] = vertex_id(v.IsNull() ? (first.IsNull() ? last : first) : v);
          } else {
            known[std::size_t(k)] = out.points.size();
            out.points.push_back(to_point(node(nodes(nodes.Lower() + k))));
          }
        }
      } else if(known.size() != std::size_t(count)) {
        throw Input_error(filename + ": edge " + std::to_string(edge_id) + " is tessellated with " +
                          std::to_string(known.size()) + " and " + std::to_string(count) +
                          " points on its two faces (faces would not meet watertight; face " + std::to_string(face_id) +
                          ")");
      }
      // this face's nodes along the edge, in the order of the known points or reversed
      const gp_Pnt start = node(nodes(nodes.Lower()));
      const bool same_order = start.Distance(to_gp(out.points[known.front()])) <=
                              start.Distance(to_gp(out.points[known.back()]));
      for(int k = 0; k < count; ++k)
        node_point[std::size_t(nodes(nodes.Lower() + k))] =
          known[same_order ? std::size_t(k) : std::size_t(count - 1 - k)];
      for(int k = 0; k + 1 < count; ++k) {
        const Point& a = out.points[known[std::size_t(k)]];
        const Point& b = out.points[known[std::size_t(k + 1)]];
        geometry->segment_edge.emplace(std::minmax(a, b), edge_id);
      }
    }
    for(int i = 1; i <= n; ++i)
      if(node_point[std::size_t(i)] == none) {
        node_point[std::size_t(i)] = out.points.size();
        out.points.push_back(to_point(node(i)));
      }
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    const bool has_uv = triangulation->HasUVNodes();
    for(int t = 1; t <= triangulation->NbTriangles(); ++t) {
      int a = 0, b = 0, c = 0;
      triangulation->Triangle(t).Get(a, b, c);
      if(reversed)
        std::swap(b, c);
      const std::array<std::size_t, 3> tri{{node_point[std::size_t(a)], node_point[std::size_t(b)],
                                            node_point[std::size_t(c)]}};
      if(tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
        continue; // at a pole
      out.triangles.push_back(tri);
      out.triangle_faces.push_back(face_id);
      geometry->triangle_face.push_back(face_id);
      geometry->triangle_uv.push_back(has_uv ? std::array<gp_Pnt2d, 3>{{triangulation->UVNode(a),
                                                                        triangulation->UVNode(b),
                                                                        triangulation->UVNode(c)}}
                                             : std::array<gp_Pnt2d, 3>{});
    }
  }
  summary.number_of_triangles = out.triangles.size();
  geometry->triangles = out.triangles;
  geometry->points = out.points;
  out.exact_geometry = geometry;
  return out;
}

namespace internal {

void write_box_with_cylinder_cad(const Semistructured_mesh_3::internal::gallery::Box_with_cylinder& g,
                                 const std::string& filename)
{
  const Cad_format format = cad_format(filename);
  const double radians = g.angle_degrees * M_PI / 180;
  const double cos_a = g.angle_degrees == 90 ? 0. : std::cos(radians), sin_a = g.angle_degrees == 90 ? 1. : std::sin(radians);
  const double x0 = g.x_min, x1 = g.x_min + g.length;
  const double y0 = g.half ? g.center_y : g.y_min, y1 = g.y_min + g.width;
  const double z0 = g.z_min, z1 = g.z_min + g.height;
  TopoDS_Shape fluid;
  std::vector<std::pair<TopoDS_Face, std::string>> named;
  try {
    const TopoDS_Shape box = BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), gp_Pnt(x1, y1, z1)).Shape();
    // the cylinder, long enough to pass through the floor and the ceiling whatever its lean
    const double beyond = g.radius * cos_a / sin_a + 0.25 * g.height;
    const gp_Dir axis(cos_a, 0, sin_a);
    const gp_Pnt floor_centre(g.floor_center_x, g.center_y, z0);
    const gp_Pnt start(floor_centre.X() - beyond * axis.X(), floor_centre.Y(), floor_centre.Z() - beyond * axis.Z());
    const TopoDS_Shape cylinder =
      BRepPrimAPI_MakeCylinder(gp_Ax2(start, axis), g.radius, g.height / sin_a + 2 * beyond).Shape();
    BRepAlgoAPI_Cut cut(box, cylinder);
    if(!cut.IsDone())
      throw Error("the boolean cut of the box and the cylinder failed");
    fluid = cut.Shape();
    // each face named by what it lies on: the cylinder, or the nearest side of the box
    for(TopExp_Explorer it(fluid, TopAbs_FACE); it.More(); it.Next()) {
      const TopoDS_Face& face = TopoDS::Face(it.Current());
      const BRepAdaptor_Surface surface(face);
      std::string name = g.cylinder;
      if(surface.GetType() != GeomAbs_Cylinder) {
        GProp_GProps props;
        BRepGProp::SurfaceProperties(face, props);
        const gp_Pnt c = props.CentreOfMass();
        const std::pair<double, std::string> sides[] = {
          {std::abs(c.Z() - z0), g.floor},   {std::abs(c.Z() - z1), g.ceiling},
          {std::abs(c.X() - x0), g.inlet},   {std::abs(c.X() - x1), g.outlet},
          {std::abs(c.Y() - y0), g.half ? g.symmetry : g.side_low_y}, {std::abs(c.Y() - y1), g.side_high_y}};
        name = std::min_element(std::begin(sides), std::end(sides))->second;
      }
      named.emplace_back(face, name);
    }
  } catch(const Standard_Failure& e) {
    throw Error("gallery case " + g.case_name + ": OpenCASCADE could not build its shape (" +
                std::string(e.GetMessageString()) + ")");
  }

  const Quiet_messenger quiet;
  if(format == Cad_format::BREP) {
    if(!BRepTools::Write(fluid, filename.c_str()))
      throw Input_error(filename + ": cannot write the file");
    return;
  }
  Handle(TDocStd_Document) document = new_document();
  const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(document->Main());
  const TDF_Label part = shapes->AddShape(fluid, false);
  TDataStd_Name::Set(part, TCollection_ExtendedString(g.case_name.c_str()));
  for(const auto& [face, name] : named) {
    const TDF_Label label = shapes->AddSubShape(part, face);
    if(!label.IsNull())
      TDataStd_Name::Set(label, TCollection_ExtendedString(name.c_str()));
  }
  if(format == Cad_format::STEP) {
    STEPCAFControl_Writer writer;
    writer.SetNameMode(true);
    Interface_Static::SetIVal("write.stepcaf.subshapes.name", 1);
    Interface_Static::SetCVal("write.step.unit", "MM");
    if(!writer.Transfer(document, STEPControl_AsIs) || writer.Write(filename.c_str()) != IFSelect_RetDone)
      throw Input_error(filename + ": cannot write the STEP file");
  } else {
    IGESControl_Controller::Init();
    IGESCAFControl_Writer writer;
    writer.SetNameMode(true);
    if(!writer.Transfer(document) || !writer.Write(filename.c_str()))
      throw Input_error(filename + ": cannot write the IGES file");
  }
}

} // namespace internal

#endif // CGAL_SSM3_USE_OPENCASCADE

} // namespace IO
} // namespace Semistructured_mesh_3
} // namespace CGAL
