// SPDX-License-Identifier: MIT
// vtk_writer.cpp: validation and ASCII formatting of VTK XML .vtu and .pvd files.
#include "io/vtk_writer.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <locale>
#include <set>
#include <sstream>

#include "core/errors.hpp"
#include "io/json_io.hpp"

namespace capnmm {
namespace {

constexpr int kVtkVertex = 1;
constexpr int kVtkLine = 3;
constexpr int kVtkPolygon = 7;

// `text` with the five XML special characters escaped, for attribute values.
std::string xmlEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Throws InputError "`what`: ..." if `text` has a control character, which XML 1.0 cannot hold.
void checkXmlText(const std::string& text, const std::string& what) {
  for (const char c : text) {
    if (static_cast<unsigned char>(c) < 0x20)
      throw inputError(what, ": contains a control character");
  }
}

// A stream that prints doubles with max_digits10 significant digits, independent of the locale.
std::ostringstream exactStream() {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << std::setprecision(std::numeric_limits<Real>::max_digits10);
  return os;
}

// Throws InputError "`what`[index]`part`: not finite (value)" unless v is finite.
void requireFinite(Real v, const std::string& what, std::size_t index, const char* part = "") {
  if (!std::isfinite(v)) throw inputError(what, "[", index, "]", part, ": not finite (", v, ")");
}

// Throws InputError unless the value (every component) at `what`[i] is finite.
void checkValue(Real v, const std::string& what, std::size_t i) { requireFinite(v, what, i); }

void checkValue(const Vec2& v, const std::string& what, std::size_t i) {
  requireFinite(v.x(), what, i, ".x");
  requireFinite(v.y(), what, i, ".y");
}

void checkValue(const SymTensor2& t, const std::string& what, std::size_t i) {
  requireFinite(t.xx, what, i, ".xx");
  requireFinite(t.yy, what, i, ".yy");
  requireFinite(t.xy, what, i, ".xy");
  requireFinite(t.zz, what, i, ".zz");
}

// Checks the names, lengths and values of one section's arrays of one kind.
template <class T>
void checkFields(const std::vector<VtkField<T>>& fields, const std::string& section,
                 std::size_t expected, const char* per, std::set<std::string>& names) {
  for (const VtkField<T>& f : fields) {
    const std::string what = section + " '" + f.name + "'";
    if (f.name.empty()) throw inputError(section, ": an array has an empty name");
    checkXmlText(f.name, what);
    if (!names.insert(f.name).second) throw inputError(what, ": duplicate array name");
    if (f.values.size() != expected) {
      throw inputError(what, ": has ", f.values.size(), " values but the mesh has ", expected, " ",
                       per);
    }
    for (std::size_t i = 0; i < f.values.size(); ++i) checkValue(f.values[i], what, i);
  }
}

// Checks every array of one section; names must be unique across its three kinds.
void checkSection(const VtkFields& fields, const std::string& section, std::size_t expected,
                  const char* per) {
  std::set<std::string> names;
  checkFields(fields.scalars, section, expected, per, names);
  checkFields(fields.vectors, section, expected, per, names);
  checkFields(fields.tensors, section, expected, per, names);
}

// Throws InputError for the first invalid point, cell or data array of `mesh`.
void checkMesh(const VtkMesh& mesh) {
  for (std::size_t i = 0; i < mesh.points.size(); ++i) checkValue(mesh.points[i], "points", i);
  const std::size_t n_points = mesh.points.size();
  for (std::size_t c = 0; c < mesh.cells.size(); ++c) {
    const std::vector<int>& cell = mesh.cells[c];
    if (cell.empty()) throw inputError("cells[", c, "]: has no point ids");
    for (std::size_t k = 0; k < cell.size(); ++k) {
      if (cell[k] < 0 || static_cast<std::size_t>(cell[k]) >= n_points) {
        throw inputError("cells[", c, "][", k, "]: point id out of range [0, ", n_points, ") (",
                         cell[k], ")");
      }
    }
  }
  checkSection(mesh.pointData, "pointData", n_points, "points");
  checkSection(mesh.cellData, "cellData", mesh.cells.size(), "cells");
}

// Writes one value as its VTK tuple: 1, 3 (z = 0) or 9 (row-major 3x3) components.
void writeTuple(std::ostream& os, Real v) { os << v; }

void writeTuple(std::ostream& os, const Vec2& v) { os << v.x() << ' ' << v.y() << " 0"; }

void writeTuple(std::ostream& os, const SymTensor2& t) {
  os << t.xx << ' ' << t.xy << " 0 " << t.xy << ' ' << t.yy << " 0 0 0 " << t.zz;
}

// One Float64 DataArray per field, one tuple per line.
template <class T>
void writeFields(std::ostream& os, const std::vector<VtkField<T>>& fields, int components) {
  for (const VtkField<T>& f : fields) {
    os << "        <DataArray type=\"Float64\" Name=\"" << xmlEscape(f.name)
       << "\" NumberOfComponents=\"" << components << "\" format=\"ascii\">\n";
    for (const T& v : f.values) {
      os << "          ";
      writeTuple(os, v);
      os << '\n';
    }
    os << "        </DataArray>\n";
  }
}

// Writes a <PointData> or <CellData> element with all arrays of `fields`.
void writeSection(std::ostream& os, const VtkFields& fields, const char* tag) {
  os << "      <" << tag << ">\n";
  writeFields(os, fields.scalars, 1);
  writeFields(os, fields.vectors, 3);
  writeFields(os, fields.tensors, 9);
  os << "      </" << tag << ">\n";
}

// The whole .vtu text of a valid mesh.
std::string vtuText(const VtkMesh& mesh) {
  std::ostringstream os = exactStream();
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
     << "  <UnstructuredGrid>\n"
     << "    <Piece NumberOfPoints=\"" << mesh.points.size() << "\" NumberOfCells=\""
     << mesh.cells.size() << "\">\n";
  writeSection(os, mesh.pointData, "PointData");
  writeSection(os, mesh.cellData, "CellData");
  os << "      <Points>\n"
     << "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
        "format=\"ascii\">\n";
  for (const Vec2& p : mesh.points) os << "          " << p.x() << ' ' << p.y() << " 0\n";
  os << "        </DataArray>\n"
     << "      </Points>\n"
     << "      <Cells>\n"
     << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const std::vector<int>& cell : mesh.cells) {
    os << "         ";
    for (const int id : cell) os << ' ' << id;
    os << '\n';
  }
  os << "        </DataArray>\n"
     << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::int64_t offset = 0;
  for (const std::vector<int>& cell : mesh.cells) {
    offset += static_cast<std::int64_t>(cell.size());
    os << "          " << offset << '\n';
  }
  os << "        </DataArray>\n"
     << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (const std::vector<int>& cell : mesh.cells) {
    const int type = cell.size() == 1 ? kVtkVertex : cell.size() == 2 ? kVtkLine : kVtkPolygon;
    os << "          " << type << '\n';
  }
  os << "        </DataArray>\n"
     << "      </Cells>\n"
     << "    </Piece>\n"
     << "  </UnstructuredGrid>\n"
     << "</VTKFile>\n";
  return os.str();
}

}  // namespace

void writeVtu(const std::string& path, const VtkMesh& mesh) {
  checkMesh(mesh);
  writeFileAtomic(path, vtuText(mesh));
}

PvdCollection::PvdCollection(std::string path) : path_(std::move(path)) {}

void PvdCollection::add(Real time, const std::string& file) {
  if (!std::isfinite(time)) throw inputError("pvd time of '", file, "': not finite (", time, ")");
  if (file.empty()) throw inputError("pvd file name at time ", time, ": is empty");
  checkXmlText(file, "pvd file '" + file + "'");
  std::vector<std::pair<Real, std::string>> entries = entries_;
  entries.emplace_back(time, file);
  std::ostringstream os = exactStream();
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
     << "  <Collection>\n";
  for (const auto& [t, f] : entries) {
    os << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << xmlEscape(f)
       << "\"/>\n";
  }
  os << "  </Collection>\n"
     << "</VTKFile>\n";
  writeFileAtomic(path_, os.str());
  entries_ = std::move(entries);
}

}  // namespace capnmm
