// SPDX-License-Identifier: MIT
// vtk_writer.hpp: ASCII VTK XML output (.vtu meshes, .pvd time series) for ParaView.
//
// Written by hand on purpose: libvtk9-dev is hundreds of MB for writing a text format.
//
// Cells are deduced from their number of point ids: 1 -> VTK_VERTEX (1), 2 -> VTK_LINE (3),
// >= 3 -> VTK_POLYGON (7). Points get z = 0; vectors are written with 3 components (z = 0) and
// symmetric tensors as full row-major 3x3 tensors (9 components, xz = yz = 0). Every value is
// written with max_digits10 digits, so it reads back bit for bit. Nothing is written unless the
// whole mesh is valid: a bad length, point id or non-finite value is an InputError naming the
// array and the index; files are replaced atomically (writeFileAtomic).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/math.hpp"

namespace capnmm {

/// A 2D symmetric tensor plus its out-of-plane component zz (e.g. stress [Pa]).
struct SymTensor2 {
  Real xx = 0, yy = 0, xy = 0, zz = 0;
};

/// A named array with one value per point or per cell (units are the caller's).
template <class T>
struct VtkField {
  std::string name;
  std::vector<T> values;
};

/// The data arrays of one section (PointData or CellData); names must be unique within it.
struct VtkFields {
  std::vector<VtkField<Real>> scalars;
  std::vector<VtkField<Vec2>> vectors;
  std::vector<VtkField<SymTensor2>> tensors;
};

/// A 2D mesh with point and cell data.
struct VtkMesh {
  std::vector<Vec2> points;             // [m], written with z = 0
  std::vector<std::vector<int>> cells;  // point ids, in order around each polygon
  VtkFields pointData;                  // one value per point
  VtkFields cellData;                   // one value per cell
};

/// Writes `mesh` as an ASCII UnstructuredGrid (.vtu) file, atomically. Throws InputError (invalid
/// mesh; nothing is touched) or std::runtime_error (I/O; an existing file is left untouched).
void writeVtu(const std::string& path, const VtkMesh& mesh);

/// A .pvd time series, rewritten atomically after every added entry.
class PvdCollection {
 public:
  /// `path` is the .pvd file; nothing is written before the first add().
  explicit PvdCollection(std::string path);
  /// Appends (time [s], file relative to the .pvd's directory) and rewrites the .pvd. Throws
  /// InputError for a non-finite time or an empty file name; on any throw the collection and the
  /// file on disk stay as they were.
  void add(Real time, const std::string& file);
  /// The entries in the order they were added.
  const std::vector<std::pair<Real, std::string>>& entries() const { return entries_; }

 private:
  std::string path_;
  std::vector<std::pair<Real, std::string>> entries_;
};

}  // namespace capnmm
