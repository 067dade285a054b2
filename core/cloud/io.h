// File formats of the Chapter 5 data (issue 3): OFF/COFF and PLY meshes, PCD clouds (through PCL,
// in pcd_io.cpp only), ground-truth .xf transforms.
//
// Every reader throws hribench::Error with a message "FILE:LINE: what, expected ..." (text formats)
// or "FILE: byte OFFSET: ..." (binary PLY) on corrupt, truncated or inconsistent input (count
// mismatch, face index out of range, non-rigid .xf). Vertices/points with a non-finite coordinate
// are dropped and counted (faces that used them are dropped too), never passed on.
// Parse* functions take the bytes in memory (`label` names the source in messages) so that fuzz
// targets need no files; Read* functions read the file and call them.
// Writers are deterministic (same data -> same bytes) and atomic (WriteFileAtomic).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/cloud/types.h"

namespace hribench::cloud {

struct MeshReadResult {
  Mesh mesh;                             // name = file stem
  std::vector<Eigen::Vector3f> normals;  // per vertex if the file had them (NOFF, PLY nx/ny/nz)
  size_t dropped_nan = 0;                // vertices with a non-finite coordinate that were removed
  size_t dropped_faces = 0;  // faces removed because they used such a vertex or were degenerate
                             // (repeated index)
  std::string format;        // "off", "coff", "ply-ascii", "ply-binary_little_endian", ...
  std::optional<Eigen::Vector3f> viewpoint;  // PCD models: as CloudReadResult::viewpoint
};

struct CloudReadResult {
  PointCloud cloud;        // unorganised clouds are NaN-free; organised PCDs keep NaN pixels
  size_t dropped_nan = 0;  // non-finite points removed (unorganised) or present (organised)
  std::vector<Eigen::Vector3i> faces;  // when the file was a mesh (OFF/PLY with faces)
  std::string format;
  // Sensor position in the cloud's frame from a PCD header's VIEWPOINT (only when it is not the
  // identity PCL writes by default).
  std::optional<Eigen::Vector3f> viewpoint;
};

// --- OFF / COFF / NOFF (ASCII). Polygons with more than 3 vertices are split into fans. Vertex
// colours (COFF) may be 0-255 integers or 0-1 floats; face colours are ignored.
MeshReadResult ParseOff(std::string_view data, const std::string& label);
MeshReadResult ReadOff(const std::string& path);
// %.9g coordinates (float round trip), "OFF" or "COFF" when the mesh has vertex colours.
std::string FormatOff(const Mesh& mesh);
void WriteOff(const std::string& path, const Mesh& mesh);

// --- PLY (ascii, binary_little_endian, binary_big_endian). Reads element "vertex" (x y z, optional
// nx ny nz, red green blue) and element "face" (list property vertex_indices or vertex_index);
// other elements and properties are skipped. Polygons are split into fans.
MeshReadResult ParsePly(std::string_view data, const std::string& label);
MeshReadResult ReadPly(const std::string& path);
enum class PlyFormat { kAscii, kBinaryLittleEndian, kBinaryBigEndian };
const char* PlyFormatName(PlyFormat f);  // "ascii", "binary_little_endian", "binary_big_endian"
PlyFormat ParsePlyFormat(const std::string& name);  // throws listing the valid names
// Vertices (float x y z [nx ny nz] [uchar red green blue]) and faces (uchar count, int indices).
// `normals` empty or one per vertex.
std::string FormatPly(const Mesh& mesh, const std::vector<Eigen::Vector3f>& normals,
                      PlyFormat format);
void WritePly(const std::string& path, const Mesh& mesh,
              const std::vector<Eigen::Vector3f>& normals = {},
              PlyFormat format = PlyFormat::kBinaryLittleEndian);

// --- PCD (PCL's reader: ascii, binary, binary_compressed; fields x y z, optional normal_x..z,
// rgb/rgba). Implemented in pcd_io.cpp, the only TU that includes PCL.
CloudReadResult ReadPcd(const std::string& path);
enum class PcdFormat { kAscii, kBinary, kBinaryCompressed };
const char* PcdFormatName(PcdFormat f);  // "ascii", "binary", "binary_compressed"
PcdFormat ParsePcdFormat(const std::string& name);
void WritePcd(const std::string& path, const PointCloud& cloud,
              PcdFormat format = PcdFormat::kBinary);

// --- Any mesh (.off, .ply, or .pcd: points only, no faces) or cloud (.pcd, .off, .ply), by
// extension (case-insensitive). A PCD model keeps its NaN-free points as vertices.
MeshReadResult ReadMesh(const std::string& path);
CloudReadResult ReadCloud(const std::string& path);

// --- .xf ground truth: 4 lines of 4 numbers (row-major 4x4 T_target_source), last row 0 0 0 1
// (within 1e-6), rotation block orthonormal with det +1 within `rigid_tolerance` (max abs entry of
// R^T R - I). Blank lines and '#' comments are allowed; anything else is an error.
Rigid3d ParseXf(std::string_view data, const std::string& label, double rigid_tolerance = 1e-4);
Rigid3d ReadXf(const std::string& path, double rigid_tolerance = 1e-4);
std::string FormatXf(const Rigid3d& T);  // %.17g, one row per line
void WriteXf(const std::string& path, const Rigid3d& T);

// Max abs entry of R^T R - I, and det(R): the rigidity measures used by ParseXf and the loader.
double OrthonormalityError(const Eigen::Matrix3d& R);

}  // namespace hribench::cloud
