// SPDX-License-Identifier: GPL-3.0-or-later
// Surface files in and out, for the command-line tool, the tests and the
// benchmarks: .vtp .vtk .ply .obj .stl .off and FreeSurfer surfaces in,
// .vtp (or .vtk / .ply) out.
#ifndef OMTParam_MeshFileIO_h
#define OMTParam_MeshFileIO_h

#include "TriangleMesh.h"

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>

namespace omtparam_io
{

/// The extensions ReadSurface understands, for help texts: ".vtp .vtk ...".
const char* ReadableExtensions();

/// Reads a surface by its extension (FreeSurfer surfaces by their magic
/// number). Returns nullptr and a one-line reason in `error` on failure.
vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path, std::string* error);

/// Writes `surface` as .vtp (binary, zlib), .vtk or .ply by the extension.
bool WriteSurface(vtkPolyData* surface, const std::string& path, std::string* error);

/// A core mesh as poly data (points and triangles, nothing else).
vtkSmartPointer<vtkPolyData> ToPolyData(const omtparam::TriangleMesh& mesh);

/// The triangles of poly data as a core mesh (every point kept, in order).
/// Returns false when a cell is not a triangle.
bool ToTriangleMesh(vtkPolyData* surface, omtparam::TriangleMesh* mesh);

/// Lower-case extension of a path including the dot ("" when none).
std::string Extension(const std::string& path);

} // namespace omtparam_io

#endif
